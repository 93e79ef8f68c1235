#include "tension.h"

#include "fmath.h"
#include "linalg.h"

#define N SPIDAR_WIRES_PER_HAND
#define ACTIVE_SETS 81 /* 3^N: each tension at its lower bound, upper bound, or free */

static bool all_finite(const float *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!spidar_isfinite(v[i]))
            return false;
    return true;
}

/* Unit vectors from the grip to the anchors, as columns of phi (3 x N, row-major). */
static bool unit_vectors(const float anchor[N][3], const float pos[3], float phi[3][N])
{
    for (int i = 0; i < N; i++) {
        const float d[3] = {anchor[i][0] - pos[0], anchor[i][1] - pos[1], anchor[i][2] - pos[2]};
        const float len = spidar_sqrtf(spidar_dot3(d, d));
        if (!(len >= SPIDAR_TENSION_MIN_WIRE_LENGTH))
            return false;
        for (int k = 0; k < 3; k++)
            phi[k][i] = d[k] / len;
    }
    return true;
}

static void resultant(const float phi[3][N], const float t[N], float f[3])
{
    for (int k = 0; k < 3; k++) {
        f[k] = 0.0f;
        for (int i = 0; i < N; i++)
            f[k] += phi[k][i] * t[i];
    }
}

/* Whether t has a lower objective q(t) = 1/2 t'Ht - g't than best. Computed as
 * q(t) - q(best) = (t - best)' (H (t + best) / 2 - g), which stays accurate when the two
 * are close; comparing q values directly would lose the difference to float rounding of
 * q itself (of order |f|^2 * 1e-7). */
static bool improves(const float h[N][N], const float g[N], const float t[N], const float best[N])
{
    float dq = 0.0f;
    for (int i = 0; i < N; i++) {
        float grad = -g[i];
        for (int j = 0; j < N; j++)
            grad += h[i][j] * 0.5f * (t[j] + best[j]);
        dq += (t[i] - best[i]) * grad;
    }
    return dq < 0.0f;
}

/* Candidate for one active set: fixed tensions at their bound, the free ones from the
 * reduced unconstrained problem. Returns false if a free tension leaves the box. */
static bool candidate(int set, const float h[N][N], const float g[N], float lo, float hi, float t[N])
{
    int free_idx[N], nf = 0;
    for (int i = 0, s = set; i < N; i++, s /= 3) {
        const int digit = s % 3;
        if (digit == 2)
            free_idx[nf++] = i;
        else
            t[i] = digit == 0 ? lo : hi;
    }
    if (nf == 0)
        return true;
    float a[N * N], b[N];
    for (int r = 0; r < nf; r++) {
        const int i = free_idx[r];
        b[r] = g[i];
        for (int j = 0, s = set; j < N; j++, s /= 3)
            if (s % 3 != 2)
                b[r] -= h[i][j] * t[j];
        for (int c = 0; c < nf; c++)
            a[r * nf + c] = h[i][free_idx[c]];
    }
    if (!spidar_spd_solve(a, b, nf, 1e-7f))
        return false;
    for (int r = 0; r < nf; r++) {
        if (!(b[r] >= lo && b[r] <= hi))
            return false;
        t[free_idx[r]] = b[r];
    }
    return true;
}

static void fallback(float t_min, spidar_tension_result_t *out)
{
    const float t = (spidar_isfinite(t_min) && t_min >= 0.0f) ? t_min : 0.0f;
    for (int i = 0; i < N; i++)
        out->t[i] = t;
    for (int k = 0; k < 3; k++)
        out->achieved[k] = 0.0f;
    out->clamped = true;
    out->fault = true;
}

void spidar_tension_solve(const float anchor[N][3], const float pos[3], const float force[3],
                          const float t_prev[N], float t_min, float t_max,
                          spidar_tension_result_t *out)
{
    float phi[3][N];
    const bool bounds_ok = spidar_isfinite(t_max) && t_min >= 0.0f && t_min <= t_max;
    bool force_ok = all_finite(force, 3);
    for (int k = 0; k < 3; k++)
        force_ok = force_ok && spidar_fabsf(force[k]) <= SPIDAR_TENSION_MAX_FORCE;
    if (!bounds_ok || !force_ok || !all_finite(&anchor[0][0], N * 3) || !all_finite(pos, 3) ||
        !all_finite(t_prev, N) || !unit_vectors(anchor, pos, phi)) {
        fallback(t_min, out);
        return;
    }

    /* Expanding the objective: H = Phi^T Phi + (eps + c) I, g = Phi^T f + c t_prev. */
    float h[N][N], g[N];
    for (int i = 0; i < N; i++) {
        g[i] = SPIDAR_TENSION_SMOOTH * t_prev[i];
        for (int k = 0; k < 3; k++)
            g[i] += phi[k][i] * force[k];
        for (int j = 0; j < N; j++) {
            h[i][j] = (i == j) ? SPIDAR_TENSION_EPS + SPIDAR_TENSION_SMOOTH : 0.0f;
            for (int k = 0; k < 3; k++)
                h[i][j] += phi[k][i] * phi[k][j];
        }
    }

    /* The QP is strictly convex, so its minimiser is the best of the box-feasible
     * candidates over all active sets. Trying all 81 costs the same every time and needs
     * no tolerance on multipliers, so degenerate cases cannot make it cycle or fail. */
    for (int set = 0; set < ACTIVE_SETS; set++) {
        float t[N] = {0}; /* every entry is set by candidate(); zeroed for GCC -O3 maybe-uninitialized */
        if (!candidate(set, h, g, t_min, t_max, t))
            continue;
        if (set == 0 || improves(h, g, t, out->t)) /* set 0, all at t_min, always qualifies */
            for (int i = 0; i < N; i++)
                out->t[i] = t[i];
    }
    resultant(phi, out->t, out->achieved);
    float err2 = 0.0f;
    for (int k = 0; k < 3; k++) {
        const float e = out->achieved[k] - force[k];
        err2 += e * e;
    }
    const float rel = SPIDAR_TENSION_CLAMP_REL * spidar_sqrtf(spidar_dot3(force, force));
    const float tol = rel > SPIDAR_TENSION_CLAMP_ABS ? rel : SPIDAR_TENSION_CLAMP_ABS;
    out->clamped = err2 > tol * tol;
    out->fault = false;
}

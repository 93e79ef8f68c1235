#include "position.h"

#include "fmath.h"
#include "linalg.h"

#define N SPIDAR_WIRES_PER_HAND
#define SINGULAR_REL_TOL 1e-5f

/* Closed form. Subtracting the mean of the equations |p - a_i|^2 = L_i^2 cancels |p|^2
 * and leaves N linear equations of rank 3, 2 a_i . p = (|a_i|^2 - mean) - (L_i^2 - mean),
 * solved in the least-squares sense. Coordinates are taken relative to the anchors'
 * centroid c so the float sums stay small. */
static bool closed_form(const float a[N][3], const float c[3], const float len[N], float p[3])
{
    float rel[N][3], b[N], mean_a2 = 0.0f, mean_l2 = 0.0f;
    for (int i = 0; i < N; i++) {
        for (int k = 0; k < 3; k++)
            rel[i][k] = a[i][k] - c[k];
        b[i] = spidar_dot3(rel[i], rel[i]) - len[i] * len[i];
        mean_a2 += spidar_dot3(rel[i], rel[i]) / (float)N;
        mean_l2 += len[i] * len[i] / (float)N;
    }
    float m[9] = {0}, rhs[3] = {0};
    for (int i = 0; i < N; i++) {
        const float bi = b[i] - (mean_a2 - mean_l2);
        for (int r = 0; r < 3; r++) {
            rhs[r] += 2.0f * rel[i][r] * bi;
            for (int k = 0; k < 3; k++)
                m[r * 3 + k] += 4.0f * rel[i][r] * rel[i][k];
        }
    }
    if (!spidar_spd_solve(m, rhs, 3, SINGULAR_REL_TOL))
        return false;
    for (int k = 0; k < 3; k++)
        p[k] = rhs[k] + c[k];
    return true;
}

/* One Gauss-Newton step on r_i = |p - a_i| - L_i: (J^T J) d = -J^T r. */
static bool gauss_newton_step(const float a[N][3], const float len[N], const float p[3],
                              float step[3])
{
    float jtj[9] = {0}, jtr[3] = {0};
    for (int i = 0; i < N; i++) {
        const float d[3] = {p[0] - a[i][0], p[1] - a[i][1], p[2] - a[i][2]};
        const float dist = spidar_sqrtf(spidar_dot3(d, d));
        if (!(dist > 1e-6f))
            return false;
        const float r = dist - len[i];
        for (int row = 0; row < 3; row++) {
            const float j = d[row] / dist;
            jtr[row] -= j * r;
            for (int k = 0; k < 3; k++)
                jtj[row * 3 + k] += j * d[k] / dist;
        }
    }
    if (!spidar_spd_solve(jtj, jtr, 3, SINGULAR_REL_TOL))
        return false;
    for (int k = 0; k < 3; k++)
        step[k] = jtr[k];
    return true;
}

static bool inside_workspace(const float a[N][3], float margin, const float p[3])
{
    for (int k = 0; k < 3; k++) {
        float lo = a[0][k], hi = a[0][k];
        for (int i = 1; i < N; i++) {
            lo = a[i][k] < lo ? a[i][k] : lo;
            hi = a[i][k] > hi ? a[i][k] : hi;
        }
        if (p[k] < lo + margin || p[k] > hi - margin)
            return false;
    }
    return true;
}

spidar_pos_status_t spidar_position_solve(const float anchor[N][3], const float lengths[N],
                                          float grip_radius, spidar_pos_result_t *out)
{
    float c[3] = {0};
    for (int i = 0; i < N; i++)
        for (int k = 0; k < 3; k++)
            c[k] += anchor[i][k] / (float)N;
    for (int k = 0; k < 3; k++)
        out->pos[k] = spidar_isfinite(c[k]) ? c[k] : 0.0f;
    out->rms = 0.0f;
    out->iterations = 0;

    bool finite = spidar_isfinite(grip_radius);
    for (int i = 0; i < N; i++) {
        finite = finite && spidar_isfinite(lengths[i]) && lengths[i] >= 0.0f &&
                 lengths[i] <= SPIDAR_POS_MAX_LENGTH;
        for (int k = 0; k < 3; k++)
            finite = finite && spidar_isfinite(anchor[i][k]);
    }
    if (!finite)
        return SPIDAR_POS_BAD_INPUT;

    float p[3];
    if (!closed_form(anchor, c, lengths, p))
        return SPIDAR_POS_SINGULAR;
    for (int k = 0; k < 3; k++)
        out->pos[k] = p[k];

    bool converged = false;
    while (out->iterations < SPIDAR_POS_MAX_ITER && !converged) {
        float step[3];
        if (!gauss_newton_step(anchor, lengths, p, step))
            return SPIDAR_POS_SINGULAR;
        for (int k = 0; k < 3; k++)
            p[k] += step[k];
        out->iterations++;
        if (!(spidar_isfinite(p[0]) && spidar_isfinite(p[1]) && spidar_isfinite(p[2])))
            return SPIDAR_POS_NOT_CONVERGED; /* out->pos keeps the closed-form estimate */
        converged = spidar_sqrtf(spidar_dot3(step, step)) < SPIDAR_POS_STEP_TOL;
    }
    float sum_r2 = 0.0f;
    for (int i = 0; i < N; i++) {
        const float r = spidar_dist3(p, anchor[i]) - lengths[i];
        sum_r2 += r * r;
    }
    for (int k = 0; k < 3; k++)
        out->pos[k] = p[k];
    out->rms = spidar_sqrtf(sum_r2 / (float)N);

    if (!converged)
        return SPIDAR_POS_NOT_CONVERGED;
    if (!(out->rms <= SPIDAR_POS_MAX_RMS))
        return SPIDAR_POS_RESIDUAL;
    if (!inside_workspace(anchor, grip_radius, p))
        return SPIDAR_POS_OUTSIDE;
    return SPIDAR_POS_OK;
}

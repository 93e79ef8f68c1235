/* Tension QP: feasible forces reproduced within 1 % by one solve from rest and within
 * 0.1 % by the next (as the device re-solves every tick), bounds always respected, the
 * result optimal (KKT conditions checked in double precision), determinism, and a
 * fault with all wires at t_min for every kind of invalid input. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fmath.h"
#include "geometry.h"
#include "tension.h"

static void unit_vectors(const float a[4][3], const float p[3], double u[4][3])
{
    for (int i = 0; i < 4; i++) {
        double d[3], n = 0;
        for (int k = 0; k < 3; k++) {
            d[k] = a[i][k] - p[k];
            n += d[k] * d[k];
        }
        for (int k = 0; k < 3; k++)
            u[i][k] = d[k] / sqrt(n);
    }
}

static double force_error(const double u[4][3], const float t[4], const float f[3])
{
    double e2 = 0;
    for (int k = 0; k < 3; k++) {
        double s = -f[k];
        for (int i = 0; i < 4; i++)
            s += u[i][k] * t[i];
        e2 += s * s;
    }
    return sqrt(e2);
}

static double norm3(const float f[3]) { return sqrt((double)f[0] * f[0] + (double)f[1] * f[1] + (double)f[2] * f[2]); }

/* A grip position well inside the force-closure region of the hand's tetrahedron. */
static void random_position(rng_t *r, float p[3])
{
    do {
        for (int k = 0; k < 3; k++)
            p[k] = (float)rng_uniform(r, -0.7, 0.7);
    } while (fabsf(p[0]) + fabsf(p[1]) + fabsf(p[2]) > 0.8f);
}

/* KKT of min 1/2 t'Ht - g't on the box: gradient zero on free tensions, pointing into the
 * box on active ones. Tolerance relative to the gradient scale. */
static bool kkt_ok(const double u[4][3], const float f[3], const float t_prev[4], const float t[4],
                   float lo, float hi)
{
    const double eps = SPIDAR_TENSION_EPS, c = SPIDAR_TENSION_SMOOTH;
    for (int i = 0; i < 4; i++) {
        double grad = (eps + c) * t[i] - c * t_prev[i];
        for (int k = 0; k < 3; k++) {
            double resid = -f[k];
            for (int j = 0; j < 4; j++)
                resid += u[j][k] * t[j];
            grad += u[i][k] * resid;
        }
        const double tol = 2e-4 * (1.0 + norm3(f));
        const bool at_lo = t[i] <= lo + 1e-5f, at_hi = t[i] >= hi - 1e-5f;
        if (at_lo && at_hi) /* degenerate box: any gradient */
            continue;
        if ((!at_lo && !at_hi && fabs(grad) > tol) || (at_lo && grad < -tol) || (at_hi && grad > tol))
            return false;
    }
    return true;
}

static void test_feasible(const spidar_geometry_t *g)
{
    rng_t r = rng_seed(11);
    const float lo = 0.5f, hi = 20.0f;
    double worst_single = 0, worst_settled = 0;
    long cases = 100000;
    for (long n = 0; n < cases; n++) {
        float p[3], t_true[4], f[3] = {0, 0, 0}, t_prev[4] = {lo, lo, lo, lo};
        double u[4][3];
        random_position(&r, p);
        unit_vectors(g->anchor[0], p, u);
        for (int i = 0; i < 4; i++)
            t_true[i] = (float)rng_uniform(&r, lo, hi);
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 4; i++)
                f[k] += (float)(u[i][k] * t_true[i]);
        /* One solve from t_min (a step from rest), then one more as the device's next tick. */
        spidar_tension_result_t a, b;
        spidar_tension_solve(g->anchor[0], p, f, t_prev, lo, hi, &a);
        spidar_tension_solve(g->anchor[0], p, f, a.t, lo, hi, &b);
        const double scale = norm3(f) > 1.0 ? norm3(f) : 1.0;
        const double e1 = force_error(u, a.t, f) / scale, e2 = force_error(u, b.t, f) / scale;
        worst_single = e1 > worst_single ? e1 : worst_single;
        worst_settled = e2 > worst_settled ? e2 : worst_settled;
        CHECK(e1 <= 0.01 && e2 <= 0.001, "feasible case %ld: errors %.3g, %.3g of max(|f|, 1 N)", n, e1, e2);
        CHECK(!b.clamped && !b.fault, "feasible case %ld: not clamped", n);
        CHECK(kkt_ok(u, f, a.t, b.t, lo, hi), "feasible case %ld: KKT", n);
    }
    printf("feasible: %ld cases; worst relative error %.2g after one solve from t_min, %.2g after the second\n",
           cases, worst_single, worst_settled);
}

static void test_bounds_and_optimality(const spidar_geometry_t *g)
{
    rng_t r = rng_seed(12);
    long cases = 100000, clamped = 0, flag_wrong = 0, kkt_bad = 0;
    for (long n = 0; n < cases; n++) {
        float p[3], f[3], t_prev[4];
        for (int k = 0; k < 3; k++) /* anywhere in the frame, also outside force closure */
            p[k] = (float)rng_uniform(&r, -0.95, 0.95);
        const unsigned kind = rng_below(&r, 20);
        const double mag = kind < 12 ? 10.0 : kind < 17 ? 30.0 : 200.0;
        for (int k = 0; k < 3; k++)
            f[k] = (float)rng_uniform(&r, -mag, mag);
        float lo = (float)rng_uniform(&r, 0.0, 2.0), hi = lo + (float)rng_uniform(&r, 0.0, 25.0);
        if (rng_below(&r, 50) == 0)
            hi = lo; /* degenerate box */
        for (int i = 0; i < 4; i++)
            t_prev[i] = (float)rng_uniform(&r, lo, hi);
        spidar_tension_result_t a;
        spidar_tension_solve(g->anchor[0], p, f, t_prev, lo, hi, &a);
        bool in = !a.fault;
        for (int i = 0; i < 4; i++)
            in = in && spidar_isfinite(a.t[i]) && a.t[i] >= lo && a.t[i] <= hi;
        CHECK(in, "case %ld: tensions finite and within [%g, %g]", n, lo, hi);
        double u[4][3];
        unit_vectors(g->anchor[0], p, u);
        const double err = force_error(u, a.t, f);
        const double tol = fmax(SPIDAR_TENSION_CLAMP_REL * norm3(f), SPIDAR_TENSION_CLAMP_ABS);
        flag_wrong += a.clamped != (err > tol * (1 + 1e-4)) && fabs(err - tol) > 1e-4 * tol;
        kkt_bad += !kkt_ok(u, f, t_prev, a.t, lo, hi);
        clamped += a.clamped;
    }
    printf("random: %ld cases, %ld clamped\n", cases, clamped);
    CHECK(flag_wrong == 0, "clamped flag matches the force error (%ld wrong)", flag_wrong);
    CHECK(kkt_bad == 0, "every solution satisfies the KKT conditions (%ld not)", kkt_bad);
}

static void expect_fault(const spidar_geometry_t *g, const float p[3], const float f[3], const float t_prev[4],
                         float lo, float hi, const char *what)
{
    spidar_tension_result_t a;
    spidar_tension_solve(g->anchor[0], p, f, t_prev, lo, hi, &a);
    const float want = (spidar_isfinite(lo) && lo >= 0.0f) ? lo : 0.0f;
    bool all = a.fault && a.clamped;
    for (int i = 0; i < 4; i++)
        all = all && a.t[i] == want;
    for (int k = 0; k < 3; k++)
        all = all && spidar_isfinite(a.achieved[k]);
    CHECK(all, "%s: fault, all tensions %g", what, want);
}

static void test_invalid_inputs(const spidar_geometry_t *g)
{
    static const float specials[] = {NAN, INFINITY, -INFINITY};
    const float p[3] = {0.1f, 0.2f, 0.0f}, f[3] = {1, 2, 3}, t_prev[4] = {1, 1, 1, 1};
    for (int s = 0; s < 3; s++) {
        for (int k = 0; k < 3; k++) {
            float bp[3] = {p[0], p[1], p[2]}, bf[3] = {f[0], f[1], f[2]};
            bp[k] = specials[s];
            bf[k] = specials[s];
            expect_fault(g, bp, f, t_prev, 0.5f, 20.0f, "non-finite position");
            expect_fault(g, p, bf, t_prev, 0.5f, 20.0f, "non-finite force");
        }
        for (int i = 0; i < 4; i++) {
            float bt[4] = {1, 1, 1, 1};
            bt[i] = specials[s];
            expect_fault(g, p, f, bt, 0.5f, 20.0f, "non-finite t_prev");
        }
        expect_fault(g, p, f, t_prev, specials[s], 20.0f, "non-finite t_min");
        expect_fault(g, p, f, t_prev, 0.5f, specials[s], "non-finite t_max");
        spidar_geometry_t bad = *g;
        bad.anchor[0][2][1] = specials[s];
        expect_fault(&bad, p, f, t_prev, 0.5f, 20.0f, "non-finite anchor");
    }
    expect_fault(g, p, f, t_prev, 5.0f, 1.0f, "t_min > t_max");
    expect_fault(g, p, f, t_prev, -1.0f, 20.0f, "negative t_min");
    const float huge[3] = {0, 2e3f, 0};
    expect_fault(g, p, huge, t_prev, 0.5f, 20.0f, "force beyond 1000 N per component");
    expect_fault(g, g->anchor[0][1], f, t_prev, 0.5f, 20.0f, "grip on an anchor");
}

static void test_deterministic(const spidar_geometry_t *g)
{
    const float p[3] = {0.3f, 0.2f, -0.1f}, f[3] = {4, -7, 2}, t_prev[4] = {3, 1, 4, 1};
    spidar_tension_result_t a, b;
    spidar_tension_solve(g->anchor[0], p, f, t_prev, 0.5f, 20.0f, &a);
    spidar_tension_solve(g->anchor[0], p, f, t_prev, 0.5f, 20.0f, &b);
    CHECK(memcmp(a.t, b.t, sizeof a.t) == 0, "same input, same bits");
}

int main(void)
{
    spidar_geometry_t g;
    spidar_geometry_default(&g);
    test_feasible(&g);
    test_bounds_and_optimality(&g);
    test_invalid_inputs(&g);
    test_deterministic(&g);
    return check_done("tension");
}

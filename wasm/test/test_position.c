/* Position solver: accuracy over the workspace (from exact lengths and from quantised
 * encoder counts), and a clear failure status for every kind of impossible input. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "fmath.h"
#include "geometry.h"
#include "position.h"

static void exact_lengths(const float a[4][3], const double p[3], float len[4])
{
    for (int i = 0; i < 4; i++)
        len[i] = (float)sqrt(pow(p[0] - a[i][0], 2) + pow(p[1] - a[i][1], 2) + pow(p[2] - a[i][2], 2));
}

static double error_m(const float got[3], const double want[3])
{
    return sqrt(pow(got[0] - want[0], 2) + pow(got[1] - want[1], 2) + pow(got[2] - want[2], 2));
}

/* Every point of a 5 cm grid inside the frame (less the grip radius), both hands. */
static void test_grid(const spidar_geometry_t *g)
{
    double worst = 0, worst_counts = 0;
    long points = 0;
    int max_iter = 0;
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        for (int ix = -19; ix <= 19; ix++)
            for (int iy = -19; iy <= 19; iy++)
                for (int iz = -19; iz <= 19; iz++) {
                    const double p[3] = {ix * 0.05, iy * 0.05, iz * 0.05};
                    float len[4];
                    spidar_pos_result_t r;
                    exact_lengths(g->anchor[h], p, len);
                    const spidar_pos_status_t s = spidar_position_solve(g->anchor[h], len, g->grip_radius, &r);
                    const double e = error_m(r.pos, p);
                    CHECK(s == SPIDAR_POS_OK && e < 1e-4, "hand %d at (%.2f %.2f %.2f): status %d error %.3g m", h,
                          p[0], p[1], p[2], s, e);
                    worst = e > worst ? e : worst;
                    max_iter = r.iterations > max_iter ? r.iterations : max_iter;
                    points++;

                    /* The device path: counts rounded to whole encoder steps. */
                    const float pf[3] = {(float)p[0], (float)p[1], (float)p[2]};
                    int32_t counts[4];
                    spidar_counts_from_position(g, h, pf, counts);
                    spidar_lengths_from_counts(g, h, counts, len);
                    const spidar_pos_status_t sc = spidar_position_solve(g->anchor[h], len, g->grip_radius, &r);
                    const double ec = error_m(r.pos, p);
                    CHECK(sc == SPIDAR_POS_OK && ec < 1e-4, "hand %d counts at (%.2f %.2f %.2f): status %d error %.3g m",
                          h, p[0], p[1], p[2], sc, ec);
                    worst_counts = ec > worst_counts ? ec : worst_counts;
                }
    }
    printf("grid: %ld points, worst error %.2g m from lengths, %.2g m from encoder counts, <= %d iterations\n",
           points, worst, worst_counts, max_iter);
}

static void test_outside(const spidar_geometry_t *g)
{
    long n = 0;
    for (int ix = -6; ix <= 6; ix++)
        for (int iy = -6; iy <= 6; iy++)
            for (int iz = -6; iz <= 6; iz++) {
                const double p[3] = {ix * 0.25, iy * 0.25, iz * 0.25};
                if (fabs(p[0]) < 1.0 - g->grip_radius && fabs(p[1]) < 1.0 - g->grip_radius &&
                    fabs(p[2]) < 1.0 - g->grip_radius)
                    continue;
                bool on_anchor = false;
                for (int i = 0; i < 4; i++)
                    on_anchor = on_anchor || (fabs(p[0] - g->anchor[0][i][0]) < 1e-9 &&
                                              fabs(p[1] - g->anchor[0][i][1]) < 1e-9 &&
                                              fabs(p[2] - g->anchor[0][i][2]) < 1e-9);
                float len[4];
                spidar_pos_result_t r;
                exact_lengths(g->anchor[0], p, len);
                const spidar_pos_status_t s = spidar_position_solve(g->anchor[0], len, g->grip_radius, &r);
                /* On an anchor the Jacobian is undefined: singular is the honest answer. */
                CHECK(s == (on_anchor ? SPIDAR_POS_SINGULAR : SPIDAR_POS_OUTSIDE),
                      "(%.2f %.2f %.2f) outside the frame: status %d", p[0], p[1], p[2], s);
                n++;
            }
    printf("outside: %ld points\n", n);
}

static void test_bad_lengths(const spidar_geometry_t *g)
{
    const double p[3] = {0.2, 0.3, 0.1};
    float len[4];
    spidar_pos_result_t r;
    exact_lengths(g->anchor[0], p, len);
    for (int w = 0; w < 4; w++) {
        float bad[4] = {len[0], len[1], len[2], len[3]};
        bad[w] += 0.02f;
        CHECK(spidar_position_solve(g->anchor[0], bad, g->grip_radius, &r) == SPIDAR_POS_RESIDUAL,
              "wire %d 2 cm long: residual status", w);
        CHECK(r.rms > SPIDAR_POS_MAX_RMS, "wire %d: rms %.4f reported", w, r.rms);
        bad[w] = len[w] + 0.001f;
        CHECK(spidar_position_solve(g->anchor[0], bad, g->grip_radius, &r) == SPIDAR_POS_OK,
              "wire %d 1 mm long: still ok", w);
    }
    static const float specials[] = {NAN, INFINITY, -INFINITY, -0.5f, 1000.0f};
    for (size_t k = 0; k < sizeof specials / sizeof specials[0]; k++)
        for (int w = 0; w < 4; w++) {
            float bad[4] = {len[0], len[1], len[2], len[3]};
            bad[w] = specials[k];
            const spidar_pos_status_t s = spidar_position_solve(g->anchor[0], bad, g->grip_radius, &r);
            CHECK(s == SPIDAR_POS_BAD_INPUT, "length %g on wire %d: bad input (%d)", specials[k], w, s);
            CHECK(spidar_isfinite(r.pos[0]) && spidar_isfinite(r.pos[1]) && spidar_isfinite(r.pos[2]),
                  "finite position reported on bad input");
        }
    /* Lengths no point can have (all wires 10 cm): must not pass as a position. */
    const float tiny[4] = {0.1f, 0.1f, 0.1f, 0.1f};
    const spidar_pos_status_t s = spidar_position_solve(g->anchor[0], tiny, g->grip_radius, &r);
    CHECK(s != SPIDAR_POS_OK, "impossible lengths fail (%d)", s);
    CHECK(spidar_isfinite(r.pos[0]) && spidar_isfinite(r.rms), "and stay finite");

    rng_t rng = rng_seed(9);
    long ok = 0, total = 20000;
    for (long i = 0; i < total; i++) {
        float garbage[4];
        for (int w = 0; w < 4; w++)
            garbage[w] = (float)rng_uniform(&rng, 0.0, 4.0);
        const spidar_pos_status_t gs = spidar_position_solve(g->anchor[0], garbage, g->grip_radius, &r);
        ok += gs == SPIDAR_POS_OK;
        CHECK(gs <= SPIDAR_POS_BAD_INPUT && spidar_isfinite(r.pos[0]) && spidar_isfinite(r.pos[1]) &&
                  spidar_isfinite(r.pos[2]) && spidar_isfinite(r.rms),
              "random lengths: finite output");
        if (gs == SPIDAR_POS_OK) { /* then the lengths really are (nearly) those of a point */
            float again[4];
            const double q[3] = {r.pos[0], r.pos[1], r.pos[2]};
            exact_lengths(g->anchor[0], q, again);
            for (int w = 0; w < 4; w++)
                CHECK(fabs(again[w] - garbage[w]) < 2.5f * SPIDAR_POS_MAX_RMS, "accepted random lengths are consistent");
        }
    }
    printf("random lengths: %ld of %ld accepted as a position\n", ok, total);
}

static void test_counts_saturate(const spidar_geometry_t *g)
{
    const float far[3] = {1e30f, 0, 0}, nan[3] = {NAN, 0, 0};
    int32_t c[4];
    spidar_counts_from_position(g, 0, far, c);
    CHECK(c[0] == INT32_MAX, "counts for a far-away grip saturate");
    spidar_counts_from_position(g, 0, nan, c);
    CHECK(c[0] == INT32_MIN && c[3] == INT32_MIN, "counts for a NaN position are defined");
}

static void test_singular(void)
{
    const float coplanar[4][3] = {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
    const float collinear[4][3] = {{0, 0, -1}, {0, 0, 0}, {0, 0, 1}, {0, 0, 2}};
    const float repeated[4][3] = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {-1, -1, -1}};
    const float len[4] = {1.5f, 1.5f, 1.5f, 1.5f};
    spidar_pos_result_t r;
    CHECK(spidar_position_solve(coplanar, len, 0.03f, &r) == SPIDAR_POS_SINGULAR, "coplanar anchors");
    CHECK(spidar_position_solve(collinear, len, 0.03f, &r) == SPIDAR_POS_SINGULAR, "collinear anchors");
    CHECK(spidar_position_solve(repeated, len, 0.03f, &r) == SPIDAR_POS_SINGULAR, "repeated anchors");
    const float nan_anchor[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, NAN}};
    CHECK(spidar_position_solve(nan_anchor, len, 0.03f, &r) == SPIDAR_POS_BAD_INPUT, "NaN anchor");
}

int main(void)
{
    spidar_geometry_t g;
    spidar_geometry_default(&g);
    test_grid(&g);
    test_outside(&g);
    test_bad_lengths(&g);
    test_counts_saturate(&g);
    test_singular();
    return check_done("position");
}

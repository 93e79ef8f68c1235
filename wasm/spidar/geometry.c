#include "geometry.h"

#include "fmath.h"

/* 20 mm pulley, 500-line encoder in x4 quadrature: pi * 0.02 m / 2000 counts. */
#define DEFAULT_METRES_PER_COUNT 3.14159265e-5f

void spidar_geometry_default(spidar_geometry_t *g)
{
    static const float corners[SPIDAR_HANDS][SPIDAR_WIRES_PER_HAND][3] = {
        {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
        {{-1, -1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}},
    };
    static const float home[SPIDAR_HANDS][3] = {{0.25f, 0.35f, 0.0f}, {-0.25f, 0.35f, 0.0f}};
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++)
            for (int k = 0; k < 3; k++)
                g->anchor[h][w][k] = corners[h][w][k];
        for (int k = 0; k < 3; k++)
            g->home[h][k] = home[h][k];
    }
    g->metres_per_count = DEFAULT_METRES_PER_COUNT;
    g->grip_radius = 0.03f;
    g->tension_floor = 0.1f;
    g->tension_ceiling = 25.0f;
}

bool spidar_geometry_valid(const spidar_geometry_t *g)
{
    const float *f = &g->anchor[0][0][0];
    for (int i = 0; i < SPIDAR_HANDS * SPIDAR_WIRES_PER_HAND * 3; i++)
        if (!spidar_isfinite(f[i]))
            return false;
    for (int h = 0; h < SPIDAR_HANDS; h++)
        for (int k = 0; k < 3; k++)
            if (!spidar_isfinite(g->home[h][k]))
                return false;
    return spidar_isfinite(g->metres_per_count) && g->metres_per_count > 0.0f &&
           spidar_isfinite(g->grip_radius) && g->grip_radius >= 0.0f &&
           spidar_isfinite(g->tension_ceiling) && g->tension_floor > 0.0f &&
           g->tension_floor <= g->tension_ceiling;
}

void spidar_lengths_from_counts(const spidar_geometry_t *g, int hand, const int32_t counts[4],
                                float lengths[4])
{
    for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++)
        lengths[w] = spidar_dist3(g->home[hand], g->anchor[hand][w]) +
                     (float)counts[w] * g->metres_per_count;
}

/* Rounds half away from zero and saturates: converting an out-of-range or NaN float to an
 * integer is undefined in C and traps in WebAssembly, and an emulator may pass anything. */
static int32_t round_to_count(float c)
{
    if (!(c > -2147483520.0f)) /* also NaN */
        return INT32_MIN;
    if (!(c < 2147483520.0f))
        return INT32_MAX;
    return (int32_t)(c < 0.0f ? c - 0.5f : c + 0.5f);
}

void spidar_counts_from_position(const spidar_geometry_t *g, int hand, const float p[3],
                                 int32_t counts[4])
{
    for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++) {
        const float dl = spidar_dist3(p, g->anchor[hand][w]) - spidar_dist3(g->home[hand], g->anchor[hand][w]);
        counts[w] = round_to_count(dl / g->metres_per_count);
    }
}

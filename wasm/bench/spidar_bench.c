/* Native timings of the device core: tension QP, position solve, codec throughput and a
 * whole armed device tick. Prints one line per figure; a checksum keeps the work live. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>

#include "device.h"
#include "fmath.h"
#include "frame.h"
#include "geometry.h"
#include "position.h"
#include "stream.h"
#include "tension.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static unsigned g_rng = 12345u;
static float frand(float lo, float hi)
{
    g_rng = g_rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * (float)(g_rng >> 8) / 16777216.0f;
}

#define CASES 1024

int main(void)
{
    spidar_geometry_t g;
    spidar_geometry_default(&g);
    double sink = 0;

    static float pos[CASES][3], force[CASES][3], lengths[CASES][4];
    for (int i = 0; i < CASES; i++)
        for (int k = 0; k < 3; k++) {
            pos[i][k] = frand(-0.5f, 0.5f);
            force[i][k] = frand(-10.0f, 10.0f);
        }
    for (int i = 0; i < CASES; i++)
        for (int w = 0; w < 4; w++)
            lengths[i][w] = spidar_dist3(pos[i], g.anchor[0][w]);

    const int solves = 100000;
    float t_prev[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    double t0 = now_s();
    for (int n = 0; n < solves; n++) {
        spidar_tension_result_t r;
        spidar_tension_solve(g.anchor[0], pos[n % CASES], force[n % CASES], t_prev, 0.5f, 20.0f, &r);
        for (int w = 0; w < 4; w++)
            t_prev[w] = r.t[w];
        sink += r.t[0];
    }
    double dt = now_s() - t0;
    printf("tension QP:      %d solves in %.3f s: %.2f us/solve\n", solves, dt, dt / solves * 1e6);

    t0 = now_s();
    for (int n = 0; n < solves; n++) {
        spidar_pos_result_t r;
        sink += spidar_position_solve(g.anchor[0], lengths[n % CASES], g.grip_radius, &r);
        sink += r.pos[0];
    }
    dt = now_s() - t0;
    printf("position solve:  %d solves in %.3f s: %.2f us/solve\n", solves, dt, dt / solves * 1e6);

    /* Codec: STATE-sized frames (99-byte payload), encode then stream-decode. */
    static uint8_t stream_bytes[1 << 20];
    uint8_t payload[SPIDAR_LEN_STATE];
    for (int i = 0; i < SPIDAR_LEN_STATE; i++)
        payload[i] = (uint8_t)(i * 37 % 7 ? i : 0);
    size_t len = 0;
    int frames = 0;
    const int rounds = 20;
    t0 = now_s();
    for (int r = 0; r < rounds; r++) {
        len = 0;
        frames = 0;
        while (len + SPIDAR_MAX_WIRE_FRAME <= sizeof stream_bytes) {
            len += spidar_frame_encode(SPIDAR_MSG_STATE, (uint8_t)frames, payload, sizeof payload,
                                       stream_bytes + len, sizeof stream_bytes - len);
            frames++;
        }
    }
    dt = now_s() - t0;
    printf("frame encode:    %.1f MB/s of wire bytes (%d frames of %zu bytes per MiB)\n",
           (double)len * rounds / dt / 1e6, frames, len / (size_t)frames);

    spidar_stream_t s;
    spidar_stream_init(&s);
    t0 = now_s();
    for (int r = 0; r < rounds; r++)
        for (size_t at = 0; at < len;) {
            bool got;
            at += spidar_stream_feed(&s, stream_bytes + at, len - at, &got);
            sink += got ? s.frame.payload[1] : 0;
        }
    dt = now_s() - t0;
    printf("stream decode:   %.1f MB/s (%u frames, %u errors)\n", (double)len * rounds / dt / 1e6,
           s.counters.frames, spidar_stream_errors(&s));

    /* A whole armed tick: positions, one FORCE every other tick, both QPs, STATE at 500 Hz. */
    static spidar_device_t d;
    spidar_device_init(&d, &g, 1);
    uint8_t rx[512], tx[4096];
    size_t n = 0;
    uint8_t p[SPIDAR_LEN_CONFIG];
    const spidar_config_t c = {0.5f, 20.0f, 100, 500};
    n += spidar_frame_encode(SPIDAR_MSG_HELLO, 0, (const uint8_t[]){1}, 1, rx + n, sizeof rx - n);
    n += spidar_frame_encode(SPIDAR_MSG_CONFIG, 1, p, spidar_pack_config(&c, p), rx + n, sizeof rx - n);
    n += spidar_frame_encode(SPIDAR_MSG_ARM, 2, NULL, 0, rx + n, sizeof rx - n);
    int32_t enc[SPIDAR_WIRES] = {0};
    float tensions[SPIDAR_WIRES];
    spidar_device_step(&d, 0, enc, rx, n, tx, sizeof tx, tensions);
    const int ticks = 100000;
    t0 = now_s();
    for (int k = 1; k <= ticks; k++) {
        spidar_force_t f = {{{force[k % CASES][0], force[k % CASES][1], force[k % CASES][2]}, {0, 0, 2}}};
        uint8_t fp[SPIDAR_LEN_FORCE];
        n = k % 2 ? spidar_frame_encode(SPIDAR_MSG_FORCE, (uint8_t)k, fp, spidar_pack_force(&f, fp), rx, sizeof rx) : 0;
        enc[k % SPIDAR_WIRES] = (int32_t)(k % 64) - 32;
        sink += (double)spidar_device_step(&d, (uint32_t)k * 1000u, enc, rx, n, tx, sizeof tx, tensions);
        sink += tensions[0];
    }
    dt = now_s() - t0;
    printf("device tick:     %d armed ticks in %.3f s: %.2f us/tick (armed at end: %d)\n", ticks, dt,
           dt / ticks * 1e6, d.armed);
    printf("(checksum %.3f)\n", sink);
    return 0;
}

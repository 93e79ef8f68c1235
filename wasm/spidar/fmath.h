/* The few float functions the core needs, without libm. The builtins compile to single
 * instructions (sqrtss, vsqrt.f32, f32.sqrt) when built with -fno-math-errno; the ARM
 * link check in wasm/build-arm.sh proves no library call is left behind. */
#ifndef SPIDAR_FMATH_H
#define SPIDAR_FMATH_H

#include <stdbool.h>
#include <stdint.h>

#include "bytes.h"

/* Bit test rather than x - x == 0 so it holds under any floating-point flags. */
static inline bool spidar_isfinite(float x)
{
    spidar_f32_bits_t b;
    b.f = x;
    return (b.u & 0x7F800000u) != 0x7F800000u;
}

static inline float spidar_sqrtf(float x) { return __builtin_sqrtf(x); }

static inline float spidar_fabsf(float x) { return __builtin_fabsf(x); }

static inline float spidar_dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline float spidar_dist3(const float a[3], const float b[3])
{
    const float d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return spidar_sqrtf(spidar_dot3(d, d));
}

#endif

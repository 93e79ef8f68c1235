/* Little-endian field access for wire payloads, independent of host byte order. */
#ifndef SPIDAR_BYTES_H
#define SPIDAR_BYTES_H

#include <stdint.h>

typedef union {
    float f;
    uint32_t u;
} spidar_f32_bits_t;

static inline void spidar_put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

static inline void spidar_put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static inline void spidar_put_i32(uint8_t *p, int32_t v) { spidar_put_u32(p, (uint32_t)v); }

static inline void spidar_put_f32(uint8_t *p, float v)
{
    spidar_f32_bits_t b;
    b.f = v;
    spidar_put_u32(p, b.u);
}

static inline uint16_t spidar_get_u16(const uint8_t *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}

static inline uint32_t spidar_get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static inline int32_t spidar_get_i32(const uint8_t *p) { return (int32_t)spidar_get_u32(p); }

static inline float spidar_get_f32(const uint8_t *p)
{
    spidar_f32_bits_t b;
    b.u = spidar_get_u32(p);
    return b.f;
}

#endif

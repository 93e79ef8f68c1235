/* Fuzzing the stream decoder and the device with a seeded PRNG:
 *  - 200k frames with random payloads, garbage between frames, bit flips and dropped
 *    bytes, fed in random chunk sizes: no frame is accepted that was not sent, and every
 *    frame whose bytes and both delimiters arrived intact is recovered;
 *  - 4 MB of pure noise: nothing is accepted;
 *  - the device fed noise and random well-formed messages (including NaN/inf bit
 *    patterns): tensions stay finite and within [t_min, t_max]. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bytes.h"
#include "check.h"
#include "device.h"
#include "fmath.h"
#include "frame.h"
#include "stream.h"

#define FRAMES 200000

typedef struct {
    uint8_t type, seq;
    uint16_t len;
    uint8_t payload[SPIDAR_MAX_PAYLOAD];
    bool damaged;  /* its bytes on the wire differ from the encoding */
    bool intact;   /* undamaged, and the byte before it on the wire is a delimiter */
    bool recovered;
} sent_t;

typedef struct {
    uint8_t *bytes;
    size_t len, cap;
} buf_t;

static void push(buf_t *b, const uint8_t *p, size_t n)
{
    if (b->len + n > b->cap) {
        b->cap = 2 * (b->len + n);
        b->bytes = realloc(b->bytes, b->cap);
    }
    memcpy(b->bytes + b->len, p, n);
    b->len += n;
}

static void make_frame(rng_t *r, uint32_t index, sent_t *f)
{
    f->type = (uint8_t)rng_u32(r);
    f->seq = (uint8_t)index;
    f->len = (uint16_t)(4 + rng_below(r, SPIDAR_MAX_PAYLOAD - 3));
    const unsigned zero_in = 1 + rng_below(r, 64); /* payloads from mostly-zero to zero-free */
    for (int i = 4; i < f->len; i++)
        f->payload[i] = rng_below(r, zero_in) == 0 ? 0 : (uint8_t)rng_u32(r);
    spidar_put_u32(f->payload, index); /* lets the checker find the original */
}

/* Applies at most one kind of damage to a frame's wire bytes; returns the new length. */
static size_t damage(rng_t *r, uint8_t *wire, size_t n)
{
    const unsigned roll = rng_below(r, 1000);
    if (roll < 80) { /* one bit flip */
        wire[rng_below(r, (unsigned)n)] ^= (uint8_t)(1u << rng_below(r, 8));
    } else if (roll < 100) { /* burst of byte errors */
        for (int k = 0; k < 1 + (int)rng_below(r, 8); k++)
            wire[rng_below(r, (unsigned)n)] ^= (uint8_t)rng_u32(r) | 1u;
    } else if (roll < 115) { /* one byte lost */
        const size_t at = rng_below(r, (unsigned)n);
        memmove(wire + at, wire + at + 1, n - at - 1);
        n--;
    }
    return n;
}

static void test_stream_fuzz(void)
{
    rng_t r = rng_seed(0xC0B5);
    sent_t *sent = calloc(FRAMES, sizeof *sent);
    buf_t stream = {0};
    const uint8_t zero = 0;
    push(&stream, &zero, 1); /* the sender's leading delimiter */
    long garbage_runs = 0;
    for (uint32_t k = 0; k < FRAMES; k++) {
        if (rng_below(&r, 100) < 3) { /* noise on the line, ended by a delimiter */
            uint8_t noise[64];
            const size_t n = 1 + rng_below(&r, sizeof noise - 1);
            for (size_t i = 0; i < n; i++)
                noise[i] = (uint8_t)rng_u32(&r);
            noise[n - 1] = 0;
            push(&stream, noise, n);
            garbage_runs++;
        }
        sent_t *f = &sent[k];
        make_frame(&r, k, f);
        uint8_t wire[SPIDAR_MAX_WIRE_FRAME], clean[SPIDAR_MAX_WIRE_FRAME];
        const size_t n0 = spidar_frame_encode(f->type, f->seq, f->payload, f->len, clean, sizeof clean);
        memcpy(wire, clean, n0);
        const size_t n = damage(&r, wire, n0);
        f->damaged = n != n0 || memcmp(wire, clean, n) != 0;
        f->intact = !f->damaged && stream.bytes[stream.len - 1] == 0;
        push(&stream, wire, n);
    }

    spidar_stream_t s;
    spidar_stream_init(&s);
    long false_accepts = 0, accepted = 0;
    for (size_t at = 0; at < stream.len;) {
        size_t chunk = rng_below(&r, 300);
        chunk = chunk < stream.len - at ? chunk : stream.len - at;
        const uint8_t *p = stream.bytes + at;
        at += chunk;
        while (chunk > 0) {
            bool got;
            const size_t used = spidar_stream_feed(&s, p, chunk, &got);
            p += used;
            chunk -= used;
            if (!got)
                continue;
            accepted++;
            const spidar_frame_t *g = &s.frame;
            const uint32_t k = g->len >= 4 ? spidar_get_u32(g->payload) : UINT32_MAX;
            const sent_t *f = k < FRAMES ? &sent[k] : NULL;
            if (!f || f->recovered || f->type != g->type || f->seq != g->seq || f->len != g->len ||
                memcmp(f->payload, g->payload, g->len) != 0) {
                false_accepts++;
                continue;
            }
            sent[k].recovered = true;
        }
    }
    long intact = 0, intact_lost = 0, damaged = 0, damaged_recovered = 0;
    for (uint32_t k = 0; k < FRAMES; k++) {
        intact += sent[k].intact;
        intact_lost += sent[k].intact && !sent[k].recovered;
        damaged += sent[k].damaged;
        damaged_recovered += sent[k].damaged && sent[k].recovered;
    }
    printf("stream fuzz: %d frames (%zu bytes), %ld damaged, %ld garbage runs; accepted %ld, "
           "intact %ld, intact lost %ld, false accepts %ld; errors cobs %u crc %u short %u oversize %u\n",
           FRAMES, stream.len, damaged, garbage_runs, accepted, intact, intact_lost, false_accepts,
           s.counters.bad_cobs, s.counters.bad_crc, s.counters.too_short, s.counters.oversize);
    CHECK(false_accepts == 0, "no false frame accepted (%ld)", false_accepts);
    CHECK(intact_lost == 0, "every intact frame recovered (%ld lost)", intact_lost);
    CHECK(damaged_recovered == 0, "no damaged frame passed as valid (%ld)", damaged_recovered);
    CHECK(damaged > FRAMES / 20 && intact > FRAMES / 2, "the fuzz damaged a fair share of frames");
    free(sent);
    free(stream.bytes);
}

static void test_noise(void)
{
    rng_t r = rng_seed(0x5EED);
    spidar_stream_t s;
    spidar_stream_init(&s);
    long accepted = 0;
    uint8_t block[4096];
    for (int i = 0; i < 1024; i++) {
        for (size_t k = 0; k < sizeof block; k++)
            block[k] = (uint8_t)rng_u32(&r);
        for (size_t at = 0; at < sizeof block;) {
            bool got;
            at += spidar_stream_feed(&s, block + at, sizeof block - at, &got);
            accepted += got;
        }
    }
    printf("noise: 4 MiB, %ld accepted, errors %u\n", accepted, spidar_stream_errors(&s));
    CHECK(accepted == 0, "noise yields no frames (%ld)", accepted);
}

/* Random messages to a device: real types with random (sometimes right-length) payloads,
 * floats drawn from a mix of ordinary values and special bit patterns, plus raw noise. */
static float wild_float(rng_t *r)
{
    static const uint32_t specials[] = {0x7FC00000u, 0xFFC00000u, 0x7F800000u, 0xFF800000u,
                                        0x7F7FFFFFu, 0x00000001u, 0x80000000u, 0x7FA00000u};
    spidar_f32_bits_t b;
    if (rng_below(r, 4) == 0) {
        b.u = specials[rng_below(r, sizeof specials / sizeof specials[0])];
        return b.f;
    }
    return (float)rng_uniform(r, -50.0, 50.0);
}

static void test_device_fuzz(void)
{
    static const uint8_t types[] = {SPIDAR_MSG_HELLO, SPIDAR_MSG_CONFIG, SPIDAR_MSG_ARM, SPIDAR_MSG_DISARM,
                                    SPIDAR_MSG_FORCE, SPIDAR_MSG_PING, SPIDAR_MSG_STATE, 0x7F};
    static const uint8_t lens[] = {SPIDAR_LEN_HELLO, SPIDAR_LEN_CONFIG, 0, 0, SPIDAR_LEN_FORCE, SPIDAR_LEN_PING, 5, 0};
    rng_t r = rng_seed(0xDE71CE);
    static spidar_device_t d;
    spidar_device_init(&d, NULL, 1);
    int32_t enc[SPIDAR_WIRES] = {0};
    uint8_t tx[512];
    float t[SPIDAR_WIRES];
    long bad = 0, armed_steps = 0;
    uint32_t now = 0xFFF00000u; /* crosses the u32 wrap */
    for (int step = 0; step < 200000; step++, now += 1000) {
        uint8_t rx[600];
        size_t n = 0;
        const unsigned what = rng_below(&r, 10);
        if (what < 5) { /* a well-framed message */
            const unsigned k = rng_below(&r, sizeof types);
            uint8_t p[SPIDAR_MAX_PAYLOAD];
            const size_t len = rng_below(&r, 8) ? lens[k] : rng_below(&r, 40);
            for (size_t i = 0; i + 4 <= len; i += 4)
                spidar_put_f32(p + i, wild_float(&r));
            for (size_t i = len & ~(size_t)3; i < len; i++)
                p[i] = (uint8_t)rng_u32(&r);
            if (types[k] == SPIDAR_MSG_HELLO && rng_below(&r, 4))
                p[0] = SPIDAR_PROTOCOL_VERSION;
            if (types[k] == SPIDAR_MSG_CONFIG && rng_below(&r, 2)) {
                const spidar_config_t c = {(float)rng_uniform(&r, 0, 2), (float)rng_uniform(&r, 1, 30),
                                           (uint16_t)rng_below(&r, 300), (uint16_t)rng_below(&r, 1200)};
                spidar_pack_config(&c, p);
            }
            n = spidar_frame_encode(types[k], (uint8_t)step, p, len, rx, sizeof rx);
        } else if (what < 6) { /* noise */
            n = rng_below(&r, 100);
            for (size_t i = 0; i < n; i++)
                rx[i] = (uint8_t)rng_u32(&r);
        }
        if (rng_below(&r, 100) == 0) /* a wire slips or the grip is yanked */
            enc[rng_below(&r, SPIDAR_WIRES)] += (int32_t)rng_u32(&r) >> 8;
        spidar_device_step(&d, now, enc, rx, n, tx, sizeof tx, t);
        armed_steps += d.armed;
        for (int i = 0; i < SPIDAR_WIRES; i++)
            bad += !(spidar_isfinite(t[i]) && t[i] >= d.config.t_min && t[i] <= d.config.t_max);
    }
    printf("device fuzz: 200000 steps, %ld armed, %u rx errors, %u dropped tx frames\n", armed_steps,
           spidar_stream_errors(&d.rx) + d.msg_errors, d.tx_dropped);
    CHECK(bad == 0, "tensions always finite and within [t_min, t_max] (%ld violations)", bad);
    CHECK(armed_steps > 1000, "the fuzz reached the armed state");
}

int main(void)
{
    test_stream_fuzz();
    test_noise();
    test_device_fuzz();
    return check_done("fuzz");
}

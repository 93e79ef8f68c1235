/* COBS, CRC, frame and stream-decoder behaviour beyond the shared vectors: round trips
 * at every size, capacity limits, boundaries of the maximum frame, and message lengths. */
#include <string.h>

#include "bytes.h"
#include "check.h"
#include "cobs.h"
#include "crc16.h"
#include "frame.h"
#include "messages.h"
#include "stream.h"

static void fill(rng_t *r, uint8_t *p, size_t n, unsigned zero_in)
{
    for (size_t i = 0; i < n; i++)
        p[i] = rng_below(r, zero_in) == 0 ? 0 : (uint8_t)(1 + rng_below(r, 255));
}

static void test_cobs_round_trip(void)
{
    rng_t r = rng_seed(1);
    static const unsigned zero_in[] = {1, 2, 16, 256, 100000};
    for (size_t len = 0; len <= 700; len++) {
        for (size_t z = 0; z < sizeof zero_in / sizeof zero_in[0]; z++) {
            uint8_t src[700], enc[SPIDAR_COBS_MAX_ENCODED(700)], dec[700];
            fill(&r, src, len, zero_in[z]);
            const size_t n = spidar_cobs_encode(src, len, enc, sizeof enc);
            bool no_zero = true;
            for (size_t i = 0; i < n; i++)
                no_zero = no_zero && enc[i] != 0;
            size_t m = 0;
            const bool ok = spidar_cobs_decode(enc, n, dec, sizeof dec, &m);
            CHECK(n >= 1 && n <= SPIDAR_COBS_MAX_ENCODED(len) && no_zero, "cobs encode len %zu", len);
            CHECK(ok && m == len && memcmp(src, dec, len) == 0, "cobs round trip len %zu zeros 1/%u", len, zero_in[z]);
        }
    }
}

static void test_cobs_capacity(void)
{
    const uint8_t src[4] = {1, 0, 2, 3};
    uint8_t enc[8], dec[8];
    CHECK(spidar_cobs_encode(src, 4, enc, 4) == 0, "cobs encode refuses a short buffer");
    const size_t n = spidar_cobs_encode(src, 4, enc, sizeof enc);
    size_t m;
    CHECK(!spidar_cobs_decode(enc, n, dec, 3, &m), "cobs decode refuses a short buffer");
    CHECK(spidar_cobs_decode(enc, n, dec, 4, &m) && m == 4, "cobs decode fits exactly");
}

static void test_crc_detects_bit_errors(void)
{
    uint8_t raw[64];
    rng_t r = rng_seed(2);
    fill(&r, raw, sizeof raw, 8);
    const uint16_t good = spidar_crc16(raw, sizeof raw);
    int missed = 0;
    for (size_t bit = 0; bit < 8 * sizeof raw; bit++) {
        raw[bit / 8] ^= (uint8_t)(1u << (bit % 8));
        missed += spidar_crc16(raw, sizeof raw) == good;
        for (size_t bit2 = bit + 1; bit2 < 8 * sizeof raw && bit2 < bit + 40; bit2++) {
            raw[bit2 / 8] ^= (uint8_t)(1u << (bit2 % 8));
            missed += spidar_crc16(raw, sizeof raw) == good;
            raw[bit2 / 8] ^= (uint8_t)(1u << (bit2 % 8));
        }
        raw[bit / 8] ^= (uint8_t)(1u << (bit % 8));
    }
    CHECK(missed == 0, "crc16 detects all 1- and close 2-bit errors (%d missed)", missed);
}

static void test_frame_sizes(void)
{
    uint8_t payload[SPIDAR_MAX_PAYLOAD + 1], wire[SPIDAR_MAX_WIRE_FRAME + 8];
    memset(payload, 0xA5, sizeof payload);
    CHECK(spidar_frame_encode(1, 2, payload, SPIDAR_MAX_PAYLOAD, wire, sizeof wire) == SPIDAR_MAX_WIRE_FRAME,
          "a full non-zero payload makes a %d-byte wire frame", SPIDAR_MAX_WIRE_FRAME);
    CHECK(spidar_frame_encode(1, 2, payload, SPIDAR_MAX_PAYLOAD + 1, wire, sizeof wire) == 0,
          "payload over the maximum refused");
    CHECK(spidar_frame_encode(1, 2, payload, 10, wire, 10) == 0, "short output buffer refused");
    CHECK(spidar_frame_encode(1, 2, payload, 0, wire, 0) == 0, "zero output buffer refused");

    rng_t r = rng_seed(3);
    for (size_t len = 0; len <= SPIDAR_MAX_PAYLOAD; len++) {
        fill(&r, payload, len, 4);
        const size_t n = spidar_frame_encode(0x42, (uint8_t)len, payload, len, wire, sizeof wire);
        spidar_frame_t f;
        CHECK(n == len + 6 && wire[n - 1] == 0, "frame length %zu", len);
        CHECK(spidar_frame_decode(wire, n - 1, &f) == SPIDAR_FRAME_OK && f.type == 0x42 && f.seq == (uint8_t)len &&
                  f.len == len && memcmp(f.payload, payload, len) == 0,
              "frame round trip %zu", len);
    }
}

static void test_stream_boundaries(void)
{
    uint8_t payload[SPIDAR_MAX_PAYLOAD], wire[SPIDAR_MAX_WIRE_FRAME];
    memset(payload, 0x11, sizeof payload);
    const size_t n = spidar_frame_encode(5, 6, payload, sizeof payload, wire, sizeof wire);
    spidar_stream_t s;
    spidar_stream_init(&s);
    bool got;
    CHECK(spidar_stream_feed(&s, wire, n, &got) == n && got && s.frame.len == SPIDAR_MAX_PAYLOAD,
          "largest frame passes the decoder");

    /* One more body byte than the maximum must be an oversize error, then resync. */
    uint8_t big[SPIDAR_MAX_ENCODED_FRAME + 2];
    memset(big, 0x22, sizeof big);
    big[sizeof big - 1] = 0;
    spidar_stream_feed(&s, big, sizeof big, &got);
    CHECK(!got && s.counters.oversize == 1, "one byte over the maximum is oversize");
    CHECK(spidar_stream_feed(&s, wire, n, &got) == n && got, "decoder resyncs after oversize");

    /* Two frames in one call: the first call stops after the first frame. */
    uint8_t two[2 * SPIDAR_MAX_WIRE_FRAME];
    const size_t a = spidar_frame_encode(1, 1, payload, 3, two, sizeof two);
    const size_t b = spidar_frame_encode(2, 2, payload, 4, two + a, sizeof two - a);
    size_t used = spidar_stream_feed(&s, two, a + b, &got);
    CHECK(used == a && got && s.frame.type == 1, "feed returns after the first frame");
    used = spidar_stream_feed(&s, two + a, b, &got);
    CHECK(used == b && got && s.frame.type == 2, "then delivers the second");
    CHECK(spidar_stream_errors(&s) == 1 && s.counters.frames == 4, "counters add up");
}

static void test_bytes(void)
{
    uint8_t p[4];
    spidar_put_i32(p, -2);
    CHECK(p[0] == 0xFE && p[3] == 0xFF && spidar_get_i32(p) == -2, "i32 little-endian");
    spidar_put_f32(p, 1.0f);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 0x80 && p[3] == 0x3F && spidar_get_f32(p) == 1.0f, "f32 little-endian");
    spidar_put_u16(p, 0xBEEF);
    CHECK(p[0] == 0xEF && p[1] == 0xBE && spidar_get_u16(p) == 0xBEEF, "u16 little-endian");
}

static void test_message_lengths(void)
{
    uint8_t p[SPIDAR_MAX_PAYLOAD] = {0};
    spidar_config_t c;
    spidar_force_t f;
    spidar_info_t info;
    spidar_state_t st;
    spidar_pong_t pong;
    spidar_ack_t ack;
    spidar_nak_t nak;
    spidar_fault_t fault;
    uint8_t v;
    uint32_t token;
    for (int d = -1; d <= 1; d += 2) {
        CHECK(!spidar_unpack_hello(p, (size_t)(SPIDAR_LEN_HELLO + d), &v), "HELLO length %+d", d);
        CHECK(!spidar_unpack_config(p, (size_t)(SPIDAR_LEN_CONFIG + d), &c), "CONFIG length %+d", d);
        CHECK(!spidar_unpack_force(p, (size_t)(SPIDAR_LEN_FORCE + d), &f), "FORCE length %+d", d);
        CHECK(!spidar_unpack_ping(p, (size_t)(SPIDAR_LEN_PING + d), &token), "PING length %+d", d);
        CHECK(!spidar_unpack_info(p, (size_t)(SPIDAR_LEN_INFO + d), &info), "INFO length %+d", d);
        CHECK(!spidar_unpack_state(p, (size_t)(SPIDAR_LEN_STATE + d), &st), "STATE length %+d", d);
        CHECK(!spidar_unpack_pong(p, (size_t)(SPIDAR_LEN_PONG + d), &pong), "PONG length %+d", d);
        CHECK(!spidar_unpack_ack(p, (size_t)(SPIDAR_LEN_ACK + d), &ack), "ACK length %+d", d);
        CHECK(!spidar_unpack_nak(p, (size_t)(SPIDAR_LEN_NAK + d), &nak), "NAK length %+d", d);
        CHECK(!spidar_unpack_fault(p, (size_t)(SPIDAR_LEN_FAULT + d), &fault), "FAULT length %+d", d);
    }
    p[1] = 3; /* hands */
    p[2] = 4;
    CHECK(!spidar_unpack_info(p, SPIDAR_LEN_INFO, &info), "INFO with 3 hands refused");
    CHECK(SPIDAR_LEN_INFO <= SPIDAR_MAX_PAYLOAD && SPIDAR_LEN_STATE <= SPIDAR_MAX_PAYLOAD, "messages fit a frame");
}

int main(void)
{
    test_cobs_round_trip();
    test_cobs_capacity();
    test_crc_detects_bit_errors();
    test_frame_sizes();
    test_stream_boundaries();
    test_bytes();
    test_message_lengths();
    return check_done("codec");
}

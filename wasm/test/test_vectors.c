/* Checks the C core against the shared vectors in wasm/vectors/spidar-vectors.json,
 * which were produced by an independent implementation (generate-vectors.mjs). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "cobs.h"
#include "crc16.h"
#include "frame.h"
#include "geometry.h"
#include "json.h"
#include "messages.h"
#include "position.h"
#include "stream.h"
#include "tension.h"

#define BUF 1024

static const char *name_of(const json_t *c) { return json_str(json_get(c, "name")); }

static bool bytes_equal(const uint8_t *a, size_t na, const uint8_t *b, size_t nb)
{
    return na == nb && memcmp(a, b, na) == 0;
}

static void test_crc(const json_t *cases)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        uint8_t data[BUF];
        const size_t n = json_hex(json_get(c, "data_hex"), data, sizeof data);
        const unsigned want = (unsigned)json_num(json_get(c, "crc"));
        const unsigned got = spidar_crc16(data, n);
        CHECK(got == want, "crc16 %s: got %04x want %04x", name_of(c), got, want);
    }
}

static void test_cobs(const json_t *cases, const json_t *invalid)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        uint8_t dec[BUF], enc[BUF], out[BUF];
        const size_t nd = json_hex(json_get(c, "decoded_hex"), dec, sizeof dec);
        const size_t ne = json_hex(json_get(c, "encoded_hex"), enc, sizeof enc);
        const size_t n = spidar_cobs_encode(dec, nd, out, sizeof out);
        CHECK(bytes_equal(out, n, enc, ne), "cobs encode %s", name_of(c));
        size_t m = 0;
        const bool ok = spidar_cobs_decode(enc, ne, out, sizeof out, &m);
        CHECK(ok && bytes_equal(out, m, dec, nd), "cobs decode %s", name_of(c));
    }
    for (int i = 0; i < json_count(invalid); i++) {
        const json_t *c = json_at(invalid, i);
        uint8_t enc[BUF], out[BUF];
        size_t m;
        const size_t ne = json_hex(json_get(c, "encoded_hex"), enc, sizeof enc);
        CHECK(!spidar_cobs_decode(enc, ne, out, sizeof out, &m), "cobs rejects %s", name_of(c));
    }
}

static float fnum(const json_t *fields, const char *key) { return (float)json_num(json_get(fields, key)); }
static unsigned unum(const json_t *fields, const char *key) { return (unsigned)json_num(json_get(fields, key)); }

/* Packs the message described by fields with the C packers. */
static size_t pack_fields(const char *msg, const json_t *f, uint8_t *p)
{
    if (!strcmp(msg, "HELLO"))
        return spidar_pack_hello((uint8_t)unum(f, "version"), p);
    if (!strcmp(msg, "CONFIG")) {
        const spidar_config_t m = {fnum(f, "t_min"), fnum(f, "t_max"), (uint16_t)unum(f, "watchdog_ms"),
                                   (uint16_t)unum(f, "stream_hz")};
        return spidar_pack_config(&m, p);
    }
    if (!strcmp(msg, "ARM") || !strcmp(msg, "DISARM"))
        return 0;
    if (!strcmp(msg, "FORCE")) {
        spidar_force_t m;
        json_floats(json_get(f, "force"), &m.force[0][0], 6);
        return spidar_pack_force(&m, p);
    }
    if (!strcmp(msg, "PING"))
        return spidar_pack_ping(unum(f, "token"), p);
    if (!strcmp(msg, "INFO")) {
        spidar_info_t m;
        m.version = (uint8_t)unum(f, "version");
        m.device_id = unum(f, "device_id");
        m.loop_hz = (uint16_t)unum(f, "loop_hz");
        m.max_payload = (uint16_t)unum(f, "max_payload");
        m.geom.metres_per_count = fnum(f, "metres_per_count");
        m.geom.grip_radius = fnum(f, "grip_radius");
        m.geom.tension_floor = fnum(f, "tension_floor");
        m.geom.tension_ceiling = fnum(f, "tension_ceiling");
        json_floats(json_get(f, "anchors"), &m.geom.anchor[0][0][0], 24);
        json_floats(json_get(f, "home"), &m.geom.home[0][0], 6);
        return spidar_pack_info(&m, p);
    }
    if (!strcmp(msg, "STATE")) {
        spidar_state_t m;
        m.time_us = unum(f, "time_us");
        for (int i = 0; i < SPIDAR_WIRES; i++)
            m.enc[i] = (int32_t)json_num(json_at(json_get(f, "enc"), i));
        json_floats(json_get(f, "tension"), m.tension, 8);
        json_floats(json_get(f, "pos"), &m.pos[0][0], 6);
        m.flags = (uint16_t)unum(f, "flags");
        m.pos_status[0] = (uint8_t)json_num(json_at(json_get(f, "pos_status"), 0));
        m.pos_status[1] = (uint8_t)json_num(json_at(json_get(f, "pos_status"), 1));
        m.rx_errors = (uint16_t)unum(f, "rx_errors");
        m.last_force_seq = (uint8_t)unum(f, "last_force_seq");
        return spidar_pack_state(&m, p);
    }
    if (!strcmp(msg, "PONG")) {
        const spidar_pong_t m = {unum(f, "token"), unum(f, "time_us")};
        return spidar_pack_pong(&m, p);
    }
    if (!strcmp(msg, "ACK")) {
        const spidar_ack_t m = {(uint8_t)unum(f, "type"), (uint8_t)unum(f, "seq")};
        return spidar_pack_ack(&m, p);
    }
    if (!strcmp(msg, "NAK")) {
        const spidar_nak_t m = {(uint8_t)unum(f, "type"), (uint8_t)unum(f, "seq"), (uint8_t)unum(f, "reason")};
        return spidar_pack_nak(&m, p);
    }
    if (!strcmp(msg, "FAULT")) {
        const spidar_fault_t m = {(uint8_t)unum(f, "code"), (uint16_t)unum(f, "detail")};
        return spidar_pack_fault(&m, p);
    }
    CHECK(false, "unknown message %s in vectors", msg);
    return 0;
}

/* Unpacks the payload with the C unpackers and packs it again: the round trip must be
 * exact, and a few fields are compared with the JSON directly. */
static bool unpack_repack(const char *msg, const json_t *f, const uint8_t *p, size_t n, uint8_t *out, size_t *m)
{
    if (!strcmp(msg, "HELLO")) {
        uint8_t v;
        if (!spidar_unpack_hello(p, n, &v))
            return false;
        *m = spidar_pack_hello(v, out);
        return v == unum(f, "version");
    }
    if (!strcmp(msg, "CONFIG")) {
        spidar_config_t c;
        if (!spidar_unpack_config(p, n, &c))
            return false;
        *m = spidar_pack_config(&c, out);
        return c.t_min == fnum(f, "t_min") && c.t_max == fnum(f, "t_max") && c.watchdog_ms == unum(f, "watchdog_ms");
    }
    if (!strcmp(msg, "ARM") || !strcmp(msg, "DISARM")) {
        *m = 0;
        return n == 0;
    }
    if (!strcmp(msg, "FORCE")) {
        spidar_force_t c;
        float want[6];
        if (!spidar_unpack_force(p, n, &c))
            return false;
        *m = spidar_pack_force(&c, out);
        json_floats(json_get(f, "force"), want, 6);
        return memcmp(want, c.force, sizeof want) == 0;
    }
    if (!strcmp(msg, "PING")) {
        uint32_t t;
        if (!spidar_unpack_ping(p, n, &t))
            return false;
        *m = spidar_pack_ping(t, out);
        return t == unum(f, "token");
    }
    if (!strcmp(msg, "INFO")) {
        spidar_info_t c;
        if (!spidar_unpack_info(p, n, &c))
            return false;
        *m = spidar_pack_info(&c, out);
        return c.device_id == unum(f, "device_id") && c.geom.grip_radius == fnum(f, "grip_radius");
    }
    if (!strcmp(msg, "STATE")) {
        spidar_state_t c;
        if (!spidar_unpack_state(p, n, &c))
            return false;
        *m = spidar_pack_state(&c, out);
        return c.time_us == unum(f, "time_us") && c.flags == unum(f, "flags") &&
               c.enc[6] == (int32_t)json_num(json_at(json_get(f, "enc"), 6));
    }
    if (!strcmp(msg, "PONG")) {
        spidar_pong_t c;
        if (!spidar_unpack_pong(p, n, &c))
            return false;
        *m = spidar_pack_pong(&c, out);
        return c.time_us == unum(f, "time_us");
    }
    if (!strcmp(msg, "ACK")) {
        spidar_ack_t c;
        if (!spidar_unpack_ack(p, n, &c))
            return false;
        *m = spidar_pack_ack(&c, out);
        return c.type == unum(f, "type");
    }
    if (!strcmp(msg, "NAK")) {
        spidar_nak_t c;
        if (!spidar_unpack_nak(p, n, &c))
            return false;
        *m = spidar_pack_nak(&c, out);
        return c.reason == unum(f, "reason");
    }
    if (!strcmp(msg, "FAULT")) {
        spidar_fault_t c;
        if (!spidar_unpack_fault(p, n, &c))
            return false;
        *m = spidar_pack_fault(&c, out);
        return c.detail == unum(f, "detail");
    }
    return false;
}

static void test_frames(const json_t *cases)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        const char *msg = json_str(json_get(c, "message"));
        const json_t *fields = json_get(c, "fields");
        uint8_t payload[BUF], wire[BUF], out[BUF];
        const size_t np = json_hex(json_get(c, "payload_hex"), payload, sizeof payload);
        const size_t nw = json_hex(json_get(c, "wire_hex"), wire, sizeof wire);
        const uint8_t type = (uint8_t)json_num(json_get(c, "type"));
        const uint8_t seq = (uint8_t)json_num(json_get(c, "seq"));

        const size_t n = pack_fields(msg, fields, out);
        CHECK(bytes_equal(out, n, payload, np), "pack %s", name_of(c));
        size_t m = 0;
        CHECK(unpack_repack(msg, fields, payload, np, out, &m) && bytes_equal(out, m, payload, np),
              "unpack %s", name_of(c));

        const size_t ne = spidar_frame_encode(type, seq, payload, np, out, sizeof out);
        CHECK(bytes_equal(out, ne, wire, nw), "frame encode %s", name_of(c));
        spidar_frame_t f;
        const spidar_frame_status_t s = spidar_frame_decode(wire, nw - 1, &f);
        CHECK(s == SPIDAR_FRAME_OK && f.type == type && f.seq == seq && bytes_equal(f.payload, f.len, payload, np),
              "frame decode %s (status %d)", name_of(c), s);
    }
}

static void test_bad_frames(const json_t *cases)
{
    static const struct { const char *name; spidar_frame_status_t status; } errors[] = {
        {"bad_cobs", SPIDAR_FRAME_BAD_COBS}, {"bad_crc", SPIDAR_FRAME_BAD_CRC},
        {"too_short", SPIDAR_FRAME_TOO_SHORT}, {"oversize", SPIDAR_FRAME_OVERSIZE}};
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        uint8_t wire[BUF];
        const size_t nw = json_hex(json_get(c, "wire_hex"), wire, sizeof wire);
        const char *want = json_str(json_get(c, "error"));
        spidar_frame_status_t expected = SPIDAR_FRAME_OK;
        for (size_t k = 0; k < sizeof errors / sizeof errors[0]; k++)
            if (!strcmp(errors[k].name, want))
                expected = errors[k].status;
        spidar_frame_t f;
        const spidar_frame_status_t s = spidar_frame_decode(wire, nw - 1, &f);
        CHECK(s == expected, "bad frame %s: status %d, want %s", name_of(c), s, want);
    }
}

static void test_streams(const json_t *cases)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        const json_t *chunks = json_get(c, "chunks_hex"), *frames = json_get(c, "frames");
        spidar_stream_t s;
        spidar_stream_init(&s);
        int got_frames = 0;
        for (int k = 0; k < json_count(chunks); k++) {
            uint8_t data[BUF];
            size_t n = json_hex(json_at(chunks, k), data, sizeof data);
            const uint8_t *p = data;
            while (n > 0) {
                bool got;
                const size_t used = spidar_stream_feed(&s, p, n, &got);
                p += used;
                n -= used;
                if (!got)
                    continue;
                if (!CHECK(got_frames < json_count(frames), "stream %s: extra frame", name_of(c)))
                    continue;
                const json_t *w = json_at(frames, got_frames++);
                uint8_t payload[BUF];
                const size_t np = json_hex(json_get(w, "payload_hex"), payload, sizeof payload);
                CHECK(s.frame.type == json_num(json_get(w, "type")) && s.frame.seq == json_num(json_get(w, "seq")) &&
                          bytes_equal(s.frame.payload, s.frame.len, payload, np),
                      "stream %s: frame %d", name_of(c), got_frames - 1);
            }
        }
        const json_t *want = json_get(c, "counters");
        const spidar_stream_counters_t *k = &s.counters;
        CHECK(got_frames == json_count(frames), "stream %s: %d frames", name_of(c), got_frames);
        CHECK(k->frames == unum(want, "frames") && k->bad_cobs == unum(want, "bad_cobs") &&
                  k->bad_crc == unum(want, "bad_crc") && k->too_short == unum(want, "too_short") &&
                  k->oversize == unum(want, "oversize"),
              "stream %s: counters %u/%u/%u/%u/%u", name_of(c), k->frames, k->bad_cobs, k->bad_crc,
              k->too_short, k->oversize);
    }
}

static void test_geometry(const json_t *g, const json_t *lengths)
{
    spidar_geometry_t d, want;
    spidar_geometry_default(&d);
    json_floats(json_get(g, "anchors"), &want.anchor[0][0][0], 24);
    json_floats(json_get(g, "home"), &want.home[0][0], 6);
    CHECK(memcmp(want.anchor, d.anchor, sizeof d.anchor) == 0, "default anchors match the vectors");
    CHECK(memcmp(want.home, d.home, sizeof d.home) == 0, "default home matches the vectors");
    CHECK(d.metres_per_count == fnum(g, "metres_per_count") && d.grip_radius == fnum(g, "grip_radius") &&
              d.tension_floor == fnum(g, "tension_floor") && d.tension_ceiling == fnum(g, "tension_ceiling"),
          "default scalars match the vectors");
    for (int i = 0; i < json_count(lengths); i++) {
        const json_t *c = json_at(lengths, i);
        const int hand = (int)json_num(json_get(c, "hand"));
        int32_t counts[4];
        float want_l[4], got[4];
        for (int w = 0; w < 4; w++)
            counts[w] = (int32_t)json_num(json_at(json_get(c, "counts"), w));
        json_floats(json_get(c, "lengths"), want_l, 4);
        spidar_lengths_from_counts(&d, hand, counts, got);
        const double tol = json_num(json_get(c, "tolerance_m"));
        for (int w = 0; w < 4; w++)
            CHECK(fabs(got[w] - want_l[w]) <= tol, "lengths_from_counts %d wire %d: %.7f vs %.7f", i, w, got[w], want_l[w]);
    }
}

static int status_code(const char *name)
{
    static const char *names[] = {"ok", "singular", "not_converged", "residual", "outside", "bad_input"};
    for (int i = 0; i < 6; i++)
        if (!strcmp(names[i], name))
            return i;
    return -1;
}

static void test_position(const json_t *cases)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        float anchors[4][3], lengths[4];
        json_floats(json_get(c, "anchors"), &anchors[0][0], 12);
        json_floats(json_get(c, "lengths"), lengths, 4);
        spidar_pos_result_t r;
        const int s = spidar_position_solve(anchors, lengths, fnum(c, "grip_radius"), &r);
        const int want = status_code(json_str(json_get(c, "status")));
        CHECK(s == want, "position %s: status %d want %d", name_of(c), s, want);
        if (want != SPIDAR_POS_OK)
            continue;
        float p[3];
        json_floats(json_get(c, "position"), p, 3);
        const double err = sqrt(pow(r.pos[0] - p[0], 2) + pow(r.pos[1] - p[1], 2) + pow(r.pos[2] - p[2], 2));
        CHECK(err <= json_num(json_get(c, "tolerance_m")), "position %s: error %.3g m", name_of(c), err);
    }
}

static void test_tension(const json_t *cases)
{
    for (int i = 0; i < json_count(cases); i++) {
        const json_t *c = json_at(cases, i);
        float anchors[4][3], pos[3], force[3], t_prev[4];
        json_floats(json_get(c, "anchors"), &anchors[0][0], 12);
        json_floats(json_get(c, "position"), pos, 3);
        json_floats(json_get(c, "force"), force, 3);
        json_floats(json_get(c, "t_prev"), t_prev, 4);
        const float t_min = fnum(c, "t_min"), t_max = fnum(c, "t_max");
        spidar_tension_result_t r;
        spidar_tension_solve(anchors, pos, force, t_prev, t_min, t_max, &r);
        CHECK(r.fault == (bool)json_num(json_get(c, "fault")), "tension %s: fault %d", name_of(c), r.fault);
        CHECK(r.clamped == (bool)json_num(json_get(c, "clamped")), "tension %s: clamped %d", name_of(c), r.clamped);
        for (int w = 0; w < 4; w++)
            CHECK(r.t[w] >= t_min && r.t[w] <= t_max, "tension %s: wire %d = %g out of bounds", name_of(c), w, r.t[w]);
        const json_t *expect = json_get(c, "tensions");
        if (expect->kind == JSON_NULL)
            continue;
        float want[4];
        json_floats(expect, want, 4);
        const double tol = json_num(json_get(c, "tolerance_n"));
        for (int w = 0; w < 4; w++)
            CHECK(fabs(r.t[w] - want[w]) <= tol, "tension %s: wire %d = %.5f want %.5f", name_of(c), w, r.t[w], want[w]);
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s spidar-vectors.json\n", argv[0]);
        return 2;
    }
    json_t *v = json_load(argv[1]);
    CHECK(json_num(json_get(v, "protocol_version")) == SPIDAR_PROTOCOL_VERSION, "protocol version");
    test_crc(json_get(v, "crc16"));
    test_cobs(json_get(v, "cobs"), json_get(v, "cobs_invalid"));
    test_frames(json_get(v, "frames"));
    test_bad_frames(json_get(v, "bad_frames"));
    test_streams(json_get(v, "stream"));
    test_geometry(json_get(v, "geometry"), json_get(v, "lengths_from_counts"));
    test_position(json_get(v, "position"));
    test_tension(json_get(v, "tension"));
    json_free(v);
    return check_done("vectors");
}

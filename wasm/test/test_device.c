/* The device state machine through its byte interface, as a host sees it: HELLO -> INFO,
 * CONFIG, ARM, FORCE -> tensions, watchdog trip, DISARM, PING -> PONG, malformed input
 * -> error counter, position faults, chunking, back-pressure and clock wrap. Every tick
 * also checks the tensions are finite and within [t_min, t_max]. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "device.h"
#include "fmath.h"
#include "frame.h"
#include "messages.h"
#include "stream.h"

#define DEVICE_ID 0x53504431u

typedef struct {
    spidar_device_t dev;
    uint32_t now;
    int32_t enc[SPIDAR_WIRES];
    float t[SPIDAR_WIRES];
    uint8_t host_seq;
    uint8_t pending[8192]; /* host -> device bytes not yet delivered */
    size_t npending;
    size_t chunk;  /* bytes delivered per tick (0: all) */
    size_t tx_cap; /* device -> host bytes per tick */
    spidar_stream_t host;
    int count[256];            /* frames received, by type */
    spidar_frame_t last[256];  /* the last frame of each type */
    uint8_t order[64];         /* types of the most recent non-STATE frames */
    int norder;
    int seq_gaps;              /* device seq numbers not consecutive */
    int have_seq;
    uint8_t next_seq;
    long bound_violations;
} rig_t;

static rig_t g_rig; /* large; one at a time */

static rig_t *rig_new(void)
{
    rig_t *r = &g_rig;
    memset(r, 0, sizeof *r);
    spidar_device_init(&r->dev, NULL, DEVICE_ID);
    spidar_stream_init(&r->host);
    r->now = 1000000;
    r->tx_cap = 4096;
    return r;
}

static uint8_t rig_send(rig_t *r, uint8_t type, const uint8_t *payload, size_t len)
{
    const uint8_t seq = r->host_seq++;
    r->npending += spidar_frame_encode(type, seq, payload, len, r->pending + r->npending,
                                       sizeof r->pending - r->npending);
    return seq;
}

static void rig_raw(rig_t *r, const uint8_t *bytes, size_t n)
{
    memcpy(r->pending + r->npending, bytes, n);
    r->npending += n;
}

static void on_host_frame(rig_t *r, const spidar_frame_t *f)
{
    r->count[f->type]++;
    r->last[f->type] = *f;
    if (f->type != SPIDAR_MSG_STATE && r->norder < (int)sizeof r->order)
        r->order[r->norder++] = f->type;
    if (r->have_seq && f->seq != r->next_seq)
        r->seq_gaps++;
    r->have_seq = 1;
    r->next_seq = (uint8_t)(f->seq + 1);
}

/* One 1 ms tick. */
static void rig_tick(rig_t *r)
{
    size_t n = r->npending;
    if (r->chunk && n > r->chunk)
        n = r->chunk;
    uint8_t tx[4096];
    const size_t got = spidar_device_step(&r->dev, r->now, r->enc, r->pending, n, tx, r->tx_cap, r->t);
    memmove(r->pending, r->pending + n, r->npending - n);
    r->npending -= n;
    for (int i = 0; i < SPIDAR_WIRES; i++)
        r->bound_violations += !(spidar_isfinite(r->t[i]) && r->t[i] >= r->dev.config.t_min &&
                                 r->t[i] <= r->dev.config.t_max);
    for (size_t at = 0; at < got;) {
        bool frame;
        at += spidar_stream_feed(&r->host, tx + at, got - at, &frame);
        if (frame)
            on_host_frame(r, &r->host.frame);
    }
    r->now += 1000;
}

static void rig_run(rig_t *r, int ms)
{
    for (int i = 0; i < ms; i++)
        rig_tick(r);
}

static void clear_counts(rig_t *r)
{
    memset(r->count, 0, sizeof r->count);
    r->norder = 0;
}

static spidar_state_t last_state(const rig_t *r)
{
    spidar_state_t s;
    memset(&s, 0, sizeof s);
    const spidar_frame_t *f = &r->last[SPIDAR_MSG_STATE];
    CHECK(spidar_unpack_state(f->payload, f->len, &s), "STATE unpacks");
    return s;
}

static void send_hello(rig_t *r, uint8_t version)
{
    uint8_t p[SPIDAR_LEN_HELLO];
    rig_send(r, SPIDAR_MSG_HELLO, p, spidar_pack_hello(version, p));
}

static uint8_t send_config(rig_t *r, float t_min, float t_max, uint16_t wd_ms, uint16_t hz)
{
    const spidar_config_t c = {t_min, t_max, wd_ms, hz};
    uint8_t p[SPIDAR_LEN_CONFIG];
    return rig_send(r, SPIDAR_MSG_CONFIG, p, spidar_pack_config(&c, p));
}

static uint8_t send_force(rig_t *r, const float f0[3], const float f1[3])
{
    spidar_force_t m;
    for (int k = 0; k < 3; k++) {
        m.force[0][k] = f0[k];
        m.force[1][k] = f1[k];
    }
    uint8_t p[SPIDAR_LEN_FORCE];
    return rig_send(r, SPIDAR_MSG_FORCE, p, spidar_pack_force(&m, p));
}

static bool last_nak_is(const rig_t *r, uint8_t type, uint8_t reason)
{
    spidar_nak_t n;
    const spidar_frame_t *f = &r->last[SPIDAR_MSG_NAK];
    return spidar_unpack_nak(f->payload, f->len, &n) && n.type == type && n.reason == reason;
}

static bool last_ack_is(const rig_t *r, uint8_t type, uint8_t seq)
{
    spidar_ack_t a;
    const spidar_frame_t *f = &r->last[SPIDAR_MSG_ACK];
    return spidar_unpack_ack(f->payload, f->len, &a) && a.type == type && a.seq == seq;
}

static uint8_t last_fault(const rig_t *r, uint16_t *detail)
{
    spidar_fault_t m = {0, 0};
    const spidar_frame_t *f = &r->last[SPIDAR_MSG_FAULT];
    spidar_unpack_fault(f->payload, f->len, &m);
    *detail = m.detail;
    return m.code;
}

static bool all_t(const rig_t *r, int from, int to, float v)
{
    for (int i = from; i < to; i++)
        if (r->t[i] != v)
            return false;
    return true;
}

/* Resultant force of one hand's tensions at the grip position the device computed. */
static void hand_force(const rig_t *r, int h, float f[3])
{
    const float *p = r->dev.pos[h].pos;
    f[0] = f[1] = f[2] = 0;
    for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++) {
        const float *a = r->dev.geom.anchor[h][w];
        const float d[3] = {a[0] - p[0], a[1] - p[1], a[2] - p[2]};
        const float len = spidar_sqrtf(spidar_dot3(d, d));
        for (int k = 0; k < 3; k++)
            f[k] += r->t[h * 4 + w] * d[k] / len;
    }
}

/* Brings a rig to: session open, configured with the defaults, armed. */
static void open_and_arm(rig_t *r)
{
    send_hello(r, SPIDAR_PROTOCOL_VERSION);
    send_config(r, 0.5f, 20.0f, 100, 500);
    rig_send(r, SPIDAR_MSG_ARM, NULL, 0);
    rig_tick(r);
}

static void test_boot_and_hello(void)
{
    rig_t *r = rig_new();
    rig_run(r, 50);
    CHECK(r->host.counters.frames == 0, "silent before HELLO");
    CHECK(all_t(r, 0, 8, 0.5f), "boot: all wires at the default t_min");

    uint8_t p[SPIDAR_LEN_PING];
    rig_send(r, SPIDAR_MSG_PING, p, spidar_pack_ping(0xCAFEF00Du, p));
    rig_tick(r);
    spidar_pong_t pong;
    const spidar_frame_t *f = &r->last[SPIDAR_MSG_PONG];
    CHECK(r->count[SPIDAR_MSG_PONG] == 1 && spidar_unpack_pong(f->payload, f->len, &pong) &&
              pong.token == 0xCAFEF00Du && pong.time_us == r->now - 1000,
          "PING before HELLO answered with PONG (token, device time)");

    send_hello(r, SPIDAR_PROTOCOL_VERSION);
    rig_tick(r);
    spidar_info_t info;
    f = &r->last[SPIDAR_MSG_INFO];
    CHECK(r->count[SPIDAR_MSG_INFO] == 1 && spidar_unpack_info(f->payload, f->len, &info), "HELLO -> INFO");
    spidar_geometry_t g;
    spidar_geometry_default(&g);
    CHECK(info.version == SPIDAR_PROTOCOL_VERSION && info.device_id == DEVICE_ID && info.loop_hz == 1000 &&
              info.max_payload == SPIDAR_MAX_PAYLOAD && memcmp(&info.geom, &g, sizeof g) == 0,
          "INFO carries version, id, loop rate and geometry");

    clear_counts(r);
    rig_run(r, 100);
    CHECK(r->count[SPIDAR_MSG_STATE] == 50, "STATE at 500 Hz by default (%d in 100 ms)", r->count[SPIDAR_MSG_STATE]);
    const spidar_state_t s = last_state(r);
    CHECK(s.flags == SPIDAR_FLAG_SESSION_OPEN, "flags: session open only (%#x)", s.flags);
    CHECK(s.pos_status[0] == 0 && s.pos_status[1] == 0 && fabsf(s.pos[0][0] - 0.25f) < 1e-4f &&
              fabsf(s.pos[1][0] + 0.25f) < 1e-4f && fabsf(s.pos[0][1] - 0.35f) < 1e-4f,
          "zero counts: both grips at home");
    CHECK(s.tension[3] == 0.5f && (s.time_us == r->now - 1000 || s.time_us == r->now - 2000),
          "STATE reports tensions and the device time of its tick");
    CHECK(r->seq_gaps == 0, "device seq numbers consecutive");
}

static void test_version_mismatch(void)
{
    rig_t *r = rig_new();
    send_hello(r, 2);
    rig_run(r, 20);
    CHECK(r->count[SPIDAR_MSG_INFO] == 1 && r->norder == 2 && r->order[0] == SPIDAR_MSG_INFO &&
              r->order[1] == SPIDAR_MSG_NAK && last_nak_is(r, SPIDAR_MSG_HELLO, SPIDAR_NAK_VERSION),
          "HELLO v2 -> INFO then NAK(version)");
    CHECK(r->count[SPIDAR_MSG_STATE] == 0 && !r->dev.session_open, "no session, no STATE");
    rig_send(r, SPIDAR_MSG_ARM, NULL, 0);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_ARM, SPIDAR_NAK_NO_SESSION) && !r->dev.armed, "ARM without session refused");
}

static void test_config(void)
{
    rig_t *r = rig_new();
    send_config(r, 0.5f, 20.0f, 100, 500);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_CONFIG, SPIDAR_NAK_NO_SESSION), "CONFIG before HELLO refused");
    send_hello(r, SPIDAR_PROTOCOL_VERSION);
    rig_send(r, SPIDAR_MSG_ARM, NULL, 0);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_ARM, SPIDAR_NAK_NO_CONFIG) && !r->dev.armed, "ARM before CONFIG refused");

    static const struct { float lo, hi; uint16_t wd, hz; const char *what; } bad[] = {
        {5.0f, 1.0f, 100, 500, "t_min > t_max"},  {0.05f, 20.0f, 100, 500, "t_min below the floor"},
        {0.5f, 30.0f, 100, 500, "t_max above the ceiling"}, {NAN, 20.0f, 100, 500, "NaN t_min"},
        {0.5f, INFINITY, 100, 500, "infinite t_max"}, {0.5f, 20.0f, 5, 500, "watchdog too short"},
        {0.5f, 20.0f, 2000, 500, "watchdog too long"}, {0.5f, 20.0f, 100, 0, "stream 0 Hz"},
        {0.5f, 20.0f, 100, 1001, "stream above the loop rate"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        send_config(r, bad[i].lo, bad[i].hi, bad[i].wd, bad[i].hz);
        rig_tick(r);
        CHECK(last_nak_is(r, SPIDAR_MSG_CONFIG, SPIDAR_NAK_BAD_VALUE) && !r->dev.config_valid, "CONFIG %s refused",
              bad[i].what);
    }
    uint8_t p[SPIDAR_LEN_CONFIG + 1] = {0};
    rig_send(r, SPIDAR_MSG_CONFIG, p, sizeof p);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_CONFIG, SPIDAR_NAK_BAD_LENGTH), "CONFIG of 13 bytes refused");

    const uint8_t seq = send_config(r, 1.0f, 15.0f, 50, 100);
    rig_tick(r);
    CHECK(last_ack_is(r, SPIDAR_MSG_CONFIG, seq) && r->dev.config_valid, "valid CONFIG acknowledged");
    CHECK(all_t(r, 0, 8, 1.0f), "disarmed wires follow the new t_min");
    clear_counts(r);
    rig_run(r, 100);
    CHECK(r->count[SPIDAR_MSG_STATE] == 10, "STATE at the configured 100 Hz (%d)", r->count[SPIDAR_MSG_STATE]);
    CHECK(last_state(r).flags == (SPIDAR_FLAG_SESSION_OPEN | SPIDAR_FLAG_CONFIG_VALID), "flags: config valid");

    rig_send(r, SPIDAR_MSG_ARM, NULL, 0);
    send_config(r, 0.5f, 20.0f, 100, 500);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_CONFIG, SPIDAR_NAK_ARMED) && r->dev.config.t_min == 1.0f,
          "CONFIG while armed refused");
}

static void test_arm_force(void)
{
    rig_t *r = rig_new();
    open_and_arm(r);
    CHECK(r->dev.armed && r->count[SPIDAR_MSG_ACK] == 2, "CONFIG and ARM acknowledged");
    const float up[3] = {0, 0, 5}, zero[3] = {0, 0, 0};
    uint8_t seq = 0;
    for (int i = 0; i < 20; i++) { /* stream FORCE at 500 Hz for 40 ms */
        seq = send_force(r, up, zero);
        rig_run(r, 2);
    }
    float f[3];
    hand_force(r, 0, f);
    CHECK(fabsf(f[0]) < 0.05f && fabsf(f[1]) < 0.05f && fabsf(f[2] - 5.0f) < 0.05f,
          "hand 0 renders 5 N up: (%.3f %.3f %.3f)", f[0], f[1], f[2]);
    hand_force(r, 1, f);
    CHECK(sqrtf(spidar_dot3(f, f)) < 0.01f, "hand 1 renders zero force (|f| = %.4f)", sqrtf(spidar_dot3(f, f)));
    const spidar_state_t s = last_state(r);
    CHECK(s.flags == (SPIDAR_FLAG_SESSION_OPEN | SPIDAR_FLAG_CONFIG_VALID | SPIDAR_FLAG_ARMED),
          "flags: armed, nothing clamped (%#x)", s.flags);
    CHECK(s.last_force_seq == seq, "STATE echoes the last FORCE seq");
    bool above_min = false;
    for (int w = 0; w < 4; w++)
        above_min = above_min || s.tension[w] > 1.0f;
    CHECK(above_min, "STATE reports the working tensions");

    const float big[3] = {300, 0, 0};
    send_force(r, big, zero);
    rig_run(r, 2);
    CHECK(last_state(r).flags & SPIDAR_FLAG_CLAMPED_H0, "300 N: hand 0 clamped");
    CHECK(!(last_state(r).flags & SPIDAR_FLAG_CLAMPED_H1), "hand 1 not clamped");

    /* NaN: rejected, all wires to t_min, fault reported; a valid FORCE recovers. */
    const float bad[3] = {0, NAN, 0};
    const uint8_t bad_seq = send_force(r, up, bad);
    rig_run(r, 2);
    uint16_t detail;
    const uint8_t code = last_fault(r, &detail);
    CHECK(code == SPIDAR_FAULT_BAD_FORCE && detail == bad_seq, "NaN FORCE -> FAULT(bad force, seq)");
    CHECK(all_t(r, 0, 8, 0.5f) && (last_state(r).flags & SPIDAR_FLAG_FORCE_FAULT), "and all wires at t_min");
    send_force(r, up, zero);
    rig_run(r, 2);
    CHECK(!(last_state(r).flags & SPIDAR_FLAG_FORCE_FAULT) && !all_t(r, 0, 4, 0.5f), "a valid FORCE recovers");
    const float inf[3] = {INFINITY, 0, 0};
    send_force(r, inf, zero);
    rig_run(r, 1);
    CHECK(all_t(r, 0, 8, 0.5f), "infinite FORCE -> t_min");

    uint8_t short_force[SPIDAR_LEN_FORCE - 4] = {0};
    rig_send(r, SPIDAR_MSG_FORCE, short_force, sizeof short_force);
    rig_tick(r);
    CHECK(last_nak_is(r, SPIDAR_MSG_FORCE, SPIDAR_NAK_BAD_LENGTH), "short FORCE -> NAK(bad length)");

    const uint8_t dseq = rig_send(r, SPIDAR_MSG_DISARM, NULL, 0);
    rig_tick(r);
    CHECK(last_ack_is(r, SPIDAR_MSG_DISARM, dseq) && !r->dev.armed && all_t(r, 0, 8, 0.5f), "DISARM -> ACK, t_min");
    clear_counts(r);
    send_force(r, up, up);
    rig_run(r, 5);
    CHECK(all_t(r, 0, 8, 0.5f) && r->norder == 0, "FORCE while disarmed ignored, no reply");
    CHECK(r->bound_violations == 0, "tensions within bounds throughout");
}

static void test_watchdog_trip(void)
{
    rig_t *r = rig_new();
    open_and_arm(r);
    const float up[3] = {0, 0, 5}, zero[3] = {0, 0, 0};
    send_force(r, up, up);
    rig_run(r, 100); /* 100 ms window, not yet exceeded */
    CHECK(r->dev.armed && r->count[SPIDAR_MSG_FAULT] == 0, "armed for the whole window");
    rig_run(r, 2);
    uint16_t detail;
    const uint8_t code = last_fault(r, &detail);
    CHECK(!r->dev.armed && code == SPIDAR_FAULT_WATCHDOG && detail >= 100 && detail <= 102,
          "no FORCE for > 100 ms -> FAULT(watchdog, %u ms)", detail);
    CHECK(all_t(r, 0, 8, 0.5f), "tripped: all wires at t_min");
    rig_run(r, 2);
    CHECK(last_state(r).flags == (SPIDAR_FLAG_SESSION_OPEN | SPIDAR_FLAG_CONFIG_VALID | SPIDAR_FLAG_WATCHDOG_TRIPPED),
          "flags: tripped, not armed (%#x)", last_state(r).flags);
    send_force(r, up, up);
    rig_run(r, 3);
    CHECK(all_t(r, 0, 8, 0.5f), "FORCE after the trip ignored");
    rig_send(r, SPIDAR_MSG_DISARM, NULL, 0);
    rig_run(r, 2);
    CHECK(last_state(r).flags & SPIDAR_FLAG_WATCHDOG_TRIPPED, "DISARM leaves the trip latched");
    rig_send(r, SPIDAR_MSG_ARM, NULL, 0);
    rig_run(r, 2);
    CHECK(r->dev.armed && !(last_state(r).flags & SPIDAR_FLAG_WATCHDOG_TRIPPED), "ARM clears the trip");
    for (int i = 0; i < 100; i++) { /* a 30 Hz page keeps it alive */
        if (i % 33 == 0)
            send_force(r, up, zero);
        rig_tick(r);
    }
    CHECK(r->dev.armed, "FORCE every 33 ms keeps the device armed");
}

static void test_hello_disarms(void)
{
    rig_t *r = rig_new();
    open_and_arm(r);
    send_hello(r, SPIDAR_PROTOCOL_VERSION);
    rig_tick(r);
    CHECK(!r->dev.armed && !r->dev.config_valid && r->dev.session_open, "HELLO while armed: new session, disarmed");
}

static void test_garbage(void)
{
    rig_t *r = rig_new();
    send_hello(r, SPIDAR_PROTOCOL_VERSION);
    rig_run(r, 4);
    CHECK(last_state(r).rx_errors == 0, "no errors yet");
    const uint8_t noise[] = {0x13, 0x37, 0x00, 0x05, 0x01, 0x02, 0x00, 0x02, 0x00};
    rig_raw(r, noise, sizeof noise);
    rig_run(r, 4);
    CHECK(last_state(r).rx_errors == 3, "three bad frames counted (%u)", last_state(r).rx_errors);
    rig_send(r, 0x42, NULL, 0);
    rig_run(r, 4);
    CHECK(last_nak_is(r, 0x42, SPIDAR_NAK_UNKNOWN_TYPE) && last_state(r).rx_errors == 4, "unknown type -> NAK, counted");
    rig_send(r, SPIDAR_MSG_STATE, NULL, 0);
    rig_run(r, 4);
    CHECK(last_nak_is(r, SPIDAR_MSG_STATE, SPIDAR_NAK_UNKNOWN_TYPE), "device-to-host type from the host -> NAK");
    uint8_t p[SPIDAR_LEN_PING];
    rig_send(r, SPIDAR_MSG_PING, p, spidar_pack_ping(7, p));
    rig_run(r, 2);
    CHECK(r->count[SPIDAR_MSG_PONG] == 1, "and the device still answers");
}

static void test_position_fault(void)
{
    rig_t *r = rig_new();
    open_and_arm(r);
    const float up[3] = {0, 0, 5};
    send_force(r, up, up);
    rig_run(r, 2);
    r->enc[5] += 2000; /* a wire of hand 1 slips by 6 cm */
    send_force(r, up, up);
    rig_run(r, 2);
    uint16_t detail;
    const uint8_t code = last_fault(r, &detail);
    const spidar_state_t s = last_state(r);
    CHECK(code == SPIDAR_FAULT_POSITION && detail == (1 << 8 | SPIDAR_POS_RESIDUAL),
          "slipped wire -> FAULT(position, hand 1, residual) (%#x)", detail);
    CHECK(s.pos_status[1] == SPIDAR_POS_RESIDUAL && s.pos_status[0] == SPIDAR_POS_OK, "STATE shows which hand");
    CHECK(all_t(r, 4, 8, 0.5f) && !all_t(r, 0, 4, 0.5f), "that hand at t_min, the other still driven");
    CHECK((s.flags & SPIDAR_FLAG_CLAMPED_H1) && !(s.flags & SPIDAR_FLAG_CLAMPED_H0), "and flagged clamped");
    const int faults = r->count[SPIDAR_MSG_FAULT];
    rig_run(r, 10);
    CHECK(r->count[SPIDAR_MSG_FAULT] == faults, "the fault is reported once, not every tick");
}

/* The exchange delivered one byte per tick, and read back through a 32-byte-per-tick
 * (32 kB/s) transport, slower than the 50 kB/s STATE stream: same behaviour, nothing
 * lost, and STATE thins out instead of piling up. */
static void test_chunking_and_backpressure(void)
{
    rig_t *r = rig_new();
    r->chunk = 1;
    r->tx_cap = 32;
    open_and_arm(r);
    rig_run(r, 40);
    CHECK(r->dev.armed && r->count[SPIDAR_MSG_INFO] == 1 && r->count[SPIDAR_MSG_ACK] == 2,
          "HELLO, CONFIG, ARM one byte at a time");
    const float up[3] = {0, 0, 5}, zero[3] = {0, 0, 0};
    clear_counts(r);
    for (int i = 0; i < 100; i++) {
        if (i % 10 == 0)
            send_force(r, up, zero);
        rig_tick(r);
    }
    float f[3];
    hand_force(r, 0, f);
    CHECK(r->dev.armed && fabsf(f[2] - 5.0f) < 0.05f, "FORCE one byte at a time");
    CHECK(spidar_stream_errors(&r->host) == 0 && r->dev.tx_dropped == 0 && r->seq_gaps == 0,
          "device output reassembled intact, nothing dropped");
    CHECK(r->count[SPIDAR_MSG_STATE] >= 25 && r->count[SPIDAR_MSG_STATE] <= 32,
          "STATE adapts to the transport: %d in 100 ms", r->count[SPIDAR_MSG_STATE]);
}

static void test_clock_wrap(void)
{
    rig_t *r = rig_new();
    r->now = 0xFFFFFFFFu - 30000u;
    open_and_arm(r);
    const float up[3] = {0, 0, 5};
    clear_counts(r);
    for (int i = 0; i < 80; i++) {
        if (i % 20 == 0)
            send_force(r, up, up);
        rig_tick(r);
    }
    CHECK(r->dev.armed && r->count[SPIDAR_MSG_STATE] == 40, "across the u32 wrap: still armed, STATE at 500 Hz (%d)",
          r->count[SPIDAR_MSG_STATE]);
    rig_run(r, 120);
    CHECK(!r->dev.armed && r->dev.watchdog.tripped, "and the watchdog still trips");
}

int main(void)
{
    test_boot_and_hello();
    test_version_mismatch();
    test_config();
    test_arm_force();
    test_watchdog_trip();
    test_hello_disarms();
    test_garbage();
    test_position_fault();
    test_chunking_and_backpressure();
    test_clock_wrap();
    return check_done("device");
}

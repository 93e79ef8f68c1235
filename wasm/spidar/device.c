#include "device.h"

#include "fmath.h"
#include "frame.h"
#include "tension.h"

#define WATCHDOG_MIN_MS 10
#define WATCHDOG_MAX_MS 1000

void spidar_config_default(spidar_config_t *c)
{
    c->t_min = 0.5f;
    c->t_max = 20.0f;
    c->watchdog_ms = 100;
    c->stream_hz = 500;
}

bool spidar_config_valid(const spidar_config_t *c, const spidar_geometry_t *g)
{
    return spidar_isfinite(c->t_min) && spidar_isfinite(c->t_max) &&
           c->t_min >= g->tension_floor && c->t_min <= c->t_max &&
           c->t_max <= g->tension_ceiling && c->watchdog_ms >= WATCHDOG_MIN_MS &&
           c->watchdog_ms <= WATCHDOG_MAX_MS && c->stream_hz >= 1 &&
           c->stream_hz <= SPIDAR_DEVICE_LOOP_HZ;
}

/* Back to the state of a fresh session: disarmed, default config, no force. */
static void reset_session(spidar_device_t *d)
{
    d->session_open = false;
    spidar_config_default(&d->config);
    d->config_valid = false;
    d->armed = false;
    spidar_watchdog_stop(&d->watchdog);
    for (int h = 0; h < SPIDAR_HANDS; h++)
        for (int k = 0; k < 3; k++)
            d->force.force[h][k] = 0.0f;
    d->force_fault = false;
}

bool spidar_device_init(spidar_device_t *d, const spidar_geometry_t *geom, uint32_t device_id)
{
    const bool ok = geom != NULL && spidar_geometry_valid(geom);
    if (ok)
        d->geom = *geom;
    else
        spidar_geometry_default(&d->geom);
    d->device_id = device_id;
    d->watchdog.tripped = false;
    reset_session(d);
    d->last_force_seq = 0;
    for (int i = 0; i < SPIDAR_WIRES; i++) {
        d->enc[i] = 0;
        d->tension[i] = d->config.t_min;
    }
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        d->pos_status[h] = SPIDAR_POS_OK;
        d->clamped[h] = false;
    }
    spidar_stream_init(&d->rx);
    d->msg_errors = 0;
    d->tx_seq = 0;
    d->next_state_us = 0;
    d->txq_head = 0;
    d->txq_len = 0;
    d->tx_dropped = 0;
    return ok;
}

uint16_t spidar_device_flags(const spidar_device_t *d)
{
    uint16_t f = 0;
    if (d->armed)
        f |= SPIDAR_FLAG_ARMED;
    if (d->clamped[0])
        f |= SPIDAR_FLAG_CLAMPED_H0;
    if (d->clamped[1])
        f |= SPIDAR_FLAG_CLAMPED_H1;
    if (d->watchdog.tripped)
        f |= SPIDAR_FLAG_WATCHDOG_TRIPPED;
    if (d->config_valid)
        f |= SPIDAR_FLAG_CONFIG_VALID;
    if (d->force_fault)
        f |= SPIDAR_FLAG_FORCE_FAULT;
    if (d->session_open)
        f |= SPIDAR_FLAG_SESSION_OPEN;
    return f;
}

/* ---- transmit queue ---- */

static void send(spidar_device_t *d, uint8_t type, const uint8_t *payload, size_t len)
{
    uint8_t wire[SPIDAR_MAX_WIRE_FRAME];
    const size_t n = spidar_frame_encode(type, d->tx_seq++, payload, len, wire, sizeof wire);
    if (n == 0 || d->txq_len + n > sizeof d->txq) {
        d->tx_dropped++; /* the host sees the gap in seq */
        return;
    }
    if (d->txq_head + d->txq_len + n > sizeof d->txq) { /* compact to make room */
        for (size_t i = 0; i < d->txq_len; i++)
            d->txq[i] = d->txq[d->txq_head + i];
        d->txq_head = 0;
    }
    for (size_t i = 0; i < n; i++)
        d->txq[d->txq_head + d->txq_len + i] = wire[i];
    d->txq_len += n;
}

static size_t drain(spidar_device_t *d, uint8_t *tx, size_t cap)
{
    const size_t n = d->txq_len < cap ? d->txq_len : cap;
    for (size_t i = 0; i < n; i++)
        tx[i] = d->txq[d->txq_head + i];
    d->txq_head += n;
    d->txq_len -= n;
    if (d->txq_len == 0)
        d->txq_head = 0;
    return n;
}

static void send_ack(spidar_device_t *d, const spidar_frame_t *f)
{
    const spidar_ack_t m = {f->type, f->seq};
    uint8_t p[SPIDAR_LEN_ACK];
    send(d, SPIDAR_MSG_ACK, p, spidar_pack_ack(&m, p));
}

static void send_nak(spidar_device_t *d, const spidar_frame_t *f, uint8_t reason)
{
    const spidar_nak_t m = {f->type, f->seq, reason};
    uint8_t p[SPIDAR_LEN_NAK];
    if (reason == SPIDAR_NAK_BAD_LENGTH || reason == SPIDAR_NAK_UNKNOWN_TYPE)
        d->msg_errors++;
    send(d, SPIDAR_MSG_NAK, p, spidar_pack_nak(&m, p));
}

static void send_fault(spidar_device_t *d, uint8_t code, uint16_t detail)
{
    const spidar_fault_t m = {code, detail};
    uint8_t p[SPIDAR_LEN_FAULT];
    send(d, SPIDAR_MSG_FAULT, p, spidar_pack_fault(&m, p));
}

static void send_info(spidar_device_t *d)
{
    spidar_info_t m;
    m.version = SPIDAR_PROTOCOL_VERSION;
    m.device_id = d->device_id;
    m.loop_hz = SPIDAR_DEVICE_LOOP_HZ;
    m.max_payload = SPIDAR_MAX_PAYLOAD;
    m.geom = d->geom;
    uint8_t p[SPIDAR_LEN_INFO];
    send(d, SPIDAR_MSG_INFO, p, spidar_pack_info(&m, p));
}

static void send_state(spidar_device_t *d, uint32_t now_us)
{
    spidar_state_t m;
    m.time_us = now_us;
    for (int i = 0; i < SPIDAR_WIRES; i++) {
        m.enc[i] = d->enc[i];
        m.tension[i] = d->tension[i];
    }
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        for (int k = 0; k < 3; k++)
            m.pos[h][k] = d->pos[h].pos[k];
        m.pos_status[h] = d->pos_status[h];
    }
    m.flags = spidar_device_flags(d);
    const uint32_t framing = spidar_stream_errors(&d->rx);
    const uint32_t errors = framing + d->msg_errors < framing ? UINT32_MAX : framing + d->msg_errors;
    m.rx_errors = errors > 0xFFFFu ? 0xFFFFu : (uint16_t)errors;
    m.last_force_seq = d->last_force_seq;
    uint8_t p[SPIDAR_LEN_STATE];
    send(d, SPIDAR_MSG_STATE, p, spidar_pack_state(&m, p));
}

/* ---- message handling ---- */

static void on_hello(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    uint8_t version;
    if (!spidar_unpack_hello(f->payload, f->len, &version)) {
        send_nak(d, f, SPIDAR_NAK_BAD_LENGTH);
        return;
    }
    /* A HELLO means a new host (e.g. a reloaded page): never carry an armed state over. */
    reset_session(d);
    d->session_open = version == SPIDAR_PROTOCOL_VERSION;
    d->next_state_us = now_us;
    send_info(d);
    if (!d->session_open)
        send_nak(d, f, SPIDAR_NAK_VERSION);
}

static void on_config(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    spidar_config_t c;
    if (!d->session_open)
        send_nak(d, f, SPIDAR_NAK_NO_SESSION);
    else if (!spidar_unpack_config(f->payload, f->len, &c))
        send_nak(d, f, SPIDAR_NAK_BAD_LENGTH);
    else if (d->armed)
        send_nak(d, f, SPIDAR_NAK_ARMED);
    else if (!spidar_config_valid(&c, &d->geom))
        send_nak(d, f, SPIDAR_NAK_BAD_VALUE);
    else {
        d->config = c;
        d->config_valid = true;
        d->next_state_us = now_us; /* new stream rate starts now */
        send_ack(d, f);
    }
}

static void on_arm(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    if (!d->session_open)
        send_nak(d, f, SPIDAR_NAK_NO_SESSION);
    else if (f->len != SPIDAR_LEN_ARM)
        send_nak(d, f, SPIDAR_NAK_BAD_LENGTH);
    else if (!d->config_valid)
        send_nak(d, f, SPIDAR_NAK_NO_CONFIG);
    else {
        d->armed = true;
        for (int h = 0; h < SPIDAR_HANDS; h++)
            for (int k = 0; k < 3; k++)
                d->force.force[h][k] = 0.0f;
        d->force_fault = false;
        spidar_watchdog_start(&d->watchdog, now_us, (uint32_t)d->config.watchdog_ms * 1000u);
        send_ack(d, f);
    }
}

/* DISARM is obeyed from anyone, in any state, whatever its payload: it is the page's
 * way to make the device safe and must not be refusable. */
static void on_disarm(spidar_device_t *d, const spidar_frame_t *f)
{
    d->armed = false;
    spidar_watchdog_stop(&d->watchdog);
    send_ack(d, f);
}

static bool force_valid(const spidar_force_t *m)
{
    const float *v = &m->force[0][0];
    for (int i = 0; i < SPIDAR_HANDS * 3; i++)
        if (!spidar_isfinite(v[i]) || spidar_fabsf(v[i]) > SPIDAR_TENSION_MAX_FORCE)
            return false;
    return true;
}

static void on_force(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    spidar_force_t m;
    if (!d->session_open || !d->armed)
        return; /* ignored: forces only mean something while armed */
    if (!spidar_unpack_force(f->payload, f->len, &m)) {
        send_nak(d, f, SPIDAR_NAK_BAD_LENGTH);
    } else if (!force_valid(&m)) {
        d->force_fault = true; /* does not feed the watchdog */
        send_fault(d, SPIDAR_FAULT_BAD_FORCE, f->seq);
    } else {
        d->force = m;
        d->force_fault = false;
        d->last_force_seq = f->seq;
        spidar_watchdog_feed(&d->watchdog, now_us);
    }
}

static void on_ping(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    spidar_pong_t m;
    if (!spidar_unpack_ping(f->payload, f->len, &m.token)) {
        send_nak(d, f, SPIDAR_NAK_BAD_LENGTH);
        return;
    }
    m.time_us = now_us;
    uint8_t p[SPIDAR_LEN_PONG];
    send(d, SPIDAR_MSG_PONG, p, spidar_pack_pong(&m, p));
}

static void on_frame(spidar_device_t *d, const spidar_frame_t *f, uint32_t now_us)
{
    switch (f->type) {
    case SPIDAR_MSG_HELLO: on_hello(d, f, now_us); break;
    case SPIDAR_MSG_CONFIG: on_config(d, f, now_us); break;
    case SPIDAR_MSG_ARM: on_arm(d, f, now_us); break;
    case SPIDAR_MSG_DISARM: on_disarm(d, f); break;
    case SPIDAR_MSG_FORCE: on_force(d, f, now_us); break;
    case SPIDAR_MSG_PING: on_ping(d, f, now_us); break;
    default: send_nak(d, f, SPIDAR_NAK_UNKNOWN_TYPE); break;
    }
}

/* ---- control ---- */

static void update_positions(spidar_device_t *d)
{
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        float len[SPIDAR_WIRES_PER_HAND];
        spidar_lengths_from_counts(&d->geom, h, &d->enc[h * SPIDAR_WIRES_PER_HAND], len);
        const uint8_t was = d->pos_status[h];
        const uint8_t now = (uint8_t)spidar_position_solve(d->geom.anchor[h], len,
                                                           d->geom.grip_radius, &d->pos[h]);
        d->pos_status[h] = now;
        if (was == SPIDAR_POS_OK && now != SPIDAR_POS_OK && d->session_open)
            send_fault(d, SPIDAR_FAULT_POSITION, (uint16_t)(h << 8 | now));
    }
}

static void update_tensions(spidar_device_t *d)
{
    for (int h = 0; h < SPIDAR_HANDS; h++) {
        float *t = &d->tension[h * SPIDAR_WIRES_PER_HAND];
        /* Without a trustworthy position the wire directions are unknown: hold t_min. */
        if (d->armed && !d->force_fault && d->pos_status[h] == SPIDAR_POS_OK) {
            spidar_tension_result_t r;
            spidar_tension_solve(d->geom.anchor[h], d->pos[h].pos, d->force.force[h], t,
                                 d->config.t_min, d->config.t_max, &r);
            for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++)
                t[w] = r.t[w];
            d->clamped[h] = r.clamped;
        } else {
            for (int w = 0; w < SPIDAR_WIRES_PER_HAND; w++)
                t[w] = d->config.t_min;
            d->clamped[h] = d->armed; /* armed but not rendering the requested force */
        }
    }
}

/* STATE is due at the configured rate, but is skipped while a frame is still waiting in
 * the TX queue: on a transport slower than the stream, old STATE would pile up, delay the
 * replies behind it and crowd them out of the queue. The rate adapts instead. */
static void stream_state(spidar_device_t *d, uint32_t now_us)
{
    if (!d->session_open || (int32_t)(now_us - d->next_state_us) < 0)
        return;
    if (d->txq_len < SPIDAR_MAX_WIRE_FRAME)
        send_state(d, now_us);
    const uint32_t period = 1000000u / d->config.stream_hz;
    d->next_state_us += period;
    if ((int32_t)(now_us - d->next_state_us) >= 0) /* fell behind (stalled loop): resync */
        d->next_state_us = now_us + period;
}

size_t spidar_device_step(spidar_device_t *d, uint32_t now_us, const int32_t enc[SPIDAR_WIRES],
                          const uint8_t *rx, size_t rx_len, uint8_t *tx, size_t tx_cap,
                          float tensions_out[SPIDAR_WIRES])
{
    for (int i = 0; i < SPIDAR_WIRES; i++)
        d->enc[i] = enc[i];
    update_positions(d);

    while (rx_len > 0) {
        bool got;
        const size_t used = spidar_stream_feed(&d->rx, rx, rx_len, &got);
        rx += used;
        rx_len -= used;
        if (got)
            on_frame(d, &d->rx.frame, now_us);
    }

    if (spidar_watchdog_poll(&d->watchdog, now_us)) {
        d->armed = false;
        const uint32_t ms = spidar_watchdog_elapsed_us(&d->watchdog, now_us) / 1000u;
        send_fault(d, SPIDAR_FAULT_WATCHDOG, ms > 0xFFFFu ? 0xFFFFu : (uint16_t)ms);
    }

    update_tensions(d);
    stream_state(d, now_us);

    for (int i = 0; i < SPIDAR_WIRES; i++)
        tensions_out[i] = d->tension[i];
    return drain(d, tx, tx_cap);
}

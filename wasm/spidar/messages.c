#include "messages.h"

#include "bytes.h"

static void put_f32s(uint8_t *p, const float *v, int n)
{
    for (int i = 0; i < n; i++)
        spidar_put_f32(p + 4 * i, v[i]);
}

static void get_f32s(const uint8_t *p, float *v, int n)
{
    for (int i = 0; i < n; i++)
        v[i] = spidar_get_f32(p + 4 * i);
}

size_t spidar_pack_hello(uint8_t version, uint8_t *p)
{
    p[0] = version;
    return SPIDAR_LEN_HELLO;
}

bool spidar_unpack_hello(const uint8_t *p, size_t len, uint8_t *version)
{
    if (len != SPIDAR_LEN_HELLO)
        return false;
    *version = p[0];
    return true;
}

size_t spidar_pack_config(const spidar_config_t *m, uint8_t *p)
{
    spidar_put_f32(p + 0, m->t_min);
    spidar_put_f32(p + 4, m->t_max);
    spidar_put_u16(p + 8, m->watchdog_ms);
    spidar_put_u16(p + 10, m->stream_hz);
    return SPIDAR_LEN_CONFIG;
}

bool spidar_unpack_config(const uint8_t *p, size_t len, spidar_config_t *m)
{
    if (len != SPIDAR_LEN_CONFIG)
        return false;
    m->t_min = spidar_get_f32(p + 0);
    m->t_max = spidar_get_f32(p + 4);
    m->watchdog_ms = spidar_get_u16(p + 8);
    m->stream_hz = spidar_get_u16(p + 10);
    return true;
}

size_t spidar_pack_force(const spidar_force_t *m, uint8_t *p)
{
    put_f32s(p, &m->force[0][0], SPIDAR_HANDS * 3);
    return SPIDAR_LEN_FORCE;
}

bool spidar_unpack_force(const uint8_t *p, size_t len, spidar_force_t *m)
{
    if (len != SPIDAR_LEN_FORCE)
        return false;
    get_f32s(p, &m->force[0][0], SPIDAR_HANDS * 3);
    return true;
}

size_t spidar_pack_ping(uint32_t token, uint8_t *p)
{
    spidar_put_u32(p, token);
    return SPIDAR_LEN_PING;
}

bool spidar_unpack_ping(const uint8_t *p, size_t len, uint32_t *token)
{
    if (len != SPIDAR_LEN_PING)
        return false;
    *token = spidar_get_u32(p);
    return true;
}

size_t spidar_pack_info(const spidar_info_t *m, uint8_t *p)
{
    p[0] = m->version;
    p[1] = SPIDAR_HANDS;
    p[2] = SPIDAR_WIRES_PER_HAND;
    p[3] = 0; /* reserved */
    spidar_put_u32(p + 4, m->device_id);
    spidar_put_u16(p + 8, m->loop_hz);
    spidar_put_u16(p + 10, m->max_payload);
    spidar_put_f32(p + 12, m->geom.metres_per_count);
    spidar_put_f32(p + 16, m->geom.grip_radius);
    spidar_put_f32(p + 20, m->geom.tension_floor);
    spidar_put_f32(p + 24, m->geom.tension_ceiling);
    put_f32s(p + 28, &m->geom.anchor[0][0][0], SPIDAR_WIRES * 3);
    put_f32s(p + 124, &m->geom.home[0][0], SPIDAR_HANDS * 3);
    return SPIDAR_LEN_INFO;
}

bool spidar_unpack_info(const uint8_t *p, size_t len, spidar_info_t *m)
{
    if (len != SPIDAR_LEN_INFO || p[1] != SPIDAR_HANDS || p[2] != SPIDAR_WIRES_PER_HAND)
        return false;
    m->version = p[0];
    m->device_id = spidar_get_u32(p + 4);
    m->loop_hz = spidar_get_u16(p + 8);
    m->max_payload = spidar_get_u16(p + 10);
    m->geom.metres_per_count = spidar_get_f32(p + 12);
    m->geom.grip_radius = spidar_get_f32(p + 16);
    m->geom.tension_floor = spidar_get_f32(p + 20);
    m->geom.tension_ceiling = spidar_get_f32(p + 24);
    get_f32s(p + 28, &m->geom.anchor[0][0][0], SPIDAR_WIRES * 3);
    get_f32s(p + 124, &m->geom.home[0][0], SPIDAR_HANDS * 3);
    return true;
}

size_t spidar_pack_state(const spidar_state_t *m, uint8_t *p)
{
    spidar_put_u32(p + 0, m->time_us);
    for (int i = 0; i < SPIDAR_WIRES; i++)
        spidar_put_i32(p + 4 + 4 * i, m->enc[i]);
    put_f32s(p + 36, m->tension, SPIDAR_WIRES);
    put_f32s(p + 68, &m->pos[0][0], SPIDAR_HANDS * 3);
    spidar_put_u16(p + 92, m->flags);
    p[94] = m->pos_status[0];
    p[95] = m->pos_status[1];
    spidar_put_u16(p + 96, m->rx_errors);
    p[98] = m->last_force_seq;
    return SPIDAR_LEN_STATE;
}

bool spidar_unpack_state(const uint8_t *p, size_t len, spidar_state_t *m)
{
    if (len != SPIDAR_LEN_STATE)
        return false;
    m->time_us = spidar_get_u32(p + 0);
    for (int i = 0; i < SPIDAR_WIRES; i++)
        m->enc[i] = spidar_get_i32(p + 4 + 4 * i);
    get_f32s(p + 36, m->tension, SPIDAR_WIRES);
    get_f32s(p + 68, &m->pos[0][0], SPIDAR_HANDS * 3);
    m->flags = spidar_get_u16(p + 92);
    m->pos_status[0] = p[94];
    m->pos_status[1] = p[95];
    m->rx_errors = spidar_get_u16(p + 96);
    m->last_force_seq = p[98];
    return true;
}

size_t spidar_pack_pong(const spidar_pong_t *m, uint8_t *p)
{
    spidar_put_u32(p + 0, m->token);
    spidar_put_u32(p + 4, m->time_us);
    return SPIDAR_LEN_PONG;
}

bool spidar_unpack_pong(const uint8_t *p, size_t len, spidar_pong_t *m)
{
    if (len != SPIDAR_LEN_PONG)
        return false;
    m->token = spidar_get_u32(p + 0);
    m->time_us = spidar_get_u32(p + 4);
    return true;
}

size_t spidar_pack_ack(const spidar_ack_t *m, uint8_t *p)
{
    p[0] = m->type;
    p[1] = m->seq;
    return SPIDAR_LEN_ACK;
}

bool spidar_unpack_ack(const uint8_t *p, size_t len, spidar_ack_t *m)
{
    if (len != SPIDAR_LEN_ACK)
        return false;
    m->type = p[0];
    m->seq = p[1];
    return true;
}

size_t spidar_pack_nak(const spidar_nak_t *m, uint8_t *p)
{
    p[0] = m->type;
    p[1] = m->seq;
    p[2] = m->reason;
    return SPIDAR_LEN_NAK;
}

bool spidar_unpack_nak(const uint8_t *p, size_t len, spidar_nak_t *m)
{
    if (len != SPIDAR_LEN_NAK)
        return false;
    m->type = p[0];
    m->seq = p[1];
    m->reason = p[2];
    return true;
}

size_t spidar_pack_fault(const spidar_fault_t *m, uint8_t *p)
{
    p[0] = m->code;
    spidar_put_u16(p + 1, m->detail);
    return SPIDAR_LEN_FAULT;
}

bool spidar_unpack_fault(const uint8_t *p, size_t len, spidar_fault_t *m)
{
    if (len != SPIDAR_LEN_FAULT)
        return false;
    m->code = p[0];
    m->detail = spidar_get_u16(p + 1);
    return true;
}

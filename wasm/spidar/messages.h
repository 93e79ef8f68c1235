/* Payloads of protocol v1 messages: plain structs and their little-endian packing.
 * Byte offsets are listed in docs/spidar-protocol.md. Pack functions write exactly
 * SPIDAR_LEN_<MSG> bytes and return that length; unpack functions reject any other
 * length. ARM and DISARM have empty payloads and need neither. */
#ifndef SPIDAR_MESSAGES_H
#define SPIDAR_MESSAGES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "geometry.h"
#include "protocol.h"

typedef struct {
    float t_min, t_max;   /* N */
    uint16_t watchdog_ms; /* FORCE must arrive at least this often while armed */
    uint16_t stream_hz;   /* STATE rate */
} spidar_config_t;

typedef struct {
    float force[SPIDAR_HANDS][3]; /* N, device frame, force on the user's hand */
} spidar_force_t;

typedef struct {
    uint8_t version;
    uint32_t device_id;
    uint16_t loop_hz;
    uint16_t max_payload;
    spidar_geometry_t geom;
} spidar_info_t;

typedef struct {
    uint32_t time_us;
    int32_t enc[SPIDAR_WIRES];
    float tension[SPIDAR_WIRES];
    float pos[SPIDAR_HANDS][3];
    uint16_t flags;
    uint8_t pos_status[SPIDAR_HANDS];
    uint16_t rx_errors;     /* saturating count of bad frames and malformed messages */
    uint8_t last_force_seq; /* seq of the last FORCE the device accepted */
} spidar_state_t;

typedef struct {
    uint32_t token;
    uint32_t time_us;
} spidar_pong_t;

typedef struct {
    uint8_t type, seq;
} spidar_ack_t;

typedef struct {
    uint8_t type, seq, reason;
} spidar_nak_t;

typedef struct {
    uint8_t code;
    uint16_t detail;
} spidar_fault_t;

size_t spidar_pack_hello(uint8_t version, uint8_t *p);
bool spidar_unpack_hello(const uint8_t *p, size_t len, uint8_t *version);
size_t spidar_pack_config(const spidar_config_t *m, uint8_t *p);
bool spidar_unpack_config(const uint8_t *p, size_t len, spidar_config_t *m);
size_t spidar_pack_force(const spidar_force_t *m, uint8_t *p);
bool spidar_unpack_force(const uint8_t *p, size_t len, spidar_force_t *m);
size_t spidar_pack_ping(uint32_t token, uint8_t *p);
bool spidar_unpack_ping(const uint8_t *p, size_t len, uint32_t *token);

size_t spidar_pack_info(const spidar_info_t *m, uint8_t *p);
bool spidar_unpack_info(const uint8_t *p, size_t len, spidar_info_t *m);
size_t spidar_pack_state(const spidar_state_t *m, uint8_t *p);
bool spidar_unpack_state(const uint8_t *p, size_t len, spidar_state_t *m);
size_t spidar_pack_pong(const spidar_pong_t *m, uint8_t *p);
bool spidar_unpack_pong(const uint8_t *p, size_t len, spidar_pong_t *m);
size_t spidar_pack_ack(const spidar_ack_t *m, uint8_t *p);
bool spidar_unpack_ack(const uint8_t *p, size_t len, spidar_ack_t *m);
size_t spidar_pack_nak(const spidar_nak_t *m, uint8_t *p);
bool spidar_unpack_nak(const uint8_t *p, size_t len, spidar_nak_t *m);
size_t spidar_pack_fault(const spidar_fault_t *m, uint8_t *p);
bool spidar_unpack_fault(const uint8_t *p, size_t len, spidar_fault_t *m);

#endif

/* The device: everything the SPIDAR-H controller does between reading its encoders and
 * setting its motor currents, as one step function with all state in one struct. The
 * firmware main loop calls it at SPIDAR_DEVICE_LOOP_HZ; the browser emulator calls the
 * same code compiled to WebAssembly. */
#ifndef SPIDAR_DEVICE_H
#define SPIDAR_DEVICE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "geometry.h"
#include "messages.h"
#include "position.h"
#include "protocol.h"
#include "stream.h"
#include "watchdog.h"

#define SPIDAR_DEVICE_LOOP_HZ 1000
#define SPIDAR_DEVICE_TXQ 1024 /* bytes of replies and STATE waiting for the transport */

typedef struct {
    spidar_geometry_t geom;
    uint32_t device_id;

    /* Session: opened by a HELLO of our protocol version; CONFIG and ARM need it. */
    bool session_open;
    spidar_config_t config; /* defaults until a CONFIG is accepted */
    bool config_valid;
    bool armed;
    spidar_watchdog_t watchdog; /* runs while armed; its trip latches until ARM */

    spidar_force_t force; /* last valid FORCE; zero after ARM */
    bool force_fault;     /* last FORCE was rejected: all wires at t_min until a valid one */
    uint8_t last_force_seq;

    int32_t enc[SPIDAR_WIRES];
    spidar_pos_result_t pos[SPIDAR_HANDS];
    uint8_t pos_status[SPIDAR_HANDS]; /* spidar_pos_status_t */
    float tension[SPIDAR_WIRES];      /* N, also t_prev for the next solve */
    bool clamped[SPIDAR_HANDS];

    spidar_stream_t rx;
    uint32_t msg_errors; /* well-framed but malformed messages */
    uint8_t tx_seq;
    uint32_t next_state_us;
    uint8_t txq[SPIDAR_DEVICE_TXQ];
    size_t txq_head, txq_len;
    uint32_t tx_dropped; /* frames that did not fit in txq */
} spidar_device_t;

void spidar_config_default(spidar_config_t *c);

/* The rules a CONFIG must satisfy (docs/spidar-protocol.md, CONFIG). */
bool spidar_config_valid(const spidar_config_t *c, const spidar_geometry_t *g);

/* geom NULL or invalid: the default geometry is used and false is returned. */
bool spidar_device_init(spidar_device_t *d, const spidar_geometry_t *geom, uint32_t device_id);

/* One control tick: takes the encoder counts and the bytes received since the last
 * tick (any chunking), handles the messages, solves positions and tensions, and queues
 * replies and STATE. Writes up to tx_cap queued bytes to tx and returns how many; the
 * rest stay queued for the next tick. tensions_out gets the 8 wire tensions to apply,
 * always within [t_min, t_max] of the current configuration. now_us wraps freely. */
size_t spidar_device_step(spidar_device_t *d, uint32_t now_us, const int32_t enc[SPIDAR_WIRES],
                          const uint8_t *rx, size_t rx_len, uint8_t *tx, size_t tx_cap,
                          float tensions_out[SPIDAR_WIRES]);

uint16_t spidar_device_flags(const spidar_device_t *d);

#endif

/* Frames: type(u8) | seq(u8) | payload | crc16 (LE, over type|seq|payload), COBS-encoded
 * and followed by a 0x00 delimiter on the wire. */
#ifndef SPIDAR_FRAME_H
#define SPIDAR_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "protocol.h"

typedef struct {
    uint8_t type;
    uint8_t seq;
    uint16_t len;
    uint8_t payload[SPIDAR_MAX_PAYLOAD];
} spidar_frame_t;

typedef enum {
    SPIDAR_FRAME_OK = 0,
    SPIDAR_FRAME_BAD_COBS,
    SPIDAR_FRAME_BAD_CRC,
    SPIDAR_FRAME_TOO_SHORT, /* fewer than type + seq + crc */
    SPIDAR_FRAME_OVERSIZE
} spidar_frame_status_t;

/* Writes the COBS-encoded frame and its 0x00 delimiter to dst. Returns the number of
 * bytes written, or 0 if len > SPIDAR_MAX_PAYLOAD or dst is too small. */
size_t spidar_frame_encode(uint8_t type, uint8_t seq, const uint8_t *payload, size_t len,
                           uint8_t *dst, size_t cap);

/* Decodes one COBS body (delimiter already removed). */
spidar_frame_status_t spidar_frame_decode(const uint8_t *body, size_t len, spidar_frame_t *out);

#endif

/* Streaming frame decoder: accepts the byte stream in chunks of any size, yields each
 * complete valid frame, counts the rest, and resynchronises at the next 0x00. */
#ifndef SPIDAR_STREAM_H
#define SPIDAR_STREAM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "frame.h"

/* Five u32 in this order; the WASM ABI exposes this struct to JavaScript as-is. */
typedef struct {
    uint32_t frames;   /* valid frames delivered */
    uint32_t bad_cobs;
    uint32_t bad_crc;
    uint32_t too_short;
    uint32_t oversize; /* more than SPIDAR_MAX_ENCODED_FRAME bytes before a 0x00 */
} spidar_stream_counters_t;

typedef struct {
    uint8_t body[SPIDAR_MAX_ENCODED_FRAME];
    size_t len;
    bool overflow; /* discarding until the next delimiter */
    spidar_stream_counters_t counters;
    spidar_frame_t frame; /* the frame most recently delivered */
} spidar_stream_t;

void spidar_stream_init(spidar_stream_t *s);

/* Consumes bytes until a frame completes or the input runs out. Returns the number of
 * bytes consumed; *got_frame tells whether s->frame holds a new frame. Call again with
 * the remaining bytes. */
size_t spidar_stream_feed(spidar_stream_t *s, const uint8_t *data, size_t len, bool *got_frame);

/* Sum of all error counters (saturating), as reported to the host. */
uint32_t spidar_stream_errors(const spidar_stream_t *s);

#endif

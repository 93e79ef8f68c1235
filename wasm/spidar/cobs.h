/* Consistent Overhead Byte Stuffing. The encoded form contains no 0x00, so 0x00 can
 * delimit frames. A final block of 254 non-zero bytes is not followed by a code byte
 * (the common convention, e.g. the Wikipedia examples). */
#ifndef SPIDAR_COBS_H
#define SPIDAR_COBS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Worst-case encoded size of n bytes (without delimiter). */
#define SPIDAR_COBS_MAX_ENCODED(n) ((n) + (n) / 254 + 1)

/* Encodes src into dst (no delimiter). Returns the encoded length, or 0 if dst is
 * too small (a valid encoding is never empty). */
size_t spidar_cobs_encode(const uint8_t *src, size_t len, uint8_t *dst, size_t cap);

/* Decodes src (no delimiter) into dst. Returns false on malformed input (a 0x00 byte,
 * a block running past the end) or if dst is too small. */
bool spidar_cobs_decode(const uint8_t *src, size_t len, uint8_t *dst, size_t cap, size_t *out_len);

#endif

#include "cobs.h"

size_t spidar_cobs_encode(const uint8_t *src, size_t len, uint8_t *dst, size_t cap)
{
    if (cap < SPIDAR_COBS_MAX_ENCODED(len))
        return 0;
    size_t code_at = 0; /* where the current block's code byte goes */
    size_t out = 1;
    uint8_t code = 1;   /* 1 + number of data bytes in the current block */
    for (size_t i = 0; i < len; i++) {
        if (src[i] == 0) {
            dst[code_at] = code;
            code_at = out++;
            code = 1;
            continue;
        }
        dst[out++] = src[i];
        code++;
        if (code == 0xFF && i + 1 < len) {
            dst[code_at] = code;
            code_at = out++;
            code = 1;
        }
    }
    dst[code_at] = code;
    return out;
}

bool spidar_cobs_decode(const uint8_t *src, size_t len, uint8_t *dst, size_t cap, size_t *out_len)
{
    size_t in = 0, out = 0;
    while (in < len) {
        const uint8_t code = src[in++];
        const size_t run = (size_t)code - 1;
        if (code == 0 || run > len - in || run > cap - out)
            return false;
        for (size_t k = 0; k < run; k++) {
            if (src[in] == 0)
                return false;
            dst[out++] = src[in++];
        }
        /* Every block but a full one implies a zero, except the phantom one at the end. */
        if (code != 0xFF && in < len) {
            if (out == cap)
                return false;
            dst[out++] = 0;
        }
    }
    *out_len = out;
    return true;
}

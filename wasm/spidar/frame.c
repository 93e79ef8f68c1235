#include "frame.h"

#include "bytes.h"
#include "cobs.h"
#include "crc16.h"

size_t spidar_frame_encode(uint8_t type, uint8_t seq, const uint8_t *payload, size_t len,
                           uint8_t *dst, size_t cap)
{
    if (len > SPIDAR_MAX_PAYLOAD || cap < 1)
        return 0;
    uint8_t raw[SPIDAR_MAX_RAW_FRAME];
    raw[0] = type;
    raw[1] = seq;
    for (size_t i = 0; i < len; i++)
        raw[2 + i] = payload[i];
    spidar_put_u16(raw + 2 + len, spidar_crc16(raw, 2 + len));
    const size_t n = spidar_cobs_encode(raw, len + SPIDAR_FRAME_OVERHEAD, dst, cap - 1);
    if (n == 0)
        return 0;
    dst[n] = 0x00;
    return n + 1;
}

spidar_frame_status_t spidar_frame_decode(const uint8_t *body, size_t len, spidar_frame_t *out)
{
    if (len > SPIDAR_MAX_ENCODED_FRAME)
        return SPIDAR_FRAME_OVERSIZE;
    uint8_t raw[SPIDAR_MAX_RAW_FRAME];
    size_t n;
    if (!spidar_cobs_decode(body, len, raw, sizeof raw, &n))
        return SPIDAR_FRAME_BAD_COBS;
    if (n < SPIDAR_FRAME_OVERHEAD)
        return SPIDAR_FRAME_TOO_SHORT;
    const size_t plen = n - SPIDAR_FRAME_OVERHEAD;
    if (spidar_get_u16(raw + n - 2) != spidar_crc16(raw, n - 2))
        return SPIDAR_FRAME_BAD_CRC;
    out->type = raw[0];
    out->seq = raw[1];
    out->len = (uint16_t)plen;
    for (size_t i = 0; i < plen; i++)
        out->payload[i] = raw[2 + i];
    return SPIDAR_FRAME_OK;
}

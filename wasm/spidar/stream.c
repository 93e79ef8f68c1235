#include "stream.h"

void spidar_stream_init(spidar_stream_t *s)
{
    s->len = 0;
    s->overflow = false;
    s->counters.frames = 0;
    s->counters.bad_cobs = 0;
    s->counters.bad_crc = 0;
    s->counters.too_short = 0;
    s->counters.oversize = 0;
}

/* Handles a delimiter: returns true if the collected body was a valid frame. */
static bool end_of_frame(spidar_stream_t *s)
{
    const bool overflow = s->overflow;
    const size_t len = s->len;
    s->overflow = false;
    s->len = 0;
    if (overflow) {
        s->counters.oversize++;
        return false;
    }
    if (len == 0) /* idle or leading delimiter */
        return false;
    switch (spidar_frame_decode(s->body, len, &s->frame)) {
    case SPIDAR_FRAME_OK:
        s->counters.frames++;
        return true;
    case SPIDAR_FRAME_BAD_COBS:
        s->counters.bad_cobs++;
        break;
    case SPIDAR_FRAME_BAD_CRC:
        s->counters.bad_crc++;
        break;
    case SPIDAR_FRAME_TOO_SHORT:
        s->counters.too_short++;
        break;
    case SPIDAR_FRAME_OVERSIZE:
        s->counters.oversize++;
        break;
    }
    return false;
}

size_t spidar_stream_feed(spidar_stream_t *s, const uint8_t *data, size_t len, bool *got_frame)
{
    *got_frame = false;
    for (size_t i = 0; i < len; i++) {
        const uint8_t b = data[i];
        if (b == 0x00) {
            if (end_of_frame(s)) {
                *got_frame = true;
                return i + 1;
            }
        } else if (s->len < sizeof s->body) {
            s->body[s->len++] = b;
        } else {
            s->overflow = true;
        }
    }
    return len;
}

uint32_t spidar_stream_errors(const spidar_stream_t *s)
{
    const spidar_stream_counters_t *c = &s->counters;
    const uint32_t parts[4] = {c->bad_cobs, c->bad_crc, c->too_short, c->oversize};
    uint32_t sum = 0;
    for (int i = 0; i < 4; i++)
        sum = (parts[i] > UINT32_MAX - sum) ? UINT32_MAX : sum + parts[i];
    return sum;
}

/* WebAssembly ABI of the core (docs/spidar-protocol.md, "WebAssembly ABI"). There is no
 * heap: JavaScript writes inputs into the static buffers below, calls a function, and
 * reads the outputs back. Pointers are byte offsets into the exported memory, which never
 * grows, so views on it stay valid. Two independent codec instances live here: the
 * emulated device's (inside g_dev) and the host driver's (g_host). */
#include <stddef.h>
#include <stdint.h>

#include "device.h"
#include "frame.h"
#include "position.h"
#include "stream.h"
#include "tension.h"

#define EXPORT(name) __attribute__((export_name(name)))

#define ABI_VERSION 1
#define IO_BYTES 4096
#define HOST_FRAMES_BYTES (IO_BYTES + 256)
#define F32_WORDS 64
#define F32_OUT 32 /* outputs start at this index of the f32 scratch buffer */

/* Each feed can complete frames from the <= SPIDAR_MAX_ENCODED_FRAME bytes carried over
 * plus IO_BYTES new ones, and a record (type, seq, u16 length, payload) is never longer
 * than the COBS body it came from, so the frames buffer cannot overflow. */
_Static_assert(HOST_FRAMES_BYTES >= IO_BYTES + SPIDAR_MAX_ENCODED_FRAME, "frames buffer");
_Static_assert(sizeof(spidar_stream_counters_t) == 5 * sizeof(uint32_t), "counter layout");

static spidar_device_t g_dev;
static uint8_t g_dev_rx[IO_BYTES];
static uint8_t g_dev_tx[IO_BYTES];
static int32_t g_dev_enc[SPIDAR_WIRES];
static float g_dev_tension[SPIDAR_WIRES];

static spidar_stream_t g_host;
static uint8_t g_host_in[IO_BYTES];
static uint8_t g_host_frames[HOST_FRAMES_BYTES];
static uint8_t g_host_payload[SPIDAR_MAX_PAYLOAD];
static uint8_t g_host_out[SPIDAR_MAX_WIRE_FRAME];

static float g_f32[F32_WORDS];

EXPORT("spidar_abi_version") uint32_t spidar_abi_version(void) { return ABI_VERSION; }
EXPORT("spidar_protocol_version") uint32_t spidar_protocol_version(void) { return SPIDAR_PROTOCOL_VERSION; }

EXPORT("spidar_dev_rx_buffer") uint8_t *spidar_dev_rx_buffer(void) { return g_dev_rx; }
EXPORT("spidar_dev_tx_buffer") uint8_t *spidar_dev_tx_buffer(void) { return g_dev_tx; }
EXPORT("spidar_dev_enc_buffer") int32_t *spidar_dev_enc_buffer(void) { return g_dev_enc; }
EXPORT("spidar_dev_tension_buffer") float *spidar_dev_tension_buffer(void) { return g_dev_tension; }
EXPORT("spidar_host_in_buffer") uint8_t *spidar_host_in_buffer(void) { return g_host_in; }
EXPORT("spidar_host_frames_buffer") uint8_t *spidar_host_frames_buffer(void) { return g_host_frames; }
EXPORT("spidar_host_payload_buffer") uint8_t *spidar_host_payload_buffer(void) { return g_host_payload; }
EXPORT("spidar_host_out_buffer") uint8_t *spidar_host_out_buffer(void) { return g_host_out; }
EXPORT("spidar_f32_buffer") float *spidar_f32_buffer(void) { return g_f32; }

/* ---- emulated device ---- */

EXPORT("spidar_dev_init") void spidar_dev_init(uint32_t device_id)
{
    spidar_geometry_t g;
    spidar_geometry_default(&g);
    spidar_device_init(&g_dev, &g, device_id);
    for (int i = 0; i < SPIDAR_WIRES; i++)
        g_dev_enc[i] = 0;
}

/* Encoder counts the emulated grip of `hand` would read at (x, y, z), into the enc buffer. */
EXPORT("spidar_dev_counts_from_position") void spidar_dev_counts_from_position(uint32_t hand, float x, float y, float z)
{
    if (hand >= SPIDAR_HANDS)
        return;
    const float p[3] = {x, y, z};
    spidar_counts_from_position(&g_dev.geom, (int)hand, p, &g_dev_enc[hand * SPIDAR_WIRES_PER_HAND]);
}

/* One device tick on rx_len bytes of the rx buffer; returns the bytes left in tx. */
EXPORT("spidar_dev_step") uint32_t spidar_dev_step(uint32_t now_us, uint32_t rx_len)
{
    const size_t n = rx_len < IO_BYTES ? rx_len : IO_BYTES;
    return (uint32_t)spidar_device_step(&g_dev, now_us, g_dev_enc, g_dev_rx, n, g_dev_tx,
                                        IO_BYTES, g_dev_tension);
}

/* ---- host codec ---- */

EXPORT("spidar_host_reset") void spidar_host_reset(void) { spidar_stream_init(&g_host); }

/* Frames len bytes of the payload buffer; returns the wire length in the out buffer
 * (delimiter included), 0 if len > SPIDAR_MAX_PAYLOAD. */
EXPORT("spidar_host_encode") uint32_t spidar_host_encode(uint32_t type, uint32_t seq, uint32_t len)
{
    if (len > SPIDAR_MAX_PAYLOAD)
        return 0;
    return (uint32_t)spidar_frame_encode((uint8_t)type, (uint8_t)seq, g_host_payload, len,
                                         g_host_out, sizeof g_host_out);
}

/* Feeds len bytes of the in buffer to the host decoder. Returns the number of frames
 * completed, written to the frames buffer as records: type u8, seq u8, length u16 LE,
 * payload. Partial frames are kept for the next call. */
EXPORT("spidar_host_feed") uint32_t spidar_host_feed(uint32_t len)
{
    const uint8_t *in = g_host_in;
    size_t left = len < IO_BYTES ? len : IO_BYTES, at = 0;
    uint32_t count = 0;
    while (left > 0) {
        bool got;
        const size_t used = spidar_stream_feed(&g_host, in, left, &got);
        in += used;
        left -= used;
        if (!got)
            continue;
        const spidar_frame_t *f = &g_host.frame;
        g_host_frames[at] = f->type;
        g_host_frames[at + 1] = f->seq;
        g_host_frames[at + 2] = (uint8_t)f->len;
        g_host_frames[at + 3] = (uint8_t)(f->len >> 8);
        for (size_t i = 0; i < f->len; i++)
            g_host_frames[at + 4 + i] = f->payload[i];
        at += 4u + f->len;
        count++;
    }
    return count;
}

/* frames, bad_cobs, bad_crc, too_short, oversize: five u32. */
EXPORT("spidar_host_counters") const spidar_stream_counters_t *spidar_host_counters(void) { return &g_host.counters; }

/* ---- solvers on the f32 scratch buffer ---- */

/* In: [0,12) anchors xyz x4, [12,16) lengths, [16] grip radius.
 * Out: [32,35) position, [35] RMS residual. Returns the spidar_pos_status_t. */
EXPORT("spidar_position_solve") uint32_t spidar_position_solve_f32(void)
{
    spidar_pos_result_t r;
    const spidar_pos_status_t s = spidar_position_solve((const float(*)[3])&g_f32[0], &g_f32[12], g_f32[16], &r);
    for (int k = 0; k < 3; k++)
        g_f32[F32_OUT + k] = r.pos[k];
    g_f32[F32_OUT + 3] = r.rms;
    return (uint32_t)s;
}

/* In: [0,12) anchors, [12,15) grip position, [15,18) desired force, [18,22) previous
 * tensions, [22] t_min, [23] t_max. Out: [32,36) tensions, [36,39) achieved force.
 * Returns bit 0 clamped, bit 1 fault. */
EXPORT("spidar_tension_solve") uint32_t spidar_tension_solve_f32(void)
{
    spidar_tension_result_t r;
    spidar_tension_solve((const float(*)[3])&g_f32[0], &g_f32[12], &g_f32[15], &g_f32[18],
                         g_f32[22], g_f32[23], &r);
    for (int i = 0; i < SPIDAR_WIRES_PER_HAND; i++)
        g_f32[F32_OUT + i] = r.t[i];
    for (int k = 0; k < 3; k++)
        g_f32[F32_OUT + 4 + k] = r.achieved[k];
    return (r.clamped ? 1u : 0u) | (r.fault ? 2u : 0u);
}

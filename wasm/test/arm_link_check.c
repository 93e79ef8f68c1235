/* Link check for Cortex-M: an entry point that reaches the whole device API, linked with
 * -nostdlib by build-arm.sh. If the core needed anything from libc, libm or libgcc, the
 * link would fail with an undefined reference. */
#include "device.h"

static spidar_device_t g_dev;
static uint8_t g_rx[64], g_tx[256];
static int32_t g_enc[SPIDAR_WIRES];
static float g_tensions[SPIDAR_WIRES];

void spidar_link_entry(void);
void spidar_link_entry(void)
{
    spidar_device_init(&g_dev, 0, 1);
    for (uint32_t now = 0;; now += 1000)
        spidar_device_step(&g_dev, now, g_enc, g_rx, sizeof g_rx, g_tx, sizeof g_tx, g_tensions);
}

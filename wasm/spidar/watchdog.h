/* Command watchdog: while running, a feed is due every window_us; a missed one trips it.
 * The trip stays latched until the next start (ARM), so the host sees it happened. */
#ifndef SPIDAR_WATCHDOG_H
#define SPIDAR_WATCHDOG_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uint32_t window_us;
    uint32_t last_feed_us;
    bool running;
    bool tripped;
} spidar_watchdog_t;

void spidar_watchdog_start(spidar_watchdog_t *wd, uint32_t now_us, uint32_t window_us);
void spidar_watchdog_feed(spidar_watchdog_t *wd, uint32_t now_us);
void spidar_watchdog_stop(spidar_watchdog_t *wd); /* leaves a trip latched */

/* Trips when more than window_us has passed since the start or last feed. Returns true
 * only at the moment of tripping. Times are wrap-safe u32 microseconds. */
bool spidar_watchdog_poll(spidar_watchdog_t *wd, uint32_t now_us);

/* Time since the last feed, for reporting. */
uint32_t spidar_watchdog_elapsed_us(const spidar_watchdog_t *wd, uint32_t now_us);

#endif

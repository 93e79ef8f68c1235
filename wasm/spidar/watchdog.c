#include "watchdog.h"

void spidar_watchdog_start(spidar_watchdog_t *wd, uint32_t now_us, uint32_t window_us)
{
    wd->window_us = window_us;
    wd->last_feed_us = now_us;
    wd->running = true;
    wd->tripped = false;
}

void spidar_watchdog_feed(spidar_watchdog_t *wd, uint32_t now_us)
{
    if (wd->running)
        wd->last_feed_us = now_us;
}

void spidar_watchdog_stop(spidar_watchdog_t *wd) { wd->running = false; }

uint32_t spidar_watchdog_elapsed_us(const spidar_watchdog_t *wd, uint32_t now_us)
{
    return now_us - wd->last_feed_us;
}

bool spidar_watchdog_poll(spidar_watchdog_t *wd, uint32_t now_us)
{
    if (!wd->running || spidar_watchdog_elapsed_us(wd, now_us) <= wd->window_us)
        return false;
    wd->running = false;
    wd->tripped = true;
    return true;
}

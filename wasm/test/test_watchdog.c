/* Watchdog: trips only after the window, exactly once, latches until restarted, and is
 * immune to the u32 microsecond clock wrapping. */
#include "check.h"
#include "watchdog.h"

static void test_basic(uint32_t t0)
{
    spidar_watchdog_t wd = {0};
    CHECK(!spidar_watchdog_poll(&wd, t0 + 5000000u), "a stopped watchdog never trips");
    spidar_watchdog_start(&wd, t0, 100000);
    CHECK(!spidar_watchdog_poll(&wd, t0 + 100000u), "not tripped at exactly the window (t0 %u)", t0);
    spidar_watchdog_feed(&wd, t0 + 90000u);
    CHECK(!spidar_watchdog_poll(&wd, t0 + 150000u), "a feed extends the window");
    CHECK(spidar_watchdog_poll(&wd, t0 + 190001u), "trips 1 us after the window");
    CHECK(wd.tripped && !wd.running, "tripped and stopped");
    CHECK(!spidar_watchdog_poll(&wd, t0 + 300000u), "reports the trip once");
    spidar_watchdog_feed(&wd, t0 + 300000u);
    CHECK(wd.tripped, "a feed does not clear the trip");
    spidar_watchdog_stop(&wd);
    CHECK(wd.tripped, "stopping does not clear the trip");
    spidar_watchdog_start(&wd, t0 + 400000u, 100000);
    CHECK(!wd.tripped && wd.running, "a restart clears the trip");
    spidar_watchdog_stop(&wd);
    CHECK(!spidar_watchdog_poll(&wd, t0 + 900000u) && !wd.tripped, "stopped before the deadline: no trip");
}

static void test_feed_stream(void)
{
    spidar_watchdog_t wd = {0};
    spidar_watchdog_start(&wd, 0, 20000);
    bool tripped = false;
    for (uint32_t t = 0; t < 10000000u; t += 1000) { /* 10 s at 1 kHz, fed at 60 Hz */
        if (t % 16000 == 0)
            spidar_watchdog_feed(&wd, t);
        tripped = tripped || spidar_watchdog_poll(&wd, t);
    }
    CHECK(!tripped, "a 60 Hz feed keeps a 20 ms watchdog alive");
    CHECK(spidar_watchdog_elapsed_us(&wd, 10000000u) <= 16000u, "elapsed since the last feed");
}

int main(void)
{
    test_basic(0);
    test_basic(1234567u);
    test_basic(0xFFFFFFFFu - 50000u); /* the window spans the wrap */
    test_feed_stream();
    return check_done("watchdog");
}

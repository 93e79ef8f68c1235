import { expect, test } from '@playwright/test';
import { openApp } from './helpers';

// The haptic loop off the main thread (issue 11, problem 8): under the real-time clock the SPIDAR-H host runs in
// its worker and the emulated device in its own, so a page whose main thread stalls (WebGL on a CPU, a long task)
// does not starve the device. The counts are the emulator's own record of what reached the device.

const STALL_MS = 300;

test('the main thread stalls for 300 ms: FORCE keeps reaching the device and its watchdog does not trip', async ({
  page,
}) => {
  const errors = await openApp(page, 'seed=7&predict=off&device=emulated');
  await page.click('#spidar-connect');
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.status().link), { timeout: 30_000 }).toBe('armed');
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.status().live)).toBe(true);
  // The stream has settled: FORCE frames are being recorded by the device.
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.emulator!.forces().length)).toBeGreaterThan(100);
  const before = await page.evaluate(() => ({
    arms: window.rvh.spidar.emulator!.received().filter((f) => f.name === 'ARM').length,
    trips: window.rvh.spidar.status().watchdogTrips ?? 0,
  }));
  // A busy loop: nothing on the page runs meanwhile (no Sim α step, no timer, no message).
  const stall = await page.evaluate(`(() => {
    const start = performance.now();
    while (performance.now() - start < ${STALL_MS}) {}
    return { start, end: performance.now() };
  })()`);
  const { start, end } = stall as { start: number; end: number };
  // The device worker's record comes in after the stall.
  await expect
    .poll(() => page.evaluate((t) => window.rvh.spidar.emulator!.forces().some((f) => f.wallMs > t + 100), end))
    .toBe(true);
  const seen = await page.evaluate(
    ({ start, end }) => {
      const emu = window.rvh.spidar.emulator!;
      const during = emu.forces().filter((f) => f.wallMs >= start && f.wallMs <= end);
      const gapsMs = during.slice(1).map((f, i) => (f.deviceUs - during[i].deviceUs) / 1000);
      return {
        during: during.length,
        maxGapMs: Math.max(0, ...gapsMs),
        arms: emu.received().filter((f) => f.name === 'ARM').length,
        flags: emu.flags(),
        status: window.rvh.spidar.status(),
      };
    },
    { start, end },
  );
  // FORCE kept coming during the stall (the page sent none: it was stalled), closer together than the watchdog.
  expect(seen.during).toBeGreaterThanOrEqual(10);
  expect(seen.maxGapMs).toBeLessThan(100);
  // No trip: no FAULT counted, no re-ARM sent, the device still armed.
  expect(seen.arms).toBe(before.arms);
  expect(seen.status.watchdogTrips ?? 0).toBe(before.trips);
  expect(seen.flags).toMatchObject({ armed: true, watchdogTripped: false });
  expect(seen.status).toMatchObject({ link: 'armed', live: true, forcesRefused: 0 });
  expect(errors).toEqual([]);
});

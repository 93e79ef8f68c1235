import { expect } from '@playwright/test';
import { openApp, test } from './helpers';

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

// In real time the calibration store is the worker's, and a worker has no localStorage: the page stores each
// calibration and answers, and the worker applies it only once stored (issue 11, problem 5).
test('real time: a calibration the browser cannot save is not applied, from Calibrate or Import, and says why once', async ({
  page,
}) => {
  const errors = await openApp(page, 'seed=7&predict=off&device=emulated');
  const said: string[] = [];
  page.on('console', (m) => {
    if (m.text().startsWith('[rvh] ')) said.push(m.text().slice(6));
  });
  await page.click('#spidar-connect');
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.status().live), { timeout: 30_000 }).toBe(true);
  const before = (await page.evaluate(() => window.rvh.spidar.calibration()))!;
  const stored = await page.evaluate(() => localStorage.getItem('rvh.spidar.calibrations.v1'));
  const calibration = () => page.evaluate(() => window.rvh.spidar.calibration());
  const upload = (name: string, cal: unknown) =>
    page.setInputFiles('#spidar-import', {
      name,
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(cal)),
    });
  const moved = {
    ...before,
    homeDevice: [[0.2, 0.3, 0.1], before.homeDevice[1]],
    calibratedAt: '2026-01-01T00:00:00Z',
  };
  // Storage.prototype.setItem throws as a full localStorage does; the original is kept to put back.
  await page.evaluate(() => {
    const w = window as unknown as { keepSetItem?: PropertyDescriptor };
    w.keepSetItem = Object.getOwnPropertyDescriptor(Storage.prototype, 'setItem');
    Storage.prototype.setItem = () => {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  const NOT_SAVED = 'it could not be saved in this browser (The quota has been exceeded.), so it was not applied.';

  const saidBefore = said.length;

  // Import: refused, and the previous calibration stays in use.
  await upload('full.json', moved);
  await expect(page.locator('#messages')).toContainText(`The calibration in full.json was not used: ${NOT_SAVED}`);

  // Calibrate with the grips held elsewhere: refused too.
  await page.evaluate(() => {
    const emu = window.rvh.spidar.emulator!;
    const add = (a: number[], b: number[]) => a.map((v, i) => v + b[i]) as [number, number, number];
    emu.moveGrip('right', add(emu.home('right'), [0.05, 0.04, 0.03]));
  });
  await page.waitForTimeout(200);
  await page.click('#spidar-calibrate');
  await expect(page.locator('#messages')).toContainText(`Calibration failed: ${NOT_SAVED}`);
  // Long enough for any status the worker posts after a change (every 8 ms) to have come.
  await page.waitForTimeout(300);
  expect(await calibration()).toEqual(before);
  expect(await page.evaluate(() => localStorage.getItem('rvh.spidar.calibrations.v1'))).toBe(stored);
  // One message for each, and none saying it was applied or is in use.
  expect(said.slice(saidBefore).filter((t) => /calibrat/i.test(t))).toEqual([
    `The calibration in full.json was not used: ${NOT_SAVED}`,
    `Calibration failed: ${NOT_SAVED}`,
  ]);

  // With the storage back, the same import is saved, then applied.
  await page.evaluate(() => {
    const w = window as unknown as { keepSetItem: PropertyDescriptor };
    Object.defineProperty(Storage.prototype, 'setItem', w.keepSetItem);
  });
  await upload('ok.json', moved);
  await expect(page.locator('#messages')).toContainText(
    'SPIDAR-H calibration imported from ok.json and saved in this browser.',
  );
  await expect.poll(calibration).toEqual(moved);
  expect(await page.evaluate(() => localStorage.getItem('rvh.spidar.calibrations.v1'))).toContain(
    '2026-01-01T00:00:00Z',
  );
  expect(errors).toEqual([]);
});

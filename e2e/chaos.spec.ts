import { expect } from '@playwright/test';
import { test } from './helpers';
import { FAULTS, openChaos, runChaos } from './chaos';

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => localStorage.clear());
});

test('chaos: seeded faults between punches (workers, the wire, unplug storms, bad input); the app comes through each', async ({
  page,
}) => {
  test.setTimeout(600_000);
  await openChaos(page, 3);
  const rounds = await runChaos(page, 3, FAULTS.length);
  expect(new Set(rounds.map((r) => r.fault)).size).toBe(FAULTS.length);
  // After the last storm the link comes back by itself.
  await expect
    .poll(async () => {
      await page.evaluate(() => window.rvh.step(100));
      return page.evaluate(() => window.rvh.spidar.status().link);
    })
    .toBe('armed');
});

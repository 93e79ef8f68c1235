// The test harness's costs (`npm run bench -- harness`, issue 22): the wall time of one rvh.step(1) call under the
// manual clock, with and without device=emulated, and with the emulated SPIDAR-H connected the wall time per
// simulated millisecond. Printed, never asserted.
import type { Page } from '@playwright/test';
import type { RvhApi } from '../src/app/automation';
import { quantile } from '../src/math/rolling-stats';
import { withChromium } from './chromium';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

const PORT = 5196;
/** rvh.step(1) calls timed per page, after a warm-up of the same number. */
const CALLS = Number(process.env.RVH_HARNESS_CALLS ?? 300);
/** Simulated ms stepped with the device connected, in calls of this many steps. */
const CONNECTED_MS = 2000;
const CONNECTED_BATCH = 100;

export interface HarnessFigures {
  /** Wall ms per rvh.step(1) call: median and mean. */
  stepCall: { median: number; mean: number };
  stepCallEmulated: { median: number; mean: number };
  /** With the emulated SPIDAR-H armed: wall ms per simulated ms (rvh.step in calls of CONNECTED_BATCH). */
  connectedMsPerSimMs: number;
}

/** Times `calls` rvh.step(1) calls, each its own round trip as a test makes it; ms each. */
async function stepCalls(page: Page, calls: number): Promise<number[]> {
  const out: number[] = [];
  for (let i = 0; i < calls; i++) {
    const t0 = performance.now();
    await page.evaluate(() => window.rvh.step(1));
    out.push(performance.now() - t0);
  }
  return out;
}

const summary = (xs: number[]) => {
  return { median: quantile(xs, 0.5), mean: xs.reduce((a, b) => a + b, 0) / xs.length };
};

export async function benchHarness(): Promise<HarnessFigures> {
  return withChromium(PORT, async (browser, url) => {
    const page = await browser.newPage({ baseURL: url, viewport: { width: 1280, height: 720 } });
    const timed = async (query: string) => {
      await page.goto(`${url}?${query}`);
      await page.evaluate(() => window.rvh.ready);
      await stepCalls(page, CALLS);
      return summary(await stepCalls(page, CALLS));
    };
    const stepCall = await timed('clock=manual&seed=7&predict=off');
    const stepCallEmulated = await timed('clock=manual&seed=7&predict=off&device=emulated');
    await page.click('#spidar-connect');
    await page.waitForFunction(() => window.rvh.spidar.status().link === 'hello');
    for (let i = 0; i < 50 && (await page.evaluate(() => window.rvh.spidar.status().link)) !== 'armed'; i++)
      await page.evaluate(() => window.rvh.step(10));
    const t0 = performance.now();
    for (let ms = 0; ms < CONNECTED_MS; ms += CONNECTED_BATCH)
      await page.evaluate((n) => window.rvh.step(n), CONNECTED_BATCH);
    const connectedMsPerSimMs = (performance.now() - t0) / CONNECTED_MS;
    const link = await page.evaluate(() => window.rvh.spidar.status().link);
    if (link !== 'armed') throw new Error(`the emulated SPIDAR-H did not stay armed (link: ${link})`);
    return { stepCall, stepCallEmulated, connectedMsPerSimMs };
  });
}

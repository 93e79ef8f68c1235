// The haptic loop against a starved renderer (`npm run bench -- haptic`, issue 11): the emulated SPIDAR-H in real
// time on a page drawing at ≤ 5 fps (a large viewport, adaptive quality off: the frame rate got is measured with a
// requestAnimationFrame counter), for RVH_HAPTIC_MIN minutes of seeded punches at the VH so contacts make forces.
// Reports the FORCE frames the device received per second of device time and of wall time, their gaps, watchdog
// trips, the link, the largest |FORCE| against the clamp, Sim α's real-time factor and the fps. The issue's target:
// FORCE ≥ 250 Hz and no watchdog trip at ≤ 5 fps. Printed, never asserted.
import type { Page } from '@playwright/test';
import type { RvhApi } from '../src/app/automation';
import { seededRandom } from '../src/math/random';
import { quantileOfSorted } from '../src/math/rolling-stats';
import { withChromium } from './chromium';
import { PUNCH_PERIOD_S, punchAtVh } from './soak-bench';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

const PORT = 5194;
const SEED = 1;
/** Big enough that SwiftShader draws the default scene at ≤ 5 fps with adaptive quality off. */
const VIEWPORT = { width: 1920, height: 1080 };
const HAPTIC_MIN = Number(process.env.RVH_HAPTIC_MIN ?? 5);
export const TARGET_FORCE_HZ = 250;
export const TARGET_MAX_FPS = 5;
/** How long Connect may take to reach `armed`, wall ms. */
const ARM_TIMEOUT_MS = 20_000;
/** Settling after the link is armed, before measuring, wall ms. */
const WARM_UP_MS = 3000;
/** Reading the FORCE log this often keeps well inside what it holds (50,000 frames: ≈ 100 s at 500 Hz). */
const FORCE_POLL_MS = 20_000;
const STATUS_POLL_MS = 1000;

export interface Spread {
  n: number;
  p50: number;
  p99: number;
  max: number;
}

export interface PerSecond {
  /** Whole seconds counted (the partial last one is left out). */
  seconds: number;
  mean: number;
  min: number;
  p50: number;
  /** Seconds with fewer than TARGET_FORCE_HZ frames. */
  belowTarget: number;
}

export interface HapticFigures {
  seed: number;
  viewport: { width: number; height: number };
  minutes: number;
  /** Wall ms from pressing Connect until `armed`; null if it never got there within ARM_TIMEOUT_MS. */
  armedAfterMs: number | null;
  fps: number;
  realTimeFactor: number;
  punches: number;
  forceFrames: number;
  forceFramesNonZero: number;
  forceFramesNaN: number;
  perDeviceSecond: PerSecond;
  perWallSecond: PerSecond;
  gapDeviceMs: Spread;
  gapWallMs: Spread;
  /** Did the device's log drop frames between two reads (then the counts above are short)? */
  logOverflowed: boolean;
  watchdogTrips: number;
  /** The link's state at each status poll (once a second, fewer when the page is slow to answer). */
  linkPolls: Record<string, number>;
  linkAtEnd: string;
  /** The driver's own figure at the end (per second of host time). */
  driverForceRateHz: number;
  maxForceN: number;
  clampN: number;
}

/** [deviceUs, wallMs, max |FORCE| of the two hands] of each FORCE frame. */
type ForceRow = [number, number, number];

export function spread(xs: readonly number[]): Spread {
  const s = [...xs].sort((a, b) => a - b);
  return { n: s.length, p50: quantileOfSorted(s, 0.5), p99: quantileOfSorted(s, 0.99), max: quantileOfSorted(s, 1) };
}

/** Frames counted in each whole second from `fromMs` (times in ms), the partial last second left out. */
export function perSecond(timesMs: readonly number[], fromMs: number, toMs: number): PerSecond {
  const seconds = Math.floor((toMs - fromMs) / 1000);
  const counts = new Array<number>(seconds).fill(0);
  for (const t of timesMs) {
    const k = Math.floor((t - fromMs) / 1000);
    if (k >= 0 && k < seconds) counts[k]++;
  }
  const sorted = [...counts].sort((a, b) => a - b);
  return {
    seconds,
    mean: counts.reduce((s, c) => s + c, 0) / seconds,
    min: sorted[0] ?? NaN,
    p50: sorted[Math.floor(seconds / 2)] ?? NaN,
    belowTarget: counts.filter((c) => c < TARGET_FORCE_HZ).length,
  };
}

const gaps = (xs: readonly number[]) => xs.slice(1).map((x, i) => x - xs[i]);

/**
 * The FORCE frames the device received after `cutoffUs`; whether the log still starts where it did (`first`: the
 * device time and seq of its first frame), else it has begun dropping its oldest frames; and its oldest FORCE frame.
 */
function readForces(
  page: Page,
  cutoffUs: number,
): Promise<{ first: [number, number]; oldestForceUs: number; rows: ForceRow[] }> {
  return page.evaluate((cutoff) => {
    const emu = window.rvh.spidar.emulator!;
    const log = emu.received();
    const all = emu.forces();
    return {
      first: [log[0]?.deviceUs ?? NaN, log[0]?.seq ?? NaN],
      oldestForceUs: all.length ? all[0].deviceUs : Infinity,
      rows: all
        .filter((f) => f.deviceUs > cutoff)
        .map((f): [number, number, number] => [
          f.deviceUs,
          f.wallMs,
          Math.max(Math.hypot(...f.right), Math.hypot(...f.left)),
        ]),
    };
  }, cutoffUs);
}

/** Press Connect and wait in real time until the link is armed; the wall ms it took, or null. */
async function connect(page: Page): Promise<number | null> {
  const start = Date.now();
  await page.click('#spidar-connect');
  while (Date.now() - start < ARM_TIMEOUT_MS) {
    if ((await page.evaluate(() => window.rvh.spidar.status().link)) === 'armed') return Date.now() - start;
    await page.waitForTimeout(50);
  }
  return null;
}

function progress(text: string): void {
  process.stderr.write(`  haptic: ${text}\n`);
}

export async function benchHaptic(): Promise<HapticFigures> {
  return withChromium(PORT, async (browser, url) => {
    const page = await browser.newPage({ viewport: VIEWPORT });
    await page.goto(`${url}?device=emulated&seed=${SEED}`);
    await page.evaluate(() => window.rvh.ready);
    await page.evaluate(() => {
      window.rvh.settings.adaptiveQuality = false;
    });
    const armedAfterMs = await connect(page);
    progress(armedAfterMs === null ? 'the link did not arm; measuring anyway' : `armed after ${armedAfterMs} ms`);
    await page.waitForTimeout(WARM_UP_MS);

    // A string, so the bundler's helper names do not reach the page.
    await page.evaluate(`(() => {
      window.__benchFrames = 0;
      const count = () => { window.__benchFrames++; requestAnimationFrame(count); };
      requestAnimationFrame(count);
    })()`);
    const start = await page.evaluate(() => {
      const forces = window.rvh.spidar.emulator!.forces();
      return {
        simS: window.rvh.state().time,
        wallMs: performance.now(),
        deviceUs: window.rvh.spidar.emulator!.deviceTimeMs * 1000,
        lastForceUs: forces.length ? forces[forces.length - 1].deviceUs : 0,
        trips: window.rvh.spidar.status().watchdogTrips ?? 0,
        frames: (window as unknown as { __benchFrames: number }).__benchFrames,
      };
    });

    const random = seededRandom(SEED);
    const rows: ForceRow[] = [];
    const linkPolls: Record<string, number> = {};
    let cutoffUs = start.lastForceUs;
    let logOverflowed = false;
    let punches = 0;
    const { first } = await readForces(page, Infinity);
    const pull = async () => {
      const got = await readForces(page, cutoffUs);
      const dropping = got.first[0] !== first[0] || got.first[1] !== first[1];
      if (dropping && got.oldestForceUs > cutoffUs) logOverflowed = true;
      rows.push(...got.rows);
      if (got.rows.length) cutoffUs = got.rows[got.rows.length - 1][0];
    };
    const begin = Date.now();
    const endMs = begin + HAPTIC_MIN * 60_000;
    let nextPunch = begin + PUNCH_PERIOD_S * 1000;
    let nextStatus = begin + STATUS_POLL_MS;
    let nextPull = begin + FORCE_POLL_MS;
    while (Date.now() < endMs) {
      const now = Date.now();
      if (now >= nextPunch) {
        if (await punchAtVh(page, random)) punches++;
        nextPunch += PUNCH_PERIOD_S * 1000;
      }
      if (now >= nextStatus) {
        const link = await page.evaluate(() => window.rvh.spidar.status().link);
        linkPolls[link] = (linkPolls[link] ?? 0) + 1;
        nextStatus += STATUS_POLL_MS;
      }
      if (now >= nextPull) {
        await pull();
        progress(`${((Date.now() - begin) / 60_000).toFixed(1)} / ${HAPTIC_MIN} min, ${rows.length} FORCE frames`);
        nextPull += FORCE_POLL_MS;
      }
      await page.waitForTimeout(Math.max(0, Math.min(nextPunch, nextStatus, nextPull, endMs) - Date.now()));
    }
    await pull();
    const end = await page.evaluate(() => {
      const s = window.rvh.spidar.status();
      return {
        simS: window.rvh.state().time,
        wallMs: performance.now(),
        deviceUs: window.rvh.spidar.emulator!.deviceTimeMs * 1000,
        trips: s.watchdogTrips ?? 0,
        link: s.link,
        forceRateHz: s.forceRateHz ?? NaN,
        frames: (window as unknown as { __benchFrames: number }).__benchFrames,
        clampN: window.rvh.settings.spidarMaxForceN,
      };
    });
    await page.close();

    const wallS = (end.wallMs - start.wallMs) / 1000;
    const deviceMs = rows.map((r) => r[0] / 1000);
    const wallMs = rows.map((r) => r[1]);
    const norms = rows.map((r) => r[2]);
    return {
      seed: SEED,
      viewport: VIEWPORT,
      minutes: HAPTIC_MIN,
      armedAfterMs,
      fps: (end.frames - start.frames) / wallS,
      realTimeFactor: (end.simS - start.simS) / wallS,
      punches,
      forceFrames: rows.length,
      forceFramesNonZero: norms.filter((n) => n > 0).length,
      forceFramesNaN: norms.filter((n) => Number.isNaN(n)).length,
      perDeviceSecond: perSecond(deviceMs, start.deviceUs / 1000, end.deviceUs / 1000),
      perWallSecond: perSecond(wallMs, start.wallMs, end.wallMs),
      gapDeviceMs: spread(gaps(deviceMs)),
      gapWallMs: spread(gaps(wallMs)),
      logOverflowed,
      watchdogTrips: end.trips - start.trips,
      linkPolls,
      linkAtEnd: end.link,
      driverForceRateHz: end.forceRateHz,
      maxForceN: norms.reduce((m, n) => (n > m ? n : m), 0),
      clampN: end.clampN,
    };
  });
}

// The soak (`npm run bench -- soak`, issue 11): the page at 1280×720 with its default settings and mouse input,
// a seeded punch at the VH's head or chest every 1.5 s, for RVH_SOAK_MIN minutes of real time and then
// RVH_SOAK_SIM_S simulated seconds under the manual clock. Sampled as it goes: the JS heap after a forced GC, Sim α's
// WASM memory, DOM nodes, event listeners, workers and console errors; each gets its start, end and least-squares
// slope per minute (wall minutes in real time, simulated minutes under the manual clock). Printed, never asserted.
import type { Browser, CDPSession, Page } from '@playwright/test';
import type { RvhApi } from '../src/app/automation';
import { seededRandom } from '../src/math/random';
import { withChromium } from './chromium';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

const PORT = 5193;
const SEED = 1;
const VIEWPORT = { width: 1280, height: 720 };
const REALTIME_MIN = Number(process.env.RVH_SOAK_MIN ?? 10);
const MANUAL_SIM_S = Number(process.env.RVH_SOAK_SIM_S ?? 600);
/** A punch this often, s (wall s in real time, simulated s under the manual clock); the haptic bench's too. */
export const PUNCH_PERIOD_S = 1.5;
const REALTIME_SAMPLE_S = 30;
const MANUAL_SAMPLE_SIM_S = 60;
/** Decimal megabytes, as the issue quotes them. */
const BYTES_PER_MB = 1e6;
/** Console errors kept in the results (the count is always whole). */
const ERRORS_KEPT = 20;

/**
 * Installed before the page's scripts: keeps every WebAssembly.Memory that an instance exports, marked by whether
 * it is a SPIDAR-H core (its exports are spidar_*), so Sim α's MuJoCo memory can be read without touching src/.
 * (CDP's Runtime.queryObjects would find them too, but crashes this page's renderer.) Workers are not reached.
 */
const WASM_MEMORY_HOOK = `(() => {
  const kept = [];
  window.__benchWasmMemories = kept;
  const keep = (instance) => {
    const names = Object.keys(instance.exports);
    for (const v of Object.values(instance.exports))
      if (v instanceof WebAssembly.Memory) kept.push({ spidar: names.some((n) => n.startsWith('spidar_')), memory: v });
  };
  const instantiate = WebAssembly.instantiate;
  WebAssembly.instantiate = async function (...args) {
    const r = await instantiate.apply(this, args);
    keep(r instanceof WebAssembly.Instance ? r : r.instance);
    return r;
  };
  const streaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = async function (...args) {
    const r = await streaming.apply(this, args);
    keep(r.instance);
    return r;
  };
})()`;

/** The page's side of a sample: MuJoCo's WASM memory (main thread), WASM instances, elements, Sim α time. */
const PAGE_SAMPLE = `(() => {
  const kept = window.__benchWasmMemories ?? [];
  return {
    wasmBytes: kept.filter((k) => !k.spidar).reduce((s, k) => s + k.memory.buffer.byteLength, 0),
    wasmInstances: kept.length,
    elements: document.getElementsByTagName('*').length,
    simTimeS: window.rvh.state().time,
  };
})()`;

export interface SoakSample {
  /** Since the start: wall minutes in real time, simulated minutes under the manual clock. */
  minute: number;
  simTimeS: number;
  punches: number;
  jsHeapMB: number;
  wasmMB: number;
  wasmInstances: number;
  domElements: number;
  /** CDP's count of DOM nodes alive, detached ones included. */
  domNodes: number;
  listeners: number;
  workers: number;
  consoleErrors: number;
}

export const SOAK_METRICS = [
  'jsHeapMB',
  'wasmMB',
  'wasmInstances',
  'domElements',
  'domNodes',
  'listeners',
  'workers',
  'consoleErrors',
] as const;
export type SoakMetric = (typeof SOAK_METRICS)[number];

export interface Trend {
  start: number;
  end: number;
  slopePerMin: number;
}

export interface SoakRun {
  clock: 'realtime' | 'manual';
  /** The length asked for, in the run's minutes. */
  minutes: number;
  wallMinutes: number;
  punches: number;
  /** Punches rvh.punch refused (never expected: the targets are the VH's own bodies). */
  punchesRefused: number;
  samples: SoakSample[];
  trends: Record<SoakMetric, Trend>;
  /** The first ERRORS_KEPT console errors (their count is the samples' consoleErrors). */
  consoleErrors: string[];
}

export interface SoakFigures {
  seed: number;
  viewport: { width: number; height: number };
  punchPeriodS: number;
  runs: SoakRun[];
}

/** Least-squares slope of y over x; NaN for fewer than two distinct x. */
export function slope(xs: readonly number[], ys: readonly number[]): number {
  const n = xs.length;
  const mx = xs.reduce((s, x) => s + x, 0) / n;
  const my = ys.reduce((s, y) => s + y, 0) / n;
  let sxy = 0;
  let sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) ** 2;
  }
  return sxx > 0 ? sxy / sxx : NaN;
}

function trends(samples: readonly SoakSample[]): Record<SoakMetric, Trend> {
  const xs = samples.map((s) => s.minute);
  const entries = SOAK_METRICS.map((m) => {
    const ys = samples.map((s) => s[m]);
    return [m, { start: ys[0], end: ys[ys.length - 1], slopePerMin: slope(xs, ys) }] as const;
  });
  return Object.fromEntries(entries) as Record<SoakMetric, Trend>;
}

/**
 * A seeded punch of either hand at the VH's head or chest (a few cm around its centre), the mouse moved onto the
 * target first as a user aims. Resolves false if rvh.punch refused it.
 */
export async function punchAtVh(page: Page, random: () => number): Promise<boolean> {
  const hand: 'left' | 'right' = random() < 0.5 ? 'left' : 'right';
  const region: 'head' | 'chest' = random() < 0.5 ? 'head' : 'chest';
  const dy = (random() - 0.5) * 0.08;
  const dz = (random() - 0.5) * 0.08;
  const aim = await page.evaluate(
    ({ region, dy, dz }) => {
      const c = window.rvh.state().vh[region].pos;
      const target: [number, number, number] = [c[0] + 0.05, c[1] + dy, c[2] + dz];
      return { target, screen: window.rvh.screenPoint(target) };
    },
    { region, dy, dz },
  );
  await page.mouse.move(aim.screen.x, aim.screen.y);
  return page.evaluate(
    ({ hand, target }) => {
      try {
        window.rvh.punch({ hand, target });
        return true;
      } catch {
        return false;
      }
    },
    { hand, target: aim.target },
  );
}

/** A page of the app at the soak's viewport, with the WASM hook, console errors collected and a CDP session. */
async function openSoakPage(
  browser: Browser,
  url: string,
  query: string,
): Promise<{ page: Page; cdp: CDPSession; errors: string[] }> {
  const page = await browser.newPage({ viewport: VIEWPORT });
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.addInitScript(WASM_MEMORY_HOOK);
  await page.goto(`${url}?${query}`);
  await page.evaluate(() => window.rvh.ready);
  return { page, cdp: await page.context().newCDPSession(page), errors };
}

async function sample(
  page: Page,
  cdp: CDPSession,
  minute: number,
  punches: number,
  errors: readonly string[],
): Promise<SoakSample> {
  await cdp.send('HeapProfiler.collectGarbage');
  const heap = await cdp.send('Runtime.getHeapUsage');
  const dom = await cdp.send('Memory.getDOMCounters');
  const p = await page.evaluate<{ wasmBytes: number; wasmInstances: number; elements: number; simTimeS: number }>(
    PAGE_SAMPLE,
  );
  return {
    minute,
    simTimeS: p.simTimeS,
    punches,
    jsHeapMB: heap.usedSize / BYTES_PER_MB,
    wasmMB: p.wasmBytes / BYTES_PER_MB,
    wasmInstances: p.wasmInstances,
    domElements: p.elements,
    domNodes: dom.nodes,
    listeners: dom.jsEventListeners,
    workers: page.workers().length,
    consoleErrors: errors.length,
  };
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, Math.max(0, ms)));

function progress(text: string): void {
  process.stderr.write(`  soak: ${text}\n`);
}

/** (a) Real time: a punch every PUNCH_PERIOD_S of wall time, a sample every REALTIME_SAMPLE_S. */
async function soakRealtime(browser: Browser, url: string) {
  const { page, cdp, errors } = await openSoakPage(browser, url, `seed=${SEED}`);
  const random = seededRandom(SEED);
  const samples: SoakSample[] = [];
  let punches = 0;
  let refused = 0;
  const start = Date.now();
  const endMs = start + REALTIME_MIN * 60_000;
  let nextSample = start;
  let nextPunch = start + PUNCH_PERIOD_S * 1000;
  for (;;) {
    if (Date.now() >= nextSample) {
      const minute = (Date.now() - start) / 60_000;
      samples.push(await sample(page, cdp, minute, punches, errors));
      progress(`real time ${minute.toFixed(1)} / ${REALTIME_MIN} min`);
      if (nextSample >= endMs) break;
      nextSample = Math.min(nextSample + REALTIME_SAMPLE_S * 1000, endMs);
    }
    if (Date.now() >= nextPunch) {
      if (await punchAtVh(page, random)) punches++;
      else refused++;
      nextPunch += PUNCH_PERIOD_S * 1000;
    }
    await sleep(Math.min(nextPunch, nextSample) - Date.now());
  }
  return endRun(page, { clock: 'realtime', minutes: REALTIME_MIN, start, punches, refused, samples, errors });
}

/** (b) Manual clock: a punch every PUNCH_PERIOD_S of simulated time through rvh.step, a sample every minute of it. */
async function soakManual(browser: Browser, url: string) {
  const { page, cdp, errors } = await openSoakPage(browser, url, `clock=manual&seed=${SEED}`);
  const random = seededRandom(SEED);
  const stepsPerPunch = await page.evaluate(
    (s) => Math.round((s * 1000) / window.rvh.settings.timestepMs),
    PUNCH_PERIOD_S,
  );
  const punchesPerSample = Math.round(MANUAL_SAMPLE_SIM_S / PUNCH_PERIOD_S);
  const totalPunches = Math.round(MANUAL_SIM_S / PUNCH_PERIOD_S);
  const samples: SoakSample[] = [];
  let punches = 0;
  let refused = 0;
  const start = Date.now();
  samples.push(await sample(page, cdp, 0, 0, errors));
  for (let k = 1; k <= totalPunches; k++) {
    if (await punchAtVh(page, random)) punches++;
    else refused++;
    await page.evaluate((n) => window.rvh.step(n).then(() => undefined), stepsPerPunch);
    if (k % punchesPerSample === 0 || k === totalPunches) {
      const minute = (k * PUNCH_PERIOD_S) / 60;
      samples.push(await sample(page, cdp, minute, punches, errors));
      progress(`manual clock ${(minute * 60).toFixed(0)} / ${MANUAL_SIM_S} simulated s`);
    }
  }
  return endRun(page, { clock: 'manual', minutes: MANUAL_SIM_S / 60, start, punches, refused, samples, errors });
}

/** A run's figures from its counts and samples (trends fitted, errors capped); then the page is closed. */
async function endRun(
  page: Page,
  r: Pick<SoakRun, 'clock' | 'minutes' | 'punches' | 'samples'> & { start: number; refused: number; errors: string[] },
): Promise<SoakRun> {
  const run: SoakRun = {
    clock: r.clock,
    minutes: r.minutes,
    wallMinutes: (Date.now() - r.start) / 60_000,
    punches: r.punches,
    punchesRefused: r.refused,
    samples: r.samples,
    trends: trends(r.samples),
    consoleErrors: r.errors.slice(0, ERRORS_KEPT),
  };
  await page.close();
  return run;
}

export async function benchSoak(): Promise<SoakFigures> {
  return withChromium(PORT, async (browser, url) => {
    const runs = [await soakRealtime(browser, url), await soakManual(browser, url)];
    return { seed: SEED, viewport: VIEWPORT, punchPeriodS: PUNCH_PERIOD_S, runs };
  });
}

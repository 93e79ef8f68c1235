// Sim β worker liveness against issue 11's wall-time targets (`npm run bench -- liveness`): in real time, a Sim β
// worker that dies silently (a busy loop, or self.close()) is found by the next punch, and predictions must be back
// within 1 s of wall time; under the manual clock, rvh.step over a punch with a silently hung worker must return
// within 2 s. RVH_LIVENESS_TRIALS trials of each (default 5), each on a fresh page with its own seed. Printed, never
// asserted.
import type { Browser, Page } from '@playwright/test';
import { simBetaWorkers, WORKER_FAULT } from '../e2e/chaos';
import { withChromium } from './chromium';

const PORT = 5196;
const TRIALS = Number(process.env.RVH_LIVENESS_TRIALS ?? 5);
export const TARGET_BACK_MS = 1000;
export const TARGET_STEP_MS = 2000;
/** Under the manual clock: Sim α steps before the punch (the humans settle), and over it. */
const SETTLE_STEPS = 300;
export const PUNCH_STEPS = 600;
/** Wall ms between the page's start (real time: the warm-up's answer) and the fault: the pool's spare loads. */
const SETTLE_MS = 3000;
/** A real-time trial gives up waiting after this long, wall ms (it then counts as timed out). */
const GIVE_UP_MS = 30_000;

export type SilentFault = 'worker hang' | 'worker close';

export interface RealTimeTrial {
  seed: number;
  fault: SilentFault;
  /** Wall ms from the punch that found the dead worker to its error event (the verdict). */
  foundMs: number;
  /** Wall ms from that punch to the first prediction result after the verdict (punching every 100 ms meanwhile). */
  backMs: number;
  /** Wall ms from the verdict to that result: the new worker's start and its first prediction. */
  afterVerdictMs: number;
  /** No verdict or no result within GIVE_UP_MS: the figures are then how long it waited. */
  timedOut: boolean;
}

export interface ManualTrial {
  seed: number;
  /** Wall ms of rvh.step over the punch with the hung worker. */
  stepMs: number;
  /** The same step count over the same punch with the worker healthy (a fresh page), wall ms. */
  healthyStepMs: number;
  /** Wall ms into that step of the verdict (the error event) and of the first result after it (null: none). */
  verdictMs: number | null;
  backMs: number | null;
  /** Errors and prediction results in the events of that step. */
  errors: number;
  results: number;
}

type ManualStep = Pick<ManualTrial, 'stepMs' | 'verdictMs' | 'backMs' | 'errors' | 'results'>;

export interface Spread {
  median: number;
  max: number;
}

export interface LivenessFigures {
  trials: number;
  realTime: RealTimeTrial[];
  manual: ManualTrial[];
  backMs: Spread;
  foundMs: Spread;
  afterVerdictMs: Spread;
  stepMs: Spread;
  /** What the hung worker added: hung − healthy, per seed. */
  stepExcessMs: Spread;
}

/** A punch at the VH's head, as the e2e tests throw it, in the page (a string: no bundler helpers needed). */
const PUNCH = `(() => {
  const h = window.rvh.state().vh.head.pos;
  window.rvh.punch({ hand: 'left', target: [h[0] + 0.05, h[1] + 0.04, h[2]], duration: 0.3 });
})()`;

async function open(browser: Browser, url: string, query: string): Promise<Page> {
  const page = await browser.newPage();
  await page.goto(`${url}?${query}`);
  await page.evaluate('window.rvh.ready');
  await page.evaluate('window.rvh.settings.spontaneousAttacks = false');
  return page;
}

/** Let the page's Sim β answer one punch, so the worker is up (MuJoCo loaded) before it is made to die. */
async function warmUp(page: Page): Promise<void> {
  await page.evaluate(`(async () => {
    const results = () => window.rvh.events().filter((e) => e.kind === 'result').length;
    while (results() === 0) {
      ${PUNCH};
      await new Promise((r) => setTimeout(r, 500));
    }
  })()`);
}

async function kill(page: Page, fault: SilentFault): Promise<void> {
  for (const w of await simBetaWorkers(page)) await w.evaluate(WORKER_FAULT[fault]).catch(() => undefined);
}

async function realTimeTrial(
  browser: Browser,
  url: string,
  seed: number,
  fault: SilentFault,
): Promise<Omit<RealTimeTrial, 'seed' | 'fault'>> {
  const page = await open(browser, url, `seed=${seed}`);
  try {
    await warmUp(page);
    // The warm-up's threat is over before the fault, and the pool's spare has loaded: the steady state.
    await page.waitForTimeout(SETTLE_MS);
    await kill(page, fault);
    return await page.evaluate<Omit<RealTimeTrial, 'seed' | 'fault'>>(`(async () => {
      const events = () => window.rvh.events();
      const errorsBefore = events().filter((e) => e.kind === 'error').length;
      const t0 = performance.now();
      ${PUNCH};
      const waiting = () => performance.now() - t0 < ${GIVE_UP_MS};
      while (events().filter((e) => e.kind === 'error').length === errorsBefore && waiting())
        await new Promise((r) => setTimeout(r, 2));
      const found = performance.now();
      const resultsAt = events().filter((e) => e.kind === 'result').length;
      let lastPunch = found;
      while (events().filter((e) => e.kind === 'result').length === resultsAt && waiting()) {
        if (performance.now() - lastPunch >= 100) {
          ${PUNCH};
          lastPunch = performance.now();
        }
        await new Promise((r) => setTimeout(r, 2));
      }
      const back = performance.now();
      return { foundMs: found - t0, backMs: back - t0, afterVerdictMs: back - found, timedOut: !waiting() };
    })()`);
  } finally {
    await page.close();
  }
}

/** Wall ms of rvh.step(PUNCH_STEPS) over a punch, and the errors and results it logged; `hang` hangs Sim β first. */
async function manualStep(browser: Browser, url: string, seed: number, hang: boolean): Promise<ManualStep> {
  const page = await open(browser, url, `clock=manual&seed=${seed}`);
  try {
    await page.evaluate(`window.rvh.step(${SETTLE_STEPS})`);
    await page.waitForTimeout(SETTLE_MS);
    if (hang) await kill(page, 'worker hang');
    // The events are read every 5 ms while the step runs (it yields to the page at least every 100 ms).
    return await page.evaluate<ManualStep>(`(async () => {
      const from = window.rvh.events().length;
      const seen = () => window.rvh.events().slice(from);
      let verdictMs = null;
      let backMs = null;
      ${PUNCH};
      const t0 = performance.now();
      const watch = setInterval(() => {
        const ev = seen();
        const e = ev.findIndex((x) => x.kind === 'error');
        if (e >= 0 && verdictMs === null) verdictMs = performance.now() - t0;
        if (e >= 0 && backMs === null && ev.slice(e).some((x) => x.kind === 'result')) backMs = performance.now() - t0;
      }, 5);
      await window.rvh.step(${PUNCH_STEPS});
      const stepMs = performance.now() - t0;
      clearInterval(watch);
      return {
        stepMs,
        verdictMs,
        backMs,
        errors: seen().filter((e) => e.kind === 'error').length,
        results: seen().filter((e) => e.kind === 'result').length,
      };
    })()`);
  } finally {
    await page.close();
  }
}

function spread(xs: number[]): Spread {
  const s = [...xs].sort((a, b) => a - b);
  const mid = s.length / 2;
  const median = s.length % 2 ? s[Math.floor(mid)] : (s[mid - 1] + s[mid]) / 2;
  return { median, max: s[s.length - 1] };
}

function progress(text: string): void {
  process.stderr.write(`  liveness: ${text}\n`);
}

export async function benchLiveness(): Promise<LivenessFigures> {
  return withChromium(PORT, async (browser, url) => {
    const realTime: RealTimeTrial[] = [];
    const manual: ManualTrial[] = [];
    for (let k = 0; k < TRIALS; k++) {
      const seed = 11 + k;
      for (const fault of ['worker hang', 'worker close'] as const) {
        realTime.push({ seed, fault, ...(await realTimeTrial(browser, url, seed, fault)) });
        progress(`real time, seed ${seed}, ${fault}: ${realTime.at(-1)!.backMs.toFixed(0)} ms`);
      }
      const hung = await manualStep(browser, url, seed, true);
      const healthy = await manualStep(browser, url, seed, false);
      manual.push({ seed, ...hung, healthyStepMs: healthy.stepMs });
      progress(`manual clock, seed ${seed}: ${hung.stepMs.toFixed(0)} ms (healthy ${healthy.stepMs.toFixed(0)} ms)`);
    }
    return {
      trials: TRIALS,
      realTime,
      manual,
      backMs: spread(realTime.map((t) => t.backMs)),
      foundMs: spread(realTime.map((t) => t.foundMs)),
      afterVerdictMs: spread(realTime.map((t) => t.afterVerdictMs)),
      stepMs: spread(manual.map((t) => t.stepMs)),
      stepExcessMs: spread(manual.map((t) => t.stepMs - t.healthyStepMs)),
    };
  });
}

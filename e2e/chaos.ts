// The chaos suite's driver, for the e2e spec (a short run in `npm test`) and the bench (a long one): seeded faults
// between punches under the manual clock, with the emulated SPIDAR-H connected, and after each fault the checks
// that the app came through it (issue 11): no NaN in rvh.state(), no FORCE above the clamp, rvh.step answers,
// predictions resume, and each fault's message shown once.
import { expect, type Page, type Worker } from '@playwright/test';
import { seededRandom } from '../src/math/random';
import { poolSize } from '../src/mind/worker-pool';
import { openApp } from './helpers';

export const CHAOS_QUERY = 'clock=manual&device=emulated';

/** Open the page on CHAOS_QUERY with `seed`, press Connect and step until the SPIDAR-H is armed; console errors. */
export async function openChaos(page: Page, seed: number): Promise<string[]> {
  const errors = await openApp(page, `${CHAOS_QUERY}&seed=${seed}`);
  await page.click('#spidar-connect');
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.status().link)).toBe('hello');
  await page.evaluate(() => window.rvh.step(50));
  expect(await page.evaluate(() => window.rvh.spidar.status().link)).toBe('armed');
  return errors;
}

/** The faults, each the way it was seen to happen (issue 11). */
export const FAULTS = [
  'worker close',
  'worker hang',
  'worker nan',
  'garbage to host',
  'garbage to device',
  'unplug storm',
  'bad setting',
  'bad calibration',
  'bad rvh call',
] as const;
export type Fault = (typeof FAULTS)[number];

/** Faults the page must say something about (the others are refused to the caller, who gets the error). */
const NOTICED: ReadonlySet<Fault> = new Set(['worker close', 'worker hang', 'worker nan', 'unplug storm']);

export interface ChaosRound {
  fault: Fault;
  /** Messages the page showed (each once in the console) while the fault and its exchange ran. */
  messages: string[];
  /** Did a prediction come back after the fault (Sim β answered a punch)? */
  predictionsResumed: boolean;
  maxForceN: number;
  linkAfter: string;
}

/**
 * The page's Sim β workers in use, to make one fail (in real time the page also runs the SPIDAR-H haptic worker).
 * The pool keeps one more, loaded, as the spare that replaces a dead one (src/mind/sim-beta-worker.ts), started
 * after the pool's own and again at each replacement: beyond the pool's size, the newest is the spare.
 */
export async function simBetaWorkers(page: Page): Promise<Worker[]> {
  const all = page.workers().filter((w) => w.url().includes('sim-beta'));
  const size = poolSize(await page.evaluate(() => navigator.hardwareConcurrency));
  return all.length > size ? all.slice(0, -1) : all;
}

/** The ways a Sim β worker was seen to fail, each a function to evaluate in the worker. */
export const WORKER_FAULT = {
  'worker close': () => self.close(),
  'worker hang': () => {
    setTimeout(() => {
      for (;;);
    });
  },
  // The worker posts through self.postMessage: its results now carry a NaN look-ahead.
  'worker nan': () => {
    const post = self.postMessage.bind(self);
    self.postMessage = (m: { type: string; result?: object }) =>
      post(m.type === 'result' ? { ...m, result: { ...m.result, lookAheadS: NaN } } : m);
  },
} as const;

async function inject(page: Page, fault: Fault): Promise<void> {
  if (fault === 'worker close' || fault === 'worker hang' || fault === 'worker nan') {
    for (const w of await simBetaWorkers(page)) await w.evaluate(WORKER_FAULT[fault]).catch(() => undefined);
    return;
  }
  await page.evaluate(async (f) => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const refused = async (run: () => unknown) => {
      try {
        await run();
      } catch {
        return;
      }
      throw new Error(`chaos: ${f} was not refused`);
    };
    if (f === 'garbage to host') emu.injectGarbage(20_000, 'to-host');
    else if (f === 'garbage to device') emu.injectGarbage(20_000, 'to-device');
    else if (f === 'unplug storm')
      for (let i = 0; i < 10; i++) {
        emu.unplug();
        emu.replug();
      }
    else if (f === 'bad setting') {
      await refused(() => (rvh.settings.pelvisKw = 1e9));
      await refused(() => (rvh.settings.heightM = 'tall' as unknown as number));
      await refused(() => (rvh.settings = { handKd: 1e300, handMaxForceN: 1e300 } as typeof rvh.settings));
    } else if (f === 'bad calibration') {
      const good = rvh.spidar.calibration();
      await refused(() => rvh.spidar.importCalibration('{"metresPerCount": 1e300}'));
      await refused(() => rvh.spidar.importCalibration('not json'));
      if (JSON.stringify(rvh.spidar.calibration()) !== JSON.stringify(good))
        throw new Error('chaos: a refused calibration changed the calibration');
    } else {
      await refused(() => rvh.step(1e9));
      await refused(() => rvh.punch({ hand: 'left', target: [0, 0] as unknown as [number, number, number] }));
      await refused(() => rvh.punch({ hand: 'left', target: [0.5, 0, 1.5], duration: '0.3' as unknown as number }));
      await refused(() => rvh.punch({ hand: 'left', target: [0.5, 0, 1.5], duration: Infinity }));
    }
  }, fault);
}

/** A punch at the VH's head or chest, of either hand, run to its end; whether Sim β answered (a result event). */
async function exchange(page: Page, random: () => number): Promise<boolean> {
  const hand: 'left' | 'right' = random() < 0.5 ? 'left' : 'right';
  const region: 'head' | 'chest' = random() < 0.5 ? 'head' : 'chest';
  return page.evaluate(
    async ({ hand, region }) => {
      const rvh = window.rvh;
      const results = () => rvh.events().filter((e) => e.kind === 'result').length;
      const before = results();
      // A VH on its own feet that a fault threw over is stood up again within FALLEN_RESET_S of lying (game/fall-watch.ts).
      if (rvh.state().vh.head.pos[2] < 1) await rvh.step(2000);
      const c = rvh.state().vh[region].pos;
      rvh.punch({ hand, target: [c[0] + 0.05, c[1], c[2]], duration: 0.3 });
      await rvh.step(900);
      return results() > before;
    },
    { hand, region },
  );
}

/** Every number in a JSON value is finite. */
function allFinite(v: unknown): boolean {
  if (typeof v === 'number') return Number.isFinite(v);
  if (Array.isArray(v)) return v.every(allFinite);
  if (v && typeof v === 'object') return Object.values(v).every(allFinite);
  return true;
}

/** The faults in a seeded order, every kind once per FAULTS.length rounds. */
export function faultOrder(rounds: number, random: () => number): Fault[] {
  const out: Fault[] = [];
  while (out.length < rounds) {
    const pass = [...FAULTS];
    for (let i = pass.length - 1; i > 0; i--) {
      const j = Math.floor(random() * (i + 1));
      [pass[i], pass[j]] = [pass[j], pass[i]];
    }
    out.push(...pass);
  }
  return out.slice(0, rounds);
}

/** What the rounds of one page share: the seeded draws, the page's messages so far, the FORCE clamp. */
export interface ChaosRun {
  page: Page;
  random: () => number;
  shown: string[];
  maxForceN: number;
}

/** Start collecting the page's messages; the page must be open on CHAOS_QUERY with the SPIDAR-H connected. */
export async function chaosRun(page: Page, random: () => number): Promise<ChaosRun> {
  const shown: string[] = [];
  page.on('console', (m) => {
    if (m.text().startsWith('[rvh]')) shown.push(m.text());
  });
  const maxForceN = await page.evaluate(() => window.rvh.settings.spidarMaxForceN);
  return { page, random, shown, maxForceN };
}

/** One round: inject `fault`, punch until a prediction comes back (at most 3), then check the app; throws if not. */
export async function chaosRound(run: ChaosRun, fault: Fault): Promise<ChaosRound> {
  const { page, random, shown, maxForceN } = run;
  const from = shown.length;
  const forcesFrom = await page.evaluate(() => window.rvh.spidar.emulator!.forces().length);
  await inject(page, fault);
  let resumed = false;
  for (let k = 0; k < 3 && !resumed; k++) resumed = await exchange(page, random);
  const state = await page.evaluate(() => window.rvh.state());
  expect(allFinite(state), `${fault}: NaN in rvh.state()`).toBe(true);
  const peak = await page.evaluate(
    (i) =>
      Math.max(
        0,
        ...window.rvh.spidar
          .emulator!.forces()
          .slice(i)
          .flatMap((f) => [Math.hypot(...f.right), Math.hypot(...f.left)]),
      ),
    forcesFrom,
  );
  // FORCE carries float32s: a clamped vector may read back a float32 rounding (≈ 1e-7 N) above the clamp.
  expect(peak, `${fault}: a FORCE above the clamp`).toBeLessThanOrEqual(maxForceN * (1 + 1e-6));
  expect(resumed, `${fault}: predictions did not resume`).toBe(true);
  const messages = shown.slice(from);
  expect(new Set(messages).size, `${fault}: a message shown twice: ${messages.join(' | ')}`).toBe(messages.length);
  if (NOTICED.has(fault)) expect(messages.length, `${fault}: the page said nothing`).toBeGreaterThan(0);
  const linkAfter = await page.evaluate(() => window.rvh.spidar.status().link);
  return { fault, messages, predictionsResumed: resumed, maxForceN: peak, linkAfter };
}

/**
 * Run `rounds` seeded faults, each followed by punches until a prediction comes back (at most 3), checking the
 * app after each. The page must be open on CHAOS_QUERY with the SPIDAR-H connected (openChaos).
 */
export async function runChaos(page: Page, seed: number, rounds: number): Promise<ChaosRound[]> {
  const random = seededRandom(seed);
  const order = faultOrder(rounds, random);
  const run = await chaosRun(page, random);
  const out: ChaosRound[] = [];
  for (const fault of order) out.push(await chaosRound(run, fault));
  return out;
}

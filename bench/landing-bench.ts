// Issue 8's landing bench: every punch of the library (bench/punch-library.ts: shapes × peak speeds × hands ×
// regions × variations) thrown at the VH in Sim α under the manual clock, with and without reaction. Per shape
// and speed: the share landing on head or chest, the mean decision latency, the peak contact forces of blocked
// and of landed punches; for feints, the share of reactions revised within 50 ms of the stop. Figures are
// printed, never asserted. Shared by Node (bench/landing-shard.ts) and Chromium (bench/browser-bench.ts).
import { realTimeClock } from '../src/game/clock';
import { Stepper } from '../src/game/stepper';
import { SimAlpha } from '../src/game/sim-alpha';
import { DEFAULT_SETTINGS } from '../src/settings/settings';
import { DEFAULT_SCENE, type SceneOptions } from '../src/body/mjcf';
import type { Role } from '../src/body/roles';
import { shapedPunch, type Punch } from '../src/input/punch';
import { seededRandom } from '../src/math/random';
import { Mind } from '../src/mind/mind';
import { DEFAULT_MIND_PARAMS, type MindParams } from '../src/mind/params';
import type { Predictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import {
  LIBRARY_PEAK_SPEEDS_MPS,
  LIBRARY_SHAPES,
  punchLibrary,
  type LibraryPunch,
  type LibraryShape,
  type Region,
} from './punch-library';

const SETTLE_STEPS = 300;
/** After the punch is back home, the episode runs on this long, s. */
const TAIL_S = 0.1;
/** A feint's reaction counts as revised if it ends within this long of the stop, s. */
const REVISE_WITHIN_S = 0.05;

/** The point a punch at a region aims at: 5 cm in front of the body's centre, to its left or right. */
export function regionPoint(w: SimAlpha, r: Region): [number, number, number] {
  const c = w.bodyPos('vh', r.part);
  const dy = (r.side === 'left' ? 1 : -1) * (r.part === 'head' ? 0.04 : 0.06);
  return [c[0] + 0.05, c[1] + dy, c[2] + (r.part === 'head' ? 0 : -0.03)];
}

/** The library for a scene (the default one unless given), from the settled guard of both humans. */
export function defaultLibrary(mj: Mujoco, variations: number, seed = 8, scene = DEFAULT_SCENE): LibraryPunch[] {
  const w = new SimAlpha(mj, scene);
  w.run(SETTLE_STEPS);
  const guard = { left: w.bodyPos('avatar', 'left_hand'), right: w.bodyPos('avatar', 'right_hand') };
  const lib = punchLibrary({ regionPoint: (r) => regionPoint(w, r), guard, seed, variations });
  w.dispose();
  return lib;
}

export interface LibraryOutcome {
  id: string;
  shape: LibraryShape;
  peakSpeedMps: number;
  reactive: boolean;
  landed: boolean;
  /** Largest contact force of the fist on the VH's head or chest (landed) or its arms (blocked), N. */
  peakLandedN: number;
  peakBlockedN: number;
  /** Wall time from the attack onset to the first reaction (a ① or a ③ block), ms. */
  decisionLatencyMs?: number;
  reacted: boolean;
  /** Feints the VH reacted to: whether it called the reaction off within REVISE_WITHIN_S of the stop. */
  revisedInTime?: boolean;
}

const isTorso = (r: Role) => r === 'head' || r === 'chest';

interface Episode {
  w: SimAlpha;
  entry: LibraryPunch;
  punch: Punch;
  steps: number;
  reactive: boolean;
}

/** Sim α with the mind, settled, and the library punch thrown from where the hand is. */
function startEpisode(
  mj: Mujoco,
  predictor: Predictor,
  entry: LibraryPunch,
  reactive: boolean,
  manualClock: boolean,
  params: MindParams,
  scene: SceneOptions,
): Episode {
  const w = new SimAlpha(mj, scene);
  const seed = 17 + entry.variation;
  const mindParams = { ...params, predictionEnabled: reactive, spontaneousAttacks: false };
  w.mind = new Mind(mindParams, predictor, seededRandom(seed), manualClock, seed);
  w.run(SETTLE_STEPS);
  const punch = shapedPunch({ ...entry.spec, from: w.bodyPos('avatar', `${entry.hand}_hand`), startS: w.time });
  w.throwPunch(punch);
  const steps = Math.round((punch.durationS + punch.returnS + TAIL_S) / w.timestep);
  return { w, entry, punch, steps, reactive };
}

function endEpisode({ w, entry, punch, reactive }: Episode): LibraryOutcome {
  const fist: Role = `${entry.hand}_hand`;
  const pairs = w.touchedSinceReset.touched().filter((p) => p.avatar === fist);
  const landedPairs = pairs.filter((p) => isTorso(p.vh));
  const events = w.mind?.events() ?? [];
  const reactions = events.filter((e) => e.kind === 'reaction');
  const stopS = punch.startS + punch.durationS;
  const revised = events.some((e) => e.kind === 'revised' && e.why === 'threat over' && e.t <= stopS + REVISE_WITHIN_S);
  const outcome: LibraryOutcome = {
    id: entry.id,
    shape: entry.shape,
    peakSpeedMps: entry.peakSpeedMps,
    reactive,
    landed: landedPairs.length > 0,
    peakLandedN: Math.max(0, ...landedPairs.map((p) => p.peakNormalForceN)),
    peakBlockedN: Math.max(0, ...pairs.filter((p) => !isTorso(p.vh)).map((p) => p.peakNormalForceN)),
    decisionLatencyMs: reactions.length ? w.mind?.lastDecisionLatencyMs : undefined,
    reacted: reactions.length > 0,
    revisedInTime: entry.shape === 'feint' && reactions.length ? revised : undefined,
  };
  w.dispose();
  return outcome;
}

/** One punch of the library under the manual clock (predictions used exactly predictionLatencyS later). */
export function runLibraryEpisode(
  mj: Mujoco,
  predictor: Predictor,
  entry: LibraryPunch,
  reactive: boolean,
  params: MindParams = DEFAULT_MIND_PARAMS,
  scene: SceneOptions = DEFAULT_SCENE,
): LibraryOutcome {
  const e = startEpisode(mj, predictor, entry, reactive, true, params, scene);
  e.w.run(e.steps);
  return endEpisode(e);
}

/**
 * One punch of the library in real time, as in the page: Sim β in a Web Worker, its results used when they
 * arrive, Sim α stepped by the page's own loop (src/app/loop.ts: the wall clock, the lag cap, the hold for a late
 * prediction), with a frame whenever the event loop is free so the worker's messages land.
 */
export async function runLibraryEpisodeLive(
  mj: Mujoco,
  predictor: Predictor,
  entry: LibraryPunch,
  reactive: boolean,
  yieldNow: () => Promise<void>,
): Promise<LibraryOutcome> {
  const e = startEpisode(mj, predictor, entry, reactive, false, DEFAULT_MIND_PARAMS, DEFAULT_SCENE);
  await runLive(e.w, e.steps, yieldNow);
  return endEpisode(e);
}

/**
 * Run Sim α `steps` steps in real time with the page's own stepper (src/game/stepper.ts: the wall clock, the lag cap, the
 * hold for a late prediction), a frame whenever the event loop is free so the worker's messages land.
 */
export async function runLive(w: SimAlpha, steps: number, yieldNow: () => Promise<void>): Promise<{ heldS: number }> {
  const loop = new Stepper({
    world: () => w,
    clock: realTimeClock(() => DEFAULT_SETTINGS),
    failed: (e) => console.error(e.message),
    diverged: (e) => {
      console.error(e.message);
      w.reset();
    },
  });
  const endS = w.time + steps * w.timestep - 1e-9;
  let last = performance.now();
  while (w.time < endS) {
    await yieldNow();
    const now = performance.now();
    loop.advance(now, (now - last) / 1000);
    last = now;
  }
  return { heldS: loop.heldS };
}

const mean = (xs: readonly number[]) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : NaN);
const share = (xs: readonly boolean[]) => (xs.length ? xs.filter(Boolean).length / xs.length : NaN);
const fmt = (x: number, digits = 2) => (Number.isNaN(x) ? '—' : x.toFixed(digits));

/** Tables: landing share per shape × speed with and without reaction (those run); per shape latency, forces, revisions. */
export function landingTables(outcomes: readonly LibraryOutcome[]): string {
  const lines: string[] = [];
  const speeds = LIBRARY_PEAK_SPEEDS_MPS.map((v) => `${v} m/s`);
  const reactions = [true, false].filter((r) => outcomes.some((o) => o.reactive === r));
  lines.push(['shape', 'reaction', ...speeds].join(' | '));
  for (const shape of LIBRARY_SHAPES) {
    for (const reactive of reactions) {
      const cells = LIBRARY_PEAK_SPEEDS_MPS.map((v) => {
        const cell = outcomes.filter((o) => o.shape === shape && o.peakSpeedMps === v && o.reactive === reactive);
        return `${fmt(share(cell.map((o) => o.landed)))} (${cell.length})`;
      });
      lines.push([shape, reactive ? 'yes' : 'no', ...cells].join(' | '));
    }
  }
  lines.push('');
  lines.push(
    'shape | decision latency ms (mean) | peak force blocked N (mean / max) | peak force landed N (mean / max) | feints revised ≤ 50 ms',
  );
  for (const shape of LIBRARY_SHAPES) {
    const mine = outcomes.filter((o) => o.shape === shape && o.reactive);
    const lat = mine.flatMap((o) => (o.decisionLatencyMs === undefined ? [] : [o.decisionLatencyMs]));
    const blocked = mine.filter((o) => !o.landed && o.peakBlockedN > 0).map((o) => o.peakBlockedN);
    const landed = outcomes.filter((o) => o.shape === shape && o.landed).map((o) => o.peakLandedN);
    const feints = mine.flatMap((o) => (o.revisedInTime === undefined ? [] : [o.revisedInTime]));
    lines.push(
      [
        shape,
        fmt(mean(lat), 1),
        `${fmt(mean(blocked), 0)} / ${fmt(blocked.length ? Math.max(...blocked) : NaN, 0)}`,
        `${fmt(mean(landed), 0)} / ${fmt(landed.length ? Math.max(...landed) : NaN, 0)}`,
        shape === 'feint' ? `${fmt(share(feints))} of ${feints.length}` : '',
      ].join(' | '),
    );
  }
  return lines.join('\n');
}

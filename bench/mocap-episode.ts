// Issue 23's motion-capture bench, the part Node and Chromium share: the takes' punches (src/input/bvh-punch.ts)
// thrown at the VH's head or chest in Sim α with the mind, reacting or not, through one of two input paths —
// the mocap source as SimAlpha.input, or the emulated SPIDAR-H's grips posed along the path so the host's
// calibrated grip source drives the hand — under the manual clock or live. Browser-safe: no Node modules here.
import { DEFAULT_SCENE } from '../src/body/mjcf';
import type { Role, Side } from '../src/body/roles';
import { SimAlpha } from '../src/game/sim-alpha';
import {
  BANDAI_RIG,
  findPunches,
  handPath,
  metresPerUnit,
  outwardPeak,
  parseBvh,
  retargetPunch,
  type HandPath,
  type MocapPunch,
} from '../src/input/bvh-punch';
import { MocapSource } from '../src/input/mocap-source';
import { seededRandom } from '../src/math/random';
import { add, norm, scale, sub, type Vec3 } from '../src/math/vec';
import { Mind } from '../src/mind/mind';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import type { Predictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import { SpidarEmulator } from '../src/devices/spidar/emulator/emulator';
import { SpidarHost } from '../src/devices/spidar/host';
import { DEFAULT_SETTINGS, spidarSettingsOf } from '../src/settings/settings';
import { runLive } from './landing-bench';

/** The takes of /work/shared/mocap (README there): 5 left-hand punches, then 5 right-hand ones. */
export const MOCAP_TAKES = ['bandai-punch_normal_001.bvh', 'bandai-punch_normal_002.bvh'] as const;
export const TARGET_PARTS = ['head', 'chest'] as const;
export type TargetPart = (typeof TARGET_PARTS)[number];
export type InputPath = 'direct' | 'spidar';

/** The fist aims this far inside the VH's head or chest (past where it first touches), m. */
export const TARGET_DEPTH_M = 0.03;
/** Sim α settles this long before a punch (the SPIDAR-H connects and is calibrated meanwhile), steps. */
const SETTLE_STEPS = 300;
/** After the punch is back at the guard, the episode runs on this long, s. */
const TAIL_S = 0.1;
/** The host's calibration, started once the device is armed, must be done by the end of the settling. */
const ARM_WITHIN_STEPS = 100;

export interface TakeText {
  name: string;
  text: string;
}

/** One punch of a take, as found in it. */
export interface TakePunch {
  take: string;
  /** 1-based, in the take's order. */
  index: number;
  punch: MocapPunch;
  path: HandPath;
}

export interface MocapOutcome {
  take: string;
  index: number;
  hand: Side;
  part: TargetPart;
  path: InputPath;
  clock: 'manual' | 'live';
  reactive: boolean;
  /** The retargeted punch: its outward peak speed, m/s, and when, s after its start; its arrival, s. */
  peakSpeedMps: number;
  peakAtS: number;
  arriveS: number;
  /** The fist touched the VH's head or chest; which first, and when, s after the punch's start. */
  landed: boolean;
  landedOn?: Role;
  contactS?: number;
  /** Any body pair touched (arms too: a block). */
  touchedArm: boolean;
  /** The mind's first prediction and first reaction, s after the punch's start, and what it did. */
  predictionS?: number;
  reactionS?: number;
  reaction?: string;
}

/** Every punch of the takes, the paths scaled by the avatar's shoulder height in this Sim α. */
export function takePunches(takes: readonly TakeText[], w: SimAlpha): TakePunch[] {
  const sim = w.sim;
  const shoulderZ = (side: Side) => sim.origin(sim.bodyId('avatar', `${side}_upper_arm`), new Float64Array(3))[2];
  const shoulderHeightM = (shoulderZ('left') + shoulderZ('right')) / 2;
  return takes.flatMap(({ name, text }) => {
    const m = parseBvh(text);
    const k = metresPerUnit(m, BANDAI_RIG, shoulderHeightM);
    const paths = { left: handPath(m, BANDAI_RIG, 'left', k), right: handPath(m, BANDAI_RIG, 'right', k) };
    return findPunches([paths.left, paths.right]).map((punch, i) => ({
      take: name,
      index: i + 1,
      punch,
      path: paths[punch.hand],
    }));
  });
}

/** The fist's aim: TARGET_DEPTH_M inside where it would first touch the part, on the line from the guard hand. */
export function targetPoint(w: SimAlpha, from: Vec3, part: TargetPart): Vec3 {
  const centre = w.bodyPos('vh', part);
  const towardHand = sub(from, centre);
  return add(centre, scale(towardHand, (w.vhTargets[part].reachM - TARGET_DEPTH_M) / norm(towardHand)));
}

/** How Sim α is stepped through an episode: one step at a time (and the SPIDAR-H in lockstep), or live. */
interface Driver {
  /** Steps until Sim α reaches endS (manual: in lockstep with the device, if any; live: at real time). */
  runTo(endS: number): Promise<void>;
  dispose(): void;
}

function directDriver(w: SimAlpha, source: MocapSource, clock: 'manual' | 'live', yieldNow: () => Promise<void>) {
  w.input = source;
  const driver: Driver = {
    async runTo(endS) {
      if (clock === 'live') await runLive(w, Math.round((endS - w.time) / w.timestep), yieldNow);
      else while (w.time < endS - 1e-9) w.tick();
    },
    dispose: () => undefined,
  };
  return driver;
}

/**
 * The emulated SPIDAR-H on the manual clock, as the page runs it (app/spidar-wiring.ts): the host's clock is the
 * simulated time, the device ticks after each step. Before each step both grips are posed where the mocap path
 * (or the guard) puts the hand, through the calibration's inverse; Sim α reads the hand from the grips' STATE.
 */
async function spidarDriver(w: SimAlpha, source: MocapSource, module: WebAssembly.Module): Promise<Driver> {
  const emu = await SpidarEmulator.create(module, { clock: 'manual', seed: 3 });
  let nowMs = 0;
  const problems: string[] = [];
  const host = new SpidarHost({
    serial: emu.serial,
    module: () => Promise.resolve(module),
    clock: () => nowMs,
    settings: () => spidarSettingsOf(DEFAULT_SETTINGS),
    storage: undefined,
    guardHands: () => w.guardHands.avatar,
    notify: (text, level) => {
      if (level === 'error') problems.push(text.en);
    },
    live: () => undefined,
    changed: () => undefined,
  });
  w.input = host.source;
  const step = async () => {
    for (const side of ['left', 'right'] as const) {
      const target = source.handTarget(side, w.time)?.pos ?? w.guardHands.avatar[side];
      const grip = host.worldToGrip(side, target);
      if (grip) emu.moveGrip(side, grip);
    }
    w.tick();
    const dtMs = w.timestep * 1000;
    nowMs += dtMs;
    host.afterStep(dtMs, w.contacts);
    await emu.advance(dtMs);
  };
  host.start();
  await host.requestConnect();
  for (let i = 0; i < ARM_WITHIN_STEPS && host.status().link !== 'armed'; i++) await step();
  if (host.status().link !== 'armed') throw new Error(`the emulated SPIDAR-H did not arm: ${problems.join('; ')}`);
  // The guided calibration: grips held at home, as a user would hold them at their guard.
  let calibrated = false;
  void host.calibrate().then(() => (calibrated = true));
  return {
    async runTo(endS) {
      while (w.time < endS - 1e-9) await step();
      if (!calibrated) throw new Error(`the emulated SPIDAR-H was not calibrated: ${problems.join('; ')}`);
    },
    dispose: () => void host.disconnect(),
  };
}

export interface EpisodeOptions {
  path: InputPath;
  clock: 'manual' | 'live';
  reactive: boolean;
  part: TargetPart;
  /** The SPIDAR-H core, for the SPIDAR-H path. */
  spidarModule?: WebAssembly.Module;
  /** Live: lets the event loop run (the Sim β workers' messages). */
  yieldNow?: () => Promise<void>;
}

/** One punch of a take at a part of the VH, seeded by its place in the takes. */
export async function runMocapEpisode(
  mj: Mujoco,
  predictor: Predictor,
  tp: TakePunch,
  o: EpisodeOptions,
): Promise<MocapOutcome> {
  const w = new SimAlpha(mj, DEFAULT_SCENE);
  const seed = 23 + tp.index + (tp.punch.hand === 'right' ? 10 : 0);
  const params = { ...DEFAULT_MIND_PARAMS, predictionEnabled: o.reactive, spontaneousAttacks: false };
  w.mind = new Mind(params, predictor, seededRandom(seed), o.clock === 'manual', seed);
  const source = new MocapSource();
  const yieldNow = o.yieldNow ?? (() => Promise.resolve());
  let driver: Driver;
  if (o.path === 'spidar') {
    if (!o.spidarModule) throw new Error('the SPIDAR-H path needs the core module');
    if (o.clock === 'live') throw new Error('the SPIDAR-H path runs under the manual clock only');
    driver = await spidarDriver(w, source, o.spidarModule);
  } else driver = directDriver(w, source, o.clock, yieldNow);
  await driver.runTo(SETTLE_STEPS * w.timestep);
  const from = w.guardHands.avatar[tp.punch.hand];
  const r = retargetPunch(tp.path, tp.punch, from, targetPoint(w, from, o.part));
  const startS = w.time;
  source.throwPunch(r, startS);
  await driver.runTo(startS + r.durationS + TAIL_S);
  const fist: Role = `${tp.punch.hand}_hand`;
  const pairs = w.touchedSinceReset.touched().filter((p) => p.avatar === fist && p.firstContactS >= startS);
  const landedPair = pairs.find((p) => p.vh === 'head' || p.vh === 'chest');
  const events = w.mind.events().filter((e) => e.t >= startS);
  const prediction = events.find((e) => e.kind === 'prediction');
  const reaction = events.find((e) => e.kind === 'reaction');
  const peak = outwardPeak(r);
  driver.dispose();
  w.dispose();
  return {
    take: tp.take,
    index: tp.index,
    hand: tp.punch.hand,
    part: o.part,
    path: o.path,
    clock: o.clock,
    reactive: o.reactive,
    peakSpeedMps: peak.speedMps,
    peakAtS: peak.atS,
    arriveS: r.arriveS,
    landed: landedPair !== undefined,
    landedOn: landedPair?.vh,
    contactS: landedPair && landedPair.firstContactS - startS,
    touchedArm: pairs.some((p) => p.vh !== 'head' && p.vh !== 'chest'),
    predictionS: prediction && prediction.t - startS,
    reactionS: reaction && reaction.t - startS,
    reaction: reaction?.kind === 'reaction' ? reaction.reaction : undefined,
  };
}

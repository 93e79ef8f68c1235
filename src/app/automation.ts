// window.rvh: the automation API used by the e2e tests and the evaluation tools (docs/automation.md).
import type { Vec3 } from '../math/vec';
import type { TouchedPair } from '../physics/contact-log';
import type { SpidarApi } from '../devices/spidar/api';
import type { Settings } from '../settings/settings';
import type { SimAlphaSnapshot } from '../game/sim-alpha';
import type { PunchRequest } from '../input/punch';
import type { MindEvent } from '../mind/events';
import { fill } from '../i18n/catalog';
import { APP_TEXT, refusal } from './app-text';
import { checkPunch } from './punch-check';
import type { Score } from '../game/score';

/** rvh.punch: a straight punch, or a shaped one (hook, uppercut, feint, retarget); peak speed from the setting. */
export type RvhPunch = Omit<PunchRequest, 'peakSpeedMps'> & { peakSpeedMps?: number };

/** The most steps one rvh.step call takes (100 s of Sim α at Δt0 = 1 ms); call it again for more. */
export const MAX_STEPS_PER_CALL = 100_000;

export interface RvhApi {
  /** Resolves when the engine and the model are loaded and the first frame is drawn; rejects on failure. */
  ready: Promise<void>;
  readonly seed: number;
  readonly manualClock: boolean;
  /** Advance Sim α n steps (awaiting due predictions under the manual clock); the VH–avatar body pairs that touched meanwhile. */
  step(n: number): Promise<TouchedPair[]>;
  /** The VH–avatar body pairs that touched since the last reset, whatever the clock (a live session's hits). */
  touched(): TouchedPair[];
  /** The round's score (punches landed on the VH, the VH's landed on you, blocked, dodged) and the feedback fired. */
  score(): Score;
  /** The mind's log: predictions, their results, decisions (pattern, importance, times, bodies, states), attacks. */
  events(): MindEvent[];
  state(): SimAlphaSnapshot;
  /** Draw the view at the next frame; resolves once drawn (under the manual clock steps alone are drawn at most every 100 ms). */
  draw(): Promise<void>;
  reset(): void;
  punch(p: RvhPunch): { arriveS: number };
  /** Read any key; write a key (validated; the model regenerates for scene keys). Assign an object to patch several. */
  settings: Settings;
  /** CSS pixel position of a MuJoCo world point in the current view. */
  screenPoint(p: Vec3): { x: number; y: number };
  /** Sim β fidelity: the worker's prediction of `steps` steps under Sim α's own controls vs Sim α itself. */
  compareSimBeta(steps: number): Promise<{ steps: number; maxDifferenceM: number; betaTimestepS: number }>;
  /** The SPIDAR-H link and, with device=emulated, the emulated device (docs/automation.md). */
  readonly spidar: SpidarApi;
  /** Replay the last exchange (the L key): start it (the frames it has), hold and draw frame i, stop. */
  readonly replay: RvhReplay;
  /** The clock's figures since the page loaded (the live bench reads them). */
  clock(): RvhClock;
}

export interface RvhClock {
  /** Sim α time stepped, s (across resets), and its recent rate against the wall clock. */
  ranS: number;
  realTimeFactor: number;
  /** Wall time Sim α held for late predictions, s, over this many holds; wall time dropped, s. */
  heldS: number;
  holds: number;
  droppedS: number;
  /** Sim β workers found dead and replaced; times the fallen VH was stood up. */
  workerRestarts: number;
  falls: number;
  /** Each first reaction's latency from the attack's onset, wall time, ms (the last 1000). */
  decisionLatenciesMs: number[];
}

export interface RvhReplay {
  start(): number;
  stop(): void;
  show(i: number): { t: number; bodies: Record<'vh' | 'avatar', Record<string, Vec3>>; drawnErrorM: number };
}

export interface AutomationHost {
  seed: number;
  manualClock: boolean;
  step(n: number): Promise<TouchedPair[]>;
  touched(): TouchedPair[];
  score(): Score;
  events(): MindEvent[];
  state(): SimAlphaSnapshot;
  draw(): Promise<void>;
  reset(): void;
  punch(p: RvhPunch): { arriveS: number };
  getSettings(): Settings;
  applySettings(patch: Partial<Settings>): void;
  screenPoint(p: Vec3): { x: number; y: number };
  compareSimBeta(steps: number): Promise<{ steps: number; maxDifferenceM: number; betaTimestepS: number }>;
  spidar(): SpidarApi;
  replay: RvhReplay;
  clock(): RvhClock;
}

export function installAutomation(host: AutomationHost, ready: Promise<void>): RvhApi {
  const settingsProxy = new Proxy({} as Settings, {
    get: (_t, key) => host.getSettings()[key as keyof Settings],
    set: (_t, key, value) => {
      const patch: Record<string, unknown> = { [String(key)]: value as unknown };
      host.applySettings(patch);
      return true;
    },
    ownKeys: () => Reflect.ownKeys(host.getSettings()),
    getOwnPropertyDescriptor: (_t, key) => ({
      enumerable: true,
      configurable: true,
      value: host.getSettings()[key as keyof Settings],
    }),
  });
  const api: RvhApi = {
    ready,
    seed: host.seed,
    manualClock: host.manualClock,
    step: (n) => {
      if (!Number.isInteger(n) || n < 0 || n > MAX_STEPS_PER_CALL)
        return Promise.reject(refusal(fill(APP_TEXT.stepCount, { max: MAX_STEPS_PER_CALL, got: String(n) })));
      return host.step(n);
    },
    touched: () => host.touched(),
    score: () => host.score(),
    events: () => host.events(),
    state: () => host.state(),
    draw: () => host.draw(),
    reset: () => host.reset(),
    punch: (p) => {
      checkPunch(p);
      return host.punch(p);
    },
    get settings() {
      return settingsProxy;
    },
    set settings(patch: Settings) {
      host.applySettings({ ...patch });
    },
    screenPoint: (p) => host.screenPoint(p),
    compareSimBeta: (steps) => host.compareSimBeta(steps),
    get spidar() {
      return host.spidar();
    },
    replay: host.replay,
    clock: () => host.clock(),
  };
  (window as unknown as { rvh: RvhApi }).rvh = api;
  return api;
}

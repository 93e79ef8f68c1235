// "Replay the last exchange": Sim α's recent past, kept as drawn frames (every geom's world pose, the bodies'
// positions and the prediction overlay of the moment) and played back through the view from any camera. Nothing
// is re-simulated, so a replay shows exactly what happened and what the VH predicted while it happened.
import { HUMANS, type HumanId } from '../body/roles';
import { defineCatalog } from '../i18n/catalog';
import type { Vec3 } from '../math/vec';
import type { SimAlpha } from '../game/sim-alpha';
import { FRAME_S } from '../game/stepper';
import { vhGaze } from '../render/vh-gaze';

/** How much of Sim α's past is kept, s. */
export const REPLAY_KEEP_S = 6;
/** An exchange starts this long before the first prediction of the last threat, and lasts at least the first and
 * at most the second of these, s. */
export const EXCHANGE_LEAD_S = 0.5;
export const EXCHANGE_MIN_S = 1.5;
export const EXCHANGE_MAX_S = 2.5;
/** Predictions this close together answer one threat (while a threat lasts they are renewed back to back), s. */
export const EXCHANGE_GAP_S = 0.4;

export const REPLAY_TEXT = defineCatalog('replay', {
  nothing: {
    en: 'Nothing to replay yet: the last exchange is recorded as it happens.',
    ja: 'まだ再生できるものがありません。直前のやり取りは起きたときに記録されます。',
  },
});

export interface ReplayFrame {
  /** Sim α time, s. */
  t: number;
  /** Every geom's world position (3 per geom) and rotation matrix (9 per geom). */
  xpos: Float64Array;
  xmat: Float64Array;
  /** Each body's position (centre of mass), as rvh.state() gives it. */
  bodies: Record<HumanId, Record<string, Vec3>>;
  /** The overlay: the predicted hand paths (the fan) and the predicted first contact, if any. */
  paths: Vec3[][];
  contact?: Vec3;
  /** Where the VH looked. */
  gaze: Vec3;
}

/** Sim α's frames, one every FRAME_S of its time (on the steps whose index is a multiple of the frame's steps). */
export class ReplayRecorder {
  private frames: ReplayFrame[] = [];

  /** After each Sim α step. */
  sample(alpha: SimAlpha): void {
    const dt = alpha.timestep;
    const every = Math.max(1, Math.round(FRAME_S / dt));
    if (Math.round(alpha.time / dt) % every !== 0) return;
    const { xpos, xmat } = alpha.sim.geomPoses();
    const state = alpha.snapshot();
    const snap = state.mind;
    const bodies = { vh: {}, avatar: {} } as ReplayFrame['bodies'];
    for (const h of HUMANS) for (const [role, b] of Object.entries(state[h])) bodies[h][role] = b.pos;
    const frame: ReplayFrame = {
      t: alpha.time,
      xpos: Float64Array.from(xpos),
      xmat: Float64Array.from(xmat),
      bodies,
      paths: snap ? (snap.fan.length ? snap.fan : [snap.handPath]) : [],
      contact: snap?.decision?.pos,
      gaze: vhGaze(alpha),
    };
    // A reset takes time back to 0: what was kept belongs to another run.
    if (this.frames.length && frame.t <= this.frames[this.frames.length - 1].t) this.frames = [];
    this.frames.push(frame);
    const keepFrom = frame.t - REPLAY_KEEP_S;
    while (this.frames.length && this.frames[0].t < keepFrom) this.frames.shift();
  }

  clear(): void {
    this.frames = [];
  }

  /**
   * The last exchange: from EXCHANGE_LEAD_S before the first prediction of the last threat (its predictions follow
   * one another less than EXCHANGE_GAP_S apart), for at least EXCHANGE_MIN_S (earlier, if what follows is shorter)
   * and at most EXCHANGE_MAX_S; without a prediction in what is kept, the last EXCHANGE_MAX_S.
   */
  lastExchange(predictionStartsS: readonly number[]): ReplayFrame[] {
    if (!this.frames.length) return [];
    const fromS = exchangeStartS(predictionStartsS, this.frames[0].t, this.frames[this.frames.length - 1].t);
    return this.frames.filter((f) => f.t >= fromS - 1e-9 && f.t <= fromS + EXCHANGE_MAX_S + 1e-9);
  }
}

/** Where the last exchange starts (ReplayRecorder.lastExchange), given the frames kept from firstS to lastS, s. */
export function exchangeStartS(predictionStartsS: readonly number[], firstS: number, lastS: number): number {
  const starts = predictionStartsS.filter((t) => t >= firstS && t <= lastS);
  let i = starts.length - 1;
  while (i > 0 && starts[i] - starts[i - 1] < EXCHANGE_GAP_S) i--;
  const threatS = i >= 0 ? starts[i] - EXCHANGE_LEAD_S : lastS - EXCHANGE_MAX_S;
  return Math.min(threatS, lastS - EXCHANGE_MIN_S);
}

/** A replay being played: which frame shows at a given wall time (slowed by the time scale). */
export class ReplayPlayer {
  private startMs: number | undefined;
  index = 0;

  constructor(readonly frames: readonly ReplayFrame[]) {}

  private held = false;

  /** Stop at frame i (clamped), and keep showing it. */
  hold(i: number): ReplayFrame {
    this.index = Math.max(0, Math.min(this.frames.length - 1, Math.floor(i)));
    this.held = true;
    return this.frames[this.index];
  }

  /** The frame to draw at nowMs; undefined when the replay is over. */
  frameAt(nowMs: number, timeScale: number): ReplayFrame | undefined {
    if (this.held) return this.frames[this.index];
    this.startMs ??= nowMs;
    const t0 = this.frames[0]?.t ?? 0;
    const simS = ((nowMs - this.startMs) / 1000) * timeScale;
    while (this.index + 1 < this.frames.length && this.frames[this.index + 1].t - t0 <= simS) this.index++;
    if (this.index + 1 >= this.frames.length && this.frames.length && simS > this.frames[this.index].t - t0 + FRAME_S)
      return undefined;
    return this.frames[this.index];
  }
}

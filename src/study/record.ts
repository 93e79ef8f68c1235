// Clips for the legibility study (paper 4.3): real Sim α runs, seeded, under the manual clock, through the same
// code as the app (SimAlpha, its Mind, Sim β), stored as pose trajectories of the VH: its bodies (for the automated
// observer) and its geoms' poses (for an exact replay in three.js). Nothing is re-simulated at replay.
import { vhGaze } from '../render/vh-gaze';
import { SimAlpha } from '../game/sim-alpha';
import { DEFAULT_SCENE, type SceneOptions } from '../body/mjcf';
import { humanRoles, type Side } from '../body/roles';
import { seededRandom } from '../math/random';
import type { Vec3 } from '../math/vec';
import { Mind } from '../mind/mind';
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import type { Predictor } from '../mind/predictor';
import type { Punch } from '../input/punch';
import type { Mujoco } from '../physics/load-mujoco';
import { DEFAULT_SETTINGS } from '../settings/settings';
import type { Clip } from './clip';
import type { Condition } from './design';
import { regionPart, regionSide, type Attack } from './regions';

/** A frame every 1/60 s, as a display shows it. */
export const CLIP_FRAME_S = 1 / 60;
/** A clip starts this long before the punch and ends this long after the fist is due, s. */
export const CLIP_LEAD_S = 0.3;
export const CLIP_TAIL_S = 0.4;
/** Both humans settle into guard for this long before a clip starts, s. */
const SETTLE_S = 0.3;
/** The aimed point is jittered by up to this much per axis, so repeated attacks differ, m. */
const AIM_JITTER_M = 0.01;

/** The point of a region a punch aims at: 5 cm in front of the head or chest, to the region's side. */
export function regionPoint(w: SimAlpha, part: 'head' | 'chest', side: Side, jitter: () => number = () => 0): Vec3 {
  const c = w.bodyPos('vh', part);
  const dy = (side === 'left' ? 1 : -1) * (part === 'head' ? 0.04 : 0.06);
  return [c[0] + 0.05 + jitter(), c[1] + dy + jitter(), c[2] + (part === 'head' ? 0 : -0.03) + jitter()];
}

/** The study's mind (manual clock, no spontaneous attacks), seeded; predicting only with reaction. */
export function studyMind(predictor: Predictor, seed: number, reaction: boolean): Mind {
  const params = { ...DEFAULT_MIND_PARAMS, predictionEnabled: reaction, spontaneousAttacks: false };
  return new Mind(params, predictor, seededRandom(seed), true, seed);
}

/** One of the study's attacks thrown now: at its region's point, jittered by `random`, at the click-punch speed. */
export function throwAttack(w: SimAlpha, attack: Attack, random: () => number): Punch {
  const jitter = () => (2 * random() - 1) * AIM_JITTER_M;
  const target = regionPoint(w, regionPart(attack.region), regionSide(attack.region), jitter);
  return w.punch({ hand: attack.arm, target, peakSpeedMps: DEFAULT_SETTINGS.punchPeakSpeedMps });
}

export interface ClipSpec {
  id: string;
  attack: Attack;
  condition: Condition;
  seed: number;
}

/** A clip with its geoms' world poses per frame (ids into the model's geoms: the VH's only). */
export interface RecordedClip extends Clip {
  geomIds: number[];
  /** Every frame's geom poses, and where the VH looked (clips recorded before gaze was kept have none). */
  geomFrames: { xpos: number[]; xmat: number[]; gaze?: Vec3 }[];
}

export function recordClip(mj: Mujoco, predictor: Predictor, spec: ClipSpec, scene: SceneOptions = DEFAULT_SCENE) {
  const w = new SimAlpha(mj, scene);
  try {
    w.mind = studyMind(predictor, spec.seed, spec.condition === 'reaction');
    const dt = w.timestep;
    const framesEvery = Math.max(1, Math.round(CLIP_FRAME_S / dt));
    const roles = humanRoles(scene.upperBody);
    const geomIds = w.sim.geoms().flatMap((g, i) => (g.body?.human === 'vh' ? [i] : []));
    const clip: RecordedClip = {
      id: spec.id,
      attack: spec.attack,
      condition: spec.condition,
      seed: spec.seed,
      dtS: framesEvery * dt,
      punchStartS: 0,
      contactDueS: 0,
      frames: [],
      geomIds,
      geomFrames: [],
    };
    const capture = () => {
      const bodies: Clip['frames'][number]['bodies'] = {};
      for (const role of roles) bodies[role] = { pos: w.bodyPos('vh', role), quat: w.world.bodyQuat('vh', role) };
      clip.frames.push({ t: w.time, bodies });
      const { xpos, xmat } = w.sim.geomPoses();
      clip.geomFrames.push({
        xpos: geomIds.flatMap((g) => Array.from(xpos.subarray(3 * g, 3 * g + 3))),
        xmat: geomIds.flatMap((g) => Array.from(xmat.subarray(9 * g, 9 * g + 9))),
        gaze: vhGaze(w),
      });
    };
    const runRecording = (seconds: number) => {
      const steps = Math.round(seconds / dt);
      for (let i = 0; i < steps; i++) {
        if (i % framesEvery === 0) capture();
        w.run(1);
      }
    };
    w.run(Math.round(SETTLE_S / dt));
    runRecording(CLIP_LEAD_S);
    const punch = throwAttack(w, spec.attack, seededRandom(spec.seed));
    clip.punchStartS = punch.startS;
    clip.contactDueS = punch.startS + punch.durationS;
    runRecording(punch.durationS + CLIP_TAIL_S);
    capture();
    const touches = w.touchedSinceReset.touched().filter((pair) => pair.firstContactS >= punch.startS);
    if (touches.length) clip.firstContactS = touches[0].firstContactS;
    return clip;
  } finally {
    w.dispose();
  }
}

// Issue 12's bench: the VH on its motors (vhControl = torque) against the pelvis hold, full bodies, side by side:
// Sim α step time, Sim β speed, the punch library's landing shares with reaction (manual clock), the study's 8
// attacks (landed, fell, the impulse the VH took, how far it turned), and the largest push to the chest recovered.
// Figures are printed, never asserted.
import { SimAlpha } from '../src/app/sim-alpha';
import { DEFAULT_SCENE, type SceneOptions, type VhControl } from '../src/body/mjcf';
import { rollPitchYaw, wrapAngle, type Vec3 } from '../src/math/vec';
import { seededRandom } from '../src/math/random';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import { LocalPredictor } from '../src/mind/predictor';
import { ContactLog } from '../src/physics/contact-log';
import type { Mujoco } from '../src/physics/load-mujoco';
import { DivergenceError } from '../src/physics/sim';
import { studyMind, throwAttack } from '../src/study/record';
import { ATTACKS, attackKey } from '../src/study/regions';
import { FALL_SHARE, pushChest, recovered, recoveredByStepping } from '../src/world/push-trial';

/** The full-body default scene with the VH under one control. */
export const sceneOf = (vhControl: VhControl): SceneOptions => ({ ...DEFAULT_SCENE, vhControl });

export interface AttackFigure {
  attack: string;
  landed: boolean;
  fell: boolean;
  /** Lowest waist height over the standing height, after the punch. */
  lowestShare: number;
  /**
   * The impulse the avatar's contacts gave the VH over the 2.5 s, N·s: to set against the largest push recovered (a
   * block that holds takes the whole shove of the avatar's hand).
   */
  impulseNs: Vec3;
  /** The most the VH's pelvis turned from the heading it stood with (about the vertical), degrees. */
  turnedDeg: number;
}

/** Settled like a study clip (0.6 s), the attack thrown as the study throws it, then 2.5 s watched. */
export async function benchAttacks(mj: Mujoco, scene: SceneOptions, seed = 17): Promise<AttackFigure[]> {
  const predictor = new LocalPredictor(mj, { ...scene, timestepS: DEFAULT_MIND_PARAMS.simBetaTimestepS });
  const out: AttackFigure[] = [];
  for (const [i, attack] of ATTACKS.entries()) {
    const w = new SimAlpha(mj, scene);
    w.mind = studyMind(predictor, seed + i, true);
    await w.runAwaitingMind(Math.round(0.6 / w.timestep));
    const z0 = w.bodyPos('vh', 'waist')[2];
    throwAttack(w, attack, seededRandom(seed + i));
    const log = new ContactLog();
    let lowest = z0;
    const impulseNs: Vec3 = [0, 0, 0];
    const waist = w.sim.bodyId('vh', 'waist');
    const q = new Float64Array(4);
    const heading0 = rollPitchYaw(w.sim.quat(waist, q))[2];
    let turnedRad = 0;
    for (let s = 0; s < Math.round(2.5 / w.timestep); s++) {
      await w.runAwaitingMind(1, log);
      lowest = Math.min(lowest, w.bodyPos('vh', 'waist')[2]);
      for (const c of w.contacts) for (let k = 0; k < 3; k++) impulseNs[k] -= c.forceOnAvatarN[k] * w.timestep;
      const turn = rollPitchYaw(w.sim.quat(waist, q))[2] - heading0;
      turnedRad = Math.max(turnedRad, Math.abs(wrapAngle(turn)));
    }
    const fist = `${attack.arm}_hand`;
    const landed = log.touched().some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === fist);
    out.push({
      attack: attackKey(attack),
      landed,
      fell: lowest < FALL_SHARE * z0,
      lowestShare: lowest / z0,
      impulseNs,
      turnedDeg: (turnedRad * 180) / Math.PI,
    });
    w.dispose();
  }
  predictor.dispose();
  return out;
}

/**
 * Whether the VH recovers from the push (world/push-trial.ts): back where it stood, or at rest where its steps took
 * it, watched 6 s; a diverged simulation did not.
 */
export function recoversPush(mj: Mujoco, scene: SceneOptions, dir: Vec3, impulseNs: number): boolean {
  try {
    const o = pushChest(mj, scene, dir, impulseNs, 6);
    return recovered(o) || recoveredByStepping(o);
  } catch (e) {
    if (e instanceof DivergenceError) return false;
    throw e;
  }
}

export const PUSH_DIRECTIONS: Record<string, Vec3> = {
  'forwards (+x)': [1, 0, 0],
  'sideways (+y)': [0, 1, 0],
  'backwards (−x)': [-1, 0, 0],
  'backwards and sideways': [-Math.SQRT1_2, Math.SQRT1_2, 0],
};

/** The largest impulse recovered, bisected to `toleranceNs` below `capNs`; `atCap` when the cap itself is. */
export function largestRecovered(
  mj: Mujoco,
  scene: SceneOptions,
  dir: Vec3,
  capNs = 100,
  toleranceNs = 0.5,
): { impulseNs: number; atCap: boolean } {
  if (recoversPush(mj, scene, dir, capNs)) return { impulseNs: capNs, atCap: true };
  let [lo, hi] = [0, capNs];
  while (hi - lo > toleranceNs) {
    const mid = (lo + hi) / 2;
    if (recoversPush(mj, scene, dir, mid)) lo = mid;
    else hi = mid;
  }
  return { impulseNs: lo, atCap: false };
}

// Issue 12's bench: the VH on its motors (vhControl = torque) against the pelvis hold, full bodies, side by side:
// Sim α step time, Sim β speed, the punch library's landing shares with reaction (manual clock), the study's 8
// attacks (src/study/attack-trial.ts: landed, fell, the impulse the VH took, how far it turned), and the largest push to the chest recovered.
// Figures are printed, never asserted.
import { DEFAULT_SCENE, type SceneOptions, type VhControl } from '../src/body/mjcf';
import type { Vec3 } from '../src/math/vec';
import type { Mujoco } from '../src/physics/load-mujoco';
import { DivergenceError } from '../src/physics/sim';
import { pushChest, recovered, recoveredByStepping } from '../src/world/push-trial';

/** The full-body default scene with the VH under one control. */
export const sceneOf = (vhControl: VhControl): SceneOptions => ({ ...DEFAULT_SCENE, vhControl });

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

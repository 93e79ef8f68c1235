// Every controller gain in one place, with units, for the reference human (1.70 m, 65 kg).
// Gains scale with the human's mass and size (see scaleFor) so a heavier or taller model behaves alike.
import type { JointName } from '../body/params';

export const REFERENCE_HEIGHT_M = 1.7;
export const REFERENCE_WEIGHT_KG = 65;

/** Joint-space posture hold (MuJoCo position actuators): stiffness per joint, N·m/rad. */
export const POSTURE_STIFFNESS_NM_PER_RAD: Record<JointName, number> = {
  waist: 400,
  neck: 40,
  shoulder: 40,
  elbow: 20,
  wrist: 4,
  hip: 600,
  knee: 600,
  ankle: 200,
  toe: 20,
};
/** Posture damping = ratio × stiffness, s (implicit in MuJoCo, so stable at any step). */
export const POSTURE_DAMPING_RATIO_S = 0.08;

export interface TaskGains {
  /** Position spring, N/m. */
  kp: number;
  /** Velocity damper, N·s/m. */
  kd: number;
  /** Orientation spring, N·m/rad. */
  kr: number;
  /** Angular damper, N·m·s/rad. */
  kw: number;
  /** Control force cap, N (original implementation: a reach gives up above 350 N). */
  maxForceN: number;
}

/** Pelvis hold: small gains give the waist some freedom (paper 3.1). */
export const PELVIS_HOLD: TaskGains = { kp: 3000, kd: 300, kr: 600, kw: 40, maxForceN: 1500 };

/** Head reaching (the dodge, paper 3.6): about 30 rad/s for the 4.5 kg head. */
export const HEAD_REACH: TaskGains = { kp: 4000, kd: 180, kr: 0, kw: 0, maxForceN: 600 };

/** Chest reaching (the dodge): about 27 rad/s for the 20 kg chest against the pelvis hold. */
export const CHEST_REACH: TaskGains = { kp: 15000, kd: 700, kr: 0, kw: 0, maxForceN: 2000 };

/** Hand tracking / reaching (paper 3.1, 3.7). */
export const HAND_TRACK: TaskGains = { kp: 4000, kd: 120, kr: 0, kw: 0, maxForceN: 350 };

/** Factors to scale the reference gains to a human of another size. */
export function scaleFor(heightM: number, weightKg: number): { force: number; torque: number } {
  const m = weightKg / REFERENCE_WEIGHT_KG;
  const l = heightM / REFERENCE_HEIGHT_M;
  return { force: m, torque: m * l * l };
}

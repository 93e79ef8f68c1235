// The body's own posture stiffness and how a human's size scales it: the model's position actuators hold
// the guard stance (the 2005 system's joint PD), and every gain is given for the reference human.
import type { JointName } from './params';

/** The reference human of every gain, and the default body (paper 2.3), m and kg. */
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
/**
 * Joints held stiffer by a VH that stands on its own feet (torque control), N·m/rad: the toe carries the weight
 * when the centre of pressure moves to the front of the sole, and at 20 N·m/rad it buckles under a push.
 */
export const STANDING_STIFFNESS_NM_PER_RAD: Partial<Record<JointName, number>> = { toe: 150 };

/** Posture damping = ratio × stiffness, s (implicit in MuJoCo, so stable at any step). */
export const POSTURE_DAMPING_RATIO_S = 0.08;

/** Factors to scale the reference gains (force ∝ mass, torque ∝ mass × length²) to a human of another size. */
export function scaleFor(heightM: number, weightKg: number): { force: number; torque: number } {
  const m = weightKg / REFERENCE_WEIGHT_KG;
  const l = heightM / REFERENCE_HEIGHT_M;
  return { force: m, torque: m * l * l };
}

/**
 * A standing VH's joint PD for one joint (torque control), scaled to its size: stiffness, N·m/rad, and damping,
 * N·m·s/rad. The damping is the motor's own velocity term, which MuJoCo integrates implicitly: written by the
 * controller into the torque it would be explicit, and at Sim β's 4 ms step the light links (toe, wrist, neck) would
 * oscillate and throw the VH over.
 */
export function standingJointGains(
  joint: JointName,
  heightM: number,
  weightKg: number,
): { kpNmPerRad: number; kdNmsPerRad: number } {
  const kp =
    (STANDING_STIFFNESS_NM_PER_RAD[joint] ?? POSTURE_STIFFNESS_NM_PER_RAD[joint]) * scaleFor(heightM, weightKg).torque;
  return { kpNmPerRad: kp, kdNmsPerRad: kp * POSTURE_DAMPING_RATIO_S };
}

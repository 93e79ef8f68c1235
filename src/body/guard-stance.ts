// The boxing guard stance both humans hold (degrees, + as in the parameter table), by joint and dof.
import type { JointName } from './params';

export const GUARD_STANCE_DEG: Record<JointName, Record<string, number>> = {
  waist: { flexion: 4, lateral_bend: 0, rotation: 0 },
  neck: { flexion: -4, lateral_bend: 0, rotation: 0 },
  shoulder: { horizontal_adduction: 15, flexion: 20, internal_rotation: 0 },
  elbow: { flexion: 130, pronation: 0 },
  wrist: { flexion: 0, radial_deviation: 0 },
  hip: { flexion: 0, abduction: 5, internal_rotation: 0 },
  knee: { flexion: 0 },
  ankle: { plantar_flexion: 0, inversion: 5, adduction: 0 },
  toe: { flexion: 0 },
};

/**
 * The stance of a VH that stands on its own feet (torque control): the ankles a little back of under the hips, so
 * that the centre of mass is over the soles, nearer the heels, since punches push it backwards; the knees a little
 * bent, the width the guard's hip abduction gives. Shares of the leg's length (hip to ankle); the leg's angles come
 * of its inverse kinematics (body/leg-ik.ts), the feet flat. Straight legs are singular: the joints' torques then have
 * no say in how the weight is shared between the feet, and the centre of pressure does not go where balance asks
 * (docs/body-strength.md, the stance).
 */
export const BALANCED_STANCE = {
  feetBackShare: 0.11,
  reachShare: 0.95,
};

/**
 * The arms of a VH on its own feet, degrees by `joint/dof` (the rest as GUARD_STANCE_DEG): a little lower and
 * straighter than the guard's 20° and 130°, about where the held VH's joint springs let its arms settle under gravity
 * (15.9° and 124.8° after 0.6 s). Its motors hold their angles exactly, so at the guard's own angles its hands stood
 * 3.6 cm further back than the held VH's, and crosses passed over them (docs/body-strength.md).
 */
export const BALANCED_ARMS_DEG: Readonly<Record<string, number>> = {
  'shoulder/flexion': 16,
  'elbow/flexion': 126,
};

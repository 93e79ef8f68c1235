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
 * The legs' tilt added for a VH that stands on its own feet (torque control): feet about 10 cm back under the
 * pelvis, flat, so that the centre of mass is over the soles (the guard stance's own is behind the heels, held up by
 * the pelvis), nearer the heels, since punches push it backwards. On its box soles (10 ms pushes to the chest,
 * largest recovered, forwards / sideways / backwards): 5° 12 / 19 / 13 N·s, 7° 7.5 / 30 / 20.5, 8° 4.5 / 28 / 24.
 */
export const BALANCED_STANCE_OFFSET_DEG: Partial<Record<JointName, Record<string, number>>> = {
  hip: { flexion: -7 },
  ankle: { plantar_flexion: -7 },
};

// The VH's joint strength: the torque limit of each hinge's motor for the reference human (1.70 m, 65 kg), N·m,
// by joint and dof, one value for both directions. Rounded peak isometric torques of young adult men; the sources
// are in docs/body-strength.md. Scaled to other sizes like every torque (scaleFor: mass × height²).
import type { JointName } from './params';

export const JOINT_STRENGTH_NM: Record<JointName, Record<string, number>> = {
  waist: { flexion: 250, lateral_bend: 150, rotation: 80 },
  neck: { flexion: 40, lateral_bend: 30, rotation: 15 },
  shoulder: { horizontal_adduction: 70, flexion: 70, internal_rotation: 45 },
  elbow: { flexion: 70, pronation: 10 },
  wrist: { flexion: 12, radial_deviation: 10 },
  hip: { flexion: 180, abduction: 120, internal_rotation: 60 },
  knee: { flexion: 200 },
  ankle: { plantar_flexion: 150, inversion: 40, adduction: 20 },
  toe: { flexion: 20 },
};

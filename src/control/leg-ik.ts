// The leg's joint angles that put its ankle at a point below the hip with the pelvis upright and the foot flat:
// closed-form inverse kinematics of the model's leg (body/mjcf.ts): hip flexion about −y, then abduction about ±x
// (outwards positive), knee flexion about +y, ankle plantar flexion about +y and inversion. The stepping VH holds
// its legs with these as the joint PD's targets (the guard stance's fixed angles fit only the feet they stood on).
import { clamp, type Vec3 } from '../math/vec';
import type { Side } from '../body/roles';

export interface LegAngles {
  hipFlexionRad: number;
  hipAbductionRad: number;
  kneeFlexionRad: number;
  anklePlantarFlexionRad: number;
  ankleInversionRad: number;
}

/** The share of the leg’s full length a target is reached with at most. */
const MAX_REACH_SHARE = 1;

/**
 * Angles for the ankle joint at `hipToAnkle` from the hip joint (pelvis frame: x forwards, y left, z up), for
 * thigh and shank lengths in m. Past the leg's reach the ankle goes as far as it can along the same direction.
 */
export function legAngles(hipToAnkle: Vec3, thighM: number, shankM: number, side: Side): LegAngles {
  const [dx, dy, dz] = hipToAnkle;
  const n = Math.hypot(dx, dy, dz);
  const reach = clamp(n, Math.abs(thighM - shankM) + 1e-6, MAX_REACH_SHARE * (thighM + shankM));
  const k = reach / Math.max(n, 1e-9);
  const cosKnee = (reach * reach - thighM * thighM - shankM * shankM) / (2 * thighM * shankM);
  const knee = Math.acos(clamp(cosKnee, -1, 1));
  // The leg in the thigh's frame: thigh straight down, shank bent back by the knee.
  const vx = -shankM * Math.sin(knee);
  const vz = -(thighM + shankM * Math.cos(knee));
  const outwards = side === 'left' ? 1 : -1;
  const abduction = outwards * Math.asin(clamp((k * dy) / -vz, -1, 1));
  const uz = Math.cos(abduction) * vz;
  const flexion = Math.atan2(k * dz, k * dx) - Math.atan2(uz, vx);
  return {
    hipFlexionRad: wrap(flexion),
    hipAbductionRad: abduction,
    kneeFlexionRad: knee,
    // The foot flat again: undo the thigh's and shank's pitch, and the hip's roll.
    anklePlantarFlexionRad: wrap(flexion - knee),
    ankleInversionRad: abduction,
  };
}

function wrap(a: number): number {
  return Math.atan2(Math.sin(a), Math.cos(a));
}

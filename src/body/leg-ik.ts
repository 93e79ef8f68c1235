// The leg's joint angles that put its ankle at a point below the hip: closed-form inverse kinematics of the model's
// leg (body/mjcf.ts): hip flexion about −y, then abduction about ±x (outwards positive), then internal rotation about
// ∓z, knee flexion about +y. The stepping VH holds its legs with these as the joint PD's targets (the guard stance's
// fixed angles fit only the feet they stood on); its ankles keep the foot level on their own (control/torque-legs.ts).
import { clamp, wrapAngle, type Vec3 } from '../math/vec';
import type { Side } from './roles';

export interface LegAngles {
  hipFlexionRad: number;
  hipAbductionRad: number;
  kneeFlexionRad: number;
}

/** The share of the leg’s full length a target is reached with at most. */
const MAX_REACH_SHARE = 1;

/**
 * Angles for the ankle joint at `hipToAnkle` from the hip joint (pelvis frame: x forwards, y left, z up), for
 * thigh and shank lengths in m, with the hip's internal rotation given: it turns the bent knee's plane, and so moves
 * the ankle sideways (a foot kept pointing ahead under a turned pelvis). Past the leg's reach the ankle goes as far
 * as it can along the same direction.
 */
export function legAngles(hipToAnkle: Vec3, thighM: number, shankM: number, side: Side, hipRotationRad = 0): LegAngles {
  const [dx, dy, dz] = hipToAnkle;
  const n = Math.hypot(dx, dy, dz);
  const reach = clamp(n, Math.abs(thighM - shankM) + 1e-6, MAX_REACH_SHARE * (thighM + shankM));
  const k = reach / Math.max(n, 1e-9);
  const cosKnee = (reach * reach - thighM * thighM - shankM * shankM) / (2 * thighM * shankM);
  const knee = Math.acos(clamp(cosKnee, -1, 1));
  // The leg in the thigh's frame: thigh straight down, shank bent back by the knee, turned by the hip's rotation
  // (about −z on the left, +z on the right).
  const outwards = side === 'left' ? 1 : -1;
  const bent = -shankM * Math.sin(knee);
  const turn = -outwards * hipRotationRad;
  const u = [bent * Math.cos(turn), bent * Math.sin(turn), -(thighM + shankM * Math.cos(knee))];
  // Abduction (about +x on the left, −x on the right) brings the ankle to its height sideways...
  const r = Math.hypot(u[1], u[2]);
  const a = -Math.acos(clamp((k * dy) / r, -1, 1)) - Math.atan2(u[2], u[1]);
  const wx = u[0];
  const wz = u[1] * Math.sin(a) + u[2] * Math.cos(a);
  // ... and flexion (about −y) swings it forwards or back.
  const flexion = Math.atan2(k * dz, k * dx) - Math.atan2(wz, wx);
  return { hipFlexionRad: wrapAngle(flexion), hipAbductionRad: wrapAngle(outwards * a), kneeFlexionRad: knee };
}

// When to start predicting (paper 3.3): the user's hand is fast and the VH lies in its direction of travel.
import { dot, norm, sub, type Vec3 } from '../math/vec';

export interface TriggerParams {
  triggerSpeedMps: number;
  triggerAngleRad: number;
  triggerTimeToContactS: number;
}

export interface TriggerResult {
  attacking: boolean;
  speedMps: number;
  /** Index of the aimed-at target, the one with the smallest angle (−1 if none qualifies). */
  target: number;
  angleRad: number;
  timeToContactS: number;
}

/**
 * targets: the VH's centre of mass, chest and head (docs/design-notes.md §4.1). The time to contact is the distance
 * along the line of travel over the speed.
 */
export function attackTrigger(handPos: Vec3, handVel: Vec3, targets: readonly Vec3[], p: TriggerParams): TriggerResult {
  const speed = norm(handVel);
  let best: TriggerResult = { attacking: false, speedMps: speed, target: -1, angleRad: Math.PI, timeToContactS: Infinity };
  if (speed <= p.triggerSpeedMps) return best;
  targets.forEach((t, i) => {
    const to = sub(t, handPos);
    const d = norm(to);
    if (d === 0) return;
    const cos = Math.min(1, Math.max(-1, dot(to, handVel) / (d * speed)));
    const angle = Math.acos(cos);
    const ttc = (d * cos) / speed;
    if (angle < p.triggerAngleRad && ttc < p.triggerTimeToContactS && angle < best.angleRad) {
      best = { attacking: true, speedMps: speed, target: i, angleRad: angle, timeToContactS: ttc };
    }
  });
  return best;
}

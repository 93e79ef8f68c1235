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
  let best: TriggerResult = {
    attacking: false,
    speedMps: speed,
    target: -1,
    angleRad: Math.PI,
    timeToContactS: Infinity,
  };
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

/** A body a hand can hit: its centre, and how near the hand's centre must come to touch it, m. */
export interface ThreatTarget {
  pos: Vec3;
  reachM: number;
}

export interface ApproachParams {
  /** A hand is a threat when its predicted path comes within a target's reach plus this margin, m. */
  threatMarginM: number;
  /** How far ahead the predicted path is searched, s. */
  threatHorizonS: number;
  /** Least speed towards that target, so a hand at rest, or moving away, is no threat, m/s. */
  approachMinSpeedMps: number;
}

/** Where the approach search samples the predicted path, s. */
const APPROACH_SAMPLE_S = 0.005;

/**
 * The approach trigger (ours, beside the paper's speed trigger): the hand's predicted path (`path`, absolute
 * time → position) comes within a target's reach plus threatMarginM within the horizon while the hand closes in.
 * A slow punch is seen as well as a fast one; a hand moving away or passing by out of reach is not.
 */
export function approachTrigger(
  path: (t: number) => Vec3,
  nowS: number,
  handPos: Vec3,
  handVel: Vec3,
  targets: readonly ThreatTarget[],
  p: ApproachParams,
): TriggerResult {
  const speed = norm(handVel);
  const none: TriggerResult = {
    attacking: false,
    speedMps: speed,
    target: -1,
    angleRad: Math.PI,
    timeToContactS: Infinity,
  };
  const closing = targets.map((t) => {
    const to = sub(t.pos, handPos);
    const d = norm(to);
    return d > 0 ? dot(to, handVel) / d : 0;
  });
  for (let dt = 0; dt <= p.threatHorizonS + 1e-9; dt += APPROACH_SAMPLE_S) {
    const at = path(nowS + dt);
    for (let i = 0; i < targets.length; i++) {
      const { pos, reachM } = targets[i];
      if (closing[i] < p.approachMinSpeedMps || norm(sub(pos, at)) > reachM + p.threatMarginM) continue;
      const to = sub(pos, handPos);
      const angle = speed > 0 ? Math.acos(Math.min(1, Math.max(-1, dot(to, handVel) / (norm(to) * speed)))) : Math.PI;
      return { attacking: true, speedMps: speed, target: i, angleRad: angle, timeToContactS: dt };
    }
  }
  return none;
}

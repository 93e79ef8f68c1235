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

/** How fast a hand at pos moving at vel closes in on c, m/s. */
export function closingSpeedMps(pos: Vec3, vel: Vec3, c: Vec3): number {
  const to = sub(c, pos);
  const d = norm(to);
  return d > 0 ? dot(to, vel) / d : 0;
}

/**
 * The first time (from nowS, every stepS, up to the horizon) the path comes within a target's reach plus the
 * margin, and which target; only targets `eligible` says yes to count. Undefined when it never does.
 */
export function firstWithinReach(
  path: (t: number) => Vec3,
  nowS: number,
  targets: readonly ThreatTarget[],
  p: Pick<ApproachParams, 'threatMarginM' | 'threatHorizonS'>,
  eligible: (i: number) => boolean = () => true,
  stepS = APPROACH_SAMPLE_S,
): { target: number; afterS: number } | undefined {
  for (let dt = 0; dt <= p.threatHorizonS + 1e-9; dt += stepS) {
    const at = path(nowS + dt);
    const i = targets.findIndex((c, k) => eligible(k) && norm(sub(c.pos, at)) <= c.reachM + p.threatMarginM);
    if (i >= 0) return { target: i, afterS: dt };
  }
  return undefined;
}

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
  const closing = targets.map((t) => closingSpeedMps(handPos, handVel, t.pos));
  const hit = firstWithinReach(path, nowS, targets, p, (i) => closing[i] >= p.approachMinSpeedMps);
  if (!hit) return { attacking: false, speedMps: speed, target: -1, angleRad: Math.PI, timeToContactS: Infinity };
  const to = sub(targets[hit.target].pos, handPos);
  const angle = speed > 0 ? Math.acos(Math.min(1, Math.max(-1, dot(to, handVel) / (norm(to) * speed)))) : Math.PI;
  return { attacking: true, speedMps: speed, target: hit.target, angleRad: angle, timeToContactS: hit.afterS };
}

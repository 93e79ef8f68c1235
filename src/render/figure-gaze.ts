// Where the VH looks: at the avatar's hand that threatens it most, else at the avatar's head (a cue an observer
// reads), and how that gaze splits into a small turn of the head and the rest in the eyes.
import { dist, dot, sub, type Vec3 } from '../math/vec';

/** A hand approaching faster than its distance over this time threatens, s (about a punch's duration). */
const THREAT_TIME_S = 0.8;
/** A hand nearer the VH's head than this threatens even at rest, m. */
const THREAT_NEAR_M = 0.35;

export interface MovingPoint {
  pos: ArrayLike<number>;
  vel: ArrayLike<number>;
}

/**
 * The point the VH looks at: of the avatar's hands that threaten its head (near it, or coming at it fast enough to
 * arrive within THREAT_TIME_S), the one that would arrive first; with none, the avatar's head.
 */
export function gazeTarget(
  vhHead: ArrayLike<number>,
  hands: readonly MovingPoint[],
  avatarHead: ArrayLike<number>,
): Vec3 {
  let best: { at: ArrayLike<number>; urgency: number } | undefined;
  for (const h of hands) {
    const d = Math.max(dist(h.pos, vhHead), 1e-6);
    const toward = sub(vhHead, h.pos);
    const approachMps = dot(h.vel, toward) / d;
    // Inverse time to contact, 1/s; a near hand counts as arriving now.
    const urgency = d < THREAT_NEAR_M ? Infinity : Math.max(approachMps, 0) / d;
    if (urgency < 1 / THREAT_TIME_S) continue;
    const nearer = best && urgency === best.urgency && d < dist(best.at, vhHead);
    if (!best || urgency > best.urgency || nearer) best = { at: h.pos, urgency };
  }
  const p = best?.at ?? avatarHead;
  return [p[0], p[1], p[2]];
}

/** Of a gaze this much goes to the head, the rest to the eyes. */
const HEAD_SHARE = 0.3;
/** The head turns at most this far for the gaze, rad (drawing only: the physics head is untouched). */
const HEAD_TURN_MAX_RAD = 0.35;
/** The eyes turn at most this far in their sockets, rad. */
const EYE_TURN_MAX_RAD = 0.6;

export interface GazeAngles {
  yaw: number;
  pitch: number;
}

/** Yaw (about z, + to the left) and pitch (+ up) of a direction in a frame whose x looks forward, rad. */
export function lookAngles(d: ArrayLike<number>): GazeAngles {
  return { yaw: Math.atan2(d[1], d[0]), pitch: Math.atan2(d[2], Math.hypot(d[0], d[1])) };
}

const clamp = (x: number, m: number) => Math.max(-m, Math.min(m, x));

/** The head's share of a gaze given in the head's own frame, rad. */
export function headTurn(g: GazeAngles): GazeAngles {
  return { yaw: clamp(HEAD_SHARE * g.yaw, HEAD_TURN_MAX_RAD), pitch: clamp(HEAD_SHARE * g.pitch, HEAD_TURN_MAX_RAD) };
}

/** An eye's turn for a gaze given in the turned head's frame, rad. */
export function eyeTurn(g: GazeAngles): GazeAngles {
  return { yaw: clamp(g.yaw, EYE_TURN_MAX_RAD), pitch: clamp(g.pitch, EYE_TURN_MAX_RAD) };
}

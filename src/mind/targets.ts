// Target motions (paper 3.6, Table 1, Figs. 10–11) as pure functions.
import { add, dist, dot, norm, scale, sub, type Vec3 } from '../math/vec';

/** Closest point to b on the segment a–c (clamped to the segment). */
export function closestOnSegment(a: Vec3, c: Vec3, b: Vec3): Vec3 {
  const ac = sub(c, a);
  const len2 = dot(ac, ac);
  if (len2 === 0) return a;
  const k = Math.min(1, Math.max(0, dot(sub(b, a), ac) / len2));
  return add(a, scale(ac, k));
}

/**
 * Dodge (Fig. 10): a, b = the user's hand and the VH body at t0, p = predicted contact. p' = p + s(p − a),
 * q = the closest point to b on a–p', r = b + u(b − q). When b lies (almost) on the punch line, b − q gives
 * no direction; the body then slips sideways, horizontally, away from `sideHint`. The move is at least
 * minDistanceM (the original implementation moved 0.25 m). Ours: backShare × that distance is added along
 * the punch's direction, so a body that cannot slip far sideways (the chest, held at the pelvis) also
 * leans away from the fist; 0 gives the paper's r exactly.
 */
export function dodgeTarget(
  a: Vec3,
  b: Vec3,
  p: Vec3,
  s: number,
  u: number,
  minDistanceM: number,
  sideHint: Vec3,
  backShare = 0,
): { r: Vec3; q: Vec3 } {
  const pPrime = add(p, scale(sub(p, a), s));
  const q = closestOnSegment(a, pPrime, b);
  let away = scale(sub(b, q), u);
  if (norm(away) < 1e-3) {
    // Keep the (tiny) length; only the direction is replaced, and minDistanceM below sets the size.
    const punch = sub(pPrime, a);
    const side: Vec3 = [-punch[1], punch[0], 0];
    away = scale(side, Math.max(norm(away), 1e-9) / (norm(side) || 1));
    if (dot(away, sub(b, sideHint)) < 0) away = scale(away, -1);
  }
  const d = norm(away);
  if (d < minDistanceM) away = scale(away, minDistanceM / d);
  const punchDir = sub(pPrime, a);
  const pn = norm(punchDir);
  if (backShare > 0 && pn > 0) away = add(away, scale(punchDir, (backShare * norm(away)) / pn));
  return { r: add(b, away), q };
}

/** Guard (Fig. 11): p' = a + s(p − a) (0 < s < 1); the target is the closest point on a–p' to the forearm b. */
export function guardTarget(a: Vec3, p: Vec3, b: Vec3, s: number): Vec3 {
  return closestOnSegment(a, add(a, scale(sub(p, a), s)), b);
}

/** Guard duration u(t1 − t0), 0 < u < s. */
export function guardDuration(t0: number, t1: number, u: number, minS: number): number {
  return Math.max(minS, u * (t1 - t0));
}

/** Dodge duration share·(t1 − t0), at least minS: share 1 is the paper's t1 − t0, ½ the original code's. */
export function dodgeDuration(t0: number, t1: number, share: number, minS: number): number {
  return Math.max(minS, share * (t1 - t0));
}

/**
 * Attack (3.6): the user's head or chest, whichever is nearer the VH's hand, switched to the other with
 * probability switchP; the point jittered by ±jitterM per axis. random() in [0, 1).
 */
export function attackTarget(
  vhHand: Vec3,
  userHead: Vec3,
  userChest: Vec3,
  switchP: number,
  jitterM: number,
  random: () => number,
): { region: 'head' | 'chest'; pos: Vec3 } {
  let region: 'head' | 'chest' = dist(vhHand, userHead) <= dist(vhHand, userChest) ? 'head' : 'chest';
  if (random() < switchP) region = region === 'head' ? 'chest' : 'head';
  const base = region === 'head' ? userHead : userChest;
  const j = () => (2 * random() - 1) * jitterM;
  return { region, pos: [base[0] + j(), base[1] + j(), base[2] + j()] };
}

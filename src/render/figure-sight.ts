// The user view's rule for the avatar's own arms: a glove or forearm near the line of sight from the eye to the
// VH's head fades, so the user's own arm never hides the face they aim at.
import type { Vec3 } from '../math/vec';

/** Opacity of a part right on the line of sight. */
export const FADED_OPACITY = 0.18;
/** A part this far clear of the head's outline (m, at the part's depth) is drawn opaque; nearer, it fades. */
const FADE_MARGIN_M = 0.08;
/** Points sampled along a part's axis. */
const SAMPLES = 5;

/**
 * How far a part (a capsule from a to b of radius r) stays clear of the head's outline as seen from the eye, m:
 * at each sampled point, its distance from the eye–head line less its radius and less the head's radius scaled
 * to the point's depth (the head's silhouette cone). Negative: it covers part of the head; +Infinity: it is not
 * between the eye and the head.
 */
export function sightClearanceM(
  eye: ArrayLike<number>,
  head: ArrayLike<number>,
  headRadiusM: number,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  radiusM: number,
): number {
  const axis: Vec3 = [head[0] - eye[0], head[1] - eye[1], head[2] - eye[2]];
  const range = Math.hypot(axis[0], axis[1], axis[2]);
  let clearance = Infinity;
  for (let i = 0; i < SAMPLES; i++) {
    const t = i / (SAMPLES - 1);
    const rel = [0, 1, 2].map((d) => a[d] + t * (b[d] - a[d]) - eye[d]);
    const depth = (rel[0] * axis[0] + rel[1] * axis[1] + rel[2] * axis[2]) / range;
    if (depth <= 0 || depth >= range) continue;
    const off = Math.sqrt(Math.max(rel[0] ** 2 + rel[1] ** 2 + rel[2] ** 2 - depth ** 2, 0));
    clearance = Math.min(clearance, off - radiusM - (headRadiusM * depth) / range);
  }
  return clearance;
}

/** The part's opacity for its clearance: FADED_OPACITY on the line of sight, 1 from FADE_MARGIN_M clear. */
export function sightOpacity(clearanceM: number): number {
  const t = Math.max(0, Math.min(1, clearanceM / FADE_MARGIN_M));
  return FADED_OPACITY + t * (1 - FADED_OPACITY);
}

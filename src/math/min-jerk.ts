// Minimum-jerk reach (paper appendix C, Flash & Hogan): x(t) = x0 + (xf − x0)(10τ³ − 15τ⁴ + 6τ⁵).
import type { Vec3 } from './vec';

export interface TrajectoryPoint {
  pos: Vec3;
  vel: Vec3;
}

/** Position and velocity on the minimum-jerk path from x0 (at t0) to xf (at tf); held at the ends. */
export function minimumJerk(
  x0: ArrayLike<number>,
  xf: ArrayLike<number>,
  t0: number,
  tf: number,
  t: number,
): TrajectoryPoint {
  const T = tf - t0;
  const tau = T > 0 ? Math.min(Math.max((t - t0) / T, 0), 1) : 1;
  const s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  const ds = T > 0 ? (30 * tau * tau * (1 - tau) * (1 - tau)) / T : 0;
  const pos: Vec3 = [0, 0, 0];
  const vel: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    pos[i] = x0[i] + (xf[i] - x0[i]) * s;
    vel[i] = (xf[i] - x0[i]) * ds;
  }
  return { pos, vel };
}

/** Peak speed of a minimum-jerk move is 1.875 · distance / duration (at τ = ½). */
export const MIN_JERK_PEAK_SPEED_FACTOR = 1.875;

/** Duration that gives a chosen peak speed over a distance. */
export function durationForPeakSpeed(distanceM: number, peakSpeedMps: number): number {
  return (MIN_JERK_PEAK_SPEED_FACTOR * distanceM) / peakSpeedMps;
}

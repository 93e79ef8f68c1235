// A reach (paper 2.5, 3.6): a body, a target position and a target time, followed on a minimum-jerk path.
import type { Role } from '../body/roles';
import type { BodyTarget } from './human-controller';
import { minimumJerk } from '../math/min-jerk';
import type { Vec3 } from '../math/vec';

export interface Reach {
  role: Role;
  from: Vec3;
  to: Vec3;
  t0: number;
  tf: number;
  /** A guard's reach: the body braces on its way and at the end (BodyTarget.brace). */
  brace?: boolean;
}

/** The PD targets of the reaches at time t (each holds its end point after tf). */
export function reachTargets(reaches: readonly Reach[], t: number): BodyTarget[] {
  return reaches.map((r) => ({ role: r.role, ...minimumJerk(r.from, r.to, r.t0, r.tf, t), brace: r.brace }));
}

// A scripted punch: minimum-jerk out to a world point, arriving after `duration`, then minimum-jerk back.
import type { Side } from '../body/roles';
import { minimumJerk } from '../control/min-jerk';
import type { Vec3 } from '../math/vec';
import type { HandTarget } from './source';

export interface Punch {
  hand: Side;
  from: Vec3;
  target: Vec3;
  /** Where the hand returns to (its guard position). */
  home: Vec3;
  startS: number;
  durationS: number;
  returnS: number;
}

/** Default time to bring the fist back to guard, s. */
export const PUNCH_RETURN_S = 0.35;

export function punchEndS(p: Punch): number {
  return p.startS + p.durationS + p.returnS;
}

/** The punch's hand target at time t, or undefined once it is over. */
export function punchTarget(p: Punch, t: number): HandTarget | undefined {
  const arrive = p.startS + p.durationS;
  if (t < p.startS || t > punchEndS(p)) return undefined;
  return t <= arrive ? minimumJerk(p.from, p.target, p.startS, arrive, t) : minimumJerk(p.target, p.home, arrive, punchEndS(p), t);
}

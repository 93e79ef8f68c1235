// What a user hand is assumed to do, as plain data a worker can receive: follow the fitted extrapolation
// (appendix B's polynomial, or the reach model), replay a scripted punch, or hold a point.
import { SIDES, hand, type Side } from '../body/roles';
import type { BodyTarget } from '../control/human-controller';
import type { Vec3 } from '../math/vec';
import { evalHandFit, type HandFit } from './extrapolate';
import { evalReachFit, type ReachFit } from './reach-model';
import { punchTarget, type Punch } from '../input/punch';
import type { HandTarget } from '../input/source';

export type HandPlan =
  | { kind: 'fit'; fit: HandFit }
  | { kind: 'reach'; fit: ReachFit }
  | { kind: 'punch'; punch: Punch; home: Vec3 }
  | { kind: 'hold'; pos: Vec3; vel?: Vec3 };

export function handPlanTarget(plan: HandPlan, t: number): HandTarget {
  switch (plan.kind) {
    case 'fit':
      return evalHandFit(plan.fit, t);
    case 'reach':
      return evalReachFit(plan.fit, t);
    case 'punch':
      return punchTarget(plan.punch, t) ?? { pos: plan.home, vel: [0, 0, 0] };
    case 'hold':
      return { pos: plan.pos, vel: plan.vel ?? [0, 0, 0] };
  }
}

/** The avatar's PD targets: only hands with a plan are driven (in Sim β, the hand likely to hit; paper 3.3). */
export function handTargets(plans: Partial<Record<Side, HandPlan>>, t: number): BodyTarget[] {
  const out: BodyTarget[] = [];
  for (const side of SIDES) {
    const plan = plans[side];
    if (plan) out.push({ role: hand(side), ...handPlanTarget(plan, t) });
  }
  return out;
}

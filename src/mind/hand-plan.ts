// What a user hand is assumed to do, as plain data a worker can receive: follow the fitted extrapolation
// (appendix B's polynomial, or the reach model), or what the avatar's hand does in Sim α (input/hand-plan.ts).
import { SIDES, hand, type Side } from '../body/roles';
import type { BodyTarget } from '../control/human-controller';
import { evalHandFit, type HandFit } from './extrapolate';
import { evalReachFit, type ReachFit } from './reach-model';
import { avatarHandTarget, type AvatarHandPlan } from '../input/hand-plan';
import type { HandTarget } from '../input/source';

export type HandPlan = { kind: 'fit'; fit: HandFit } | { kind: 'reach'; fit: ReachFit } | AvatarHandPlan;

export function handPlanTarget(plan: HandPlan, t: number): HandTarget {
  switch (plan.kind) {
    case 'fit':
      return evalHandFit(plan.fit, t);
    case 'reach':
      return evalReachFit(plan.fit, t);
    default:
      return avatarHandTarget(plan, t);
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

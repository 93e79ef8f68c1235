// The one translation from what the mind and the user's hands are doing (reaches, hand plans) to the
// controllers' targets for a step. Sim α and Sim β both call it, with their own reaches and plans.
import type { Side } from '../body/roles';
import { reachTargets, type Reach } from '../control/reach';
import type { StepCommands } from '../world/world';
import { handTargets, type HandPlan } from './hand-plan';

export function stepCommands(
  vhReaches: readonly Reach[],
  handPlans: Partial<Record<Side, HandPlan>>,
  t: number,
): StepCommands {
  return { vh: { bodyTargets: reachTargets(vhReaches, t) }, avatar: { bodyTargets: handTargets(handPlans, t) } };
}

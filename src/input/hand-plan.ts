// What a user hand is assumed to do, as plain data a worker can receive: follow the fitted extrapolation
// (appendix B), replay a scripted punch, or hold a point.
import type { HandFit } from '../mind/extrapolate';
import { evalHandFit } from '../mind/extrapolate';
import type { Vec3 } from '../control/vec';
import { punchTarget, type Punch } from './punch';
import type { HandTarget } from './source';

export type HandPlan = { kind: 'fit'; fit: HandFit } | { kind: 'punch'; punch: Punch; home: Vec3 } | { kind: 'hold'; pos: Vec3 };

export function handPlanTarget(plan: HandPlan, t: number): HandTarget {
  switch (plan.kind) {
    case 'fit':
      return evalHandFit(plan.fit, t);
    case 'punch':
      return punchTarget(plan.punch, t) ?? { pos: plan.home, vel: [0, 0, 0] };
    case 'hold':
      return { pos: plan.pos, vel: [0, 0, 0] };
  }
}

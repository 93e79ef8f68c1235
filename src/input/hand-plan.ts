// What the avatar's hand does in Sim α, as plain data a worker can receive: replay a scripted punch, or hold a
// point (the input source's target, or guard). The mind's own plans, its fits of the user's hand, add to these.
import type { Vec3 } from '../math/vec';
import { punchTarget, type Punch } from './punch';
import type { HandTarget } from './source';

export type AvatarHandPlan = { kind: 'punch'; punch: Punch; home: Vec3 } | { kind: 'hold'; pos: Vec3; vel?: Vec3 };

export function avatarHandTarget(plan: AvatarHandPlan, t: number): HandTarget {
  if (plan.kind === 'punch') return punchTarget(plan.punch, t) ?? { pos: plan.home, vel: [0, 0, 0] };
  return { pos: plan.pos, vel: plan.vel ?? [0, 0, 0] };
}

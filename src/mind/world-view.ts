// What the mind reads of Sim α.
import type { Role, Side } from '../body/roles';
import type { Vec3 } from '../math/vec';
import type { HumanContact } from '../physics/sim';
import type { ThreatTarget } from './trigger';

export interface MindWorld {
  /**
   * Where the user's hand is and how it moves: the measured hand (mouse, SPIDAR-H, a scripted punch) that the
   * avatar's hand follows. The paper extrapolates this (3.3, appendix B), not the avatar's body, which a guard
   * may have stopped while the user's hand goes on.
   */
  userHand(side: Side): { pos: Vec3; vel: Vec3 };
  /**
   * The VH's head and chest in the guard stance over its feet where they stand, with the distance at which the
   * user's fist touches each: a threat is judged against them, not against where a dodge has taken the body.
   */
  readonly vhTargets: Readonly<Record<'head' | 'chest', ThreatTarget>>;
  readonly time: number;
  readonly timestep: number;
  bodyPos(human: 'vh' | 'avatar', role: Role): Vec3;
  bodyVel(human: 'vh' | 'avatar', role: Role): Vec3;
  vhCentreOfMass(): Vec3;
  getState(): Float64Array;
  readonly contacts: readonly HumanContact[];
}

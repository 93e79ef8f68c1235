// What the mind reads of Sim α.
import type { Role } from '../body/roles';
import type { Vec3 } from '../math/vec';
import type { HumanContact } from '../physics/sim';

export interface MindWorld {
  readonly time: number;
  readonly timestep: number;
  bodyPos(human: 'vh' | 'avatar', role: Role): Vec3;
  bodyVel(human: 'vh' | 'avatar', role: Role): Vec3;
  vhCentreOfMass(): Vec3;
  getState(): Float64Array;
  readonly contacts: readonly HumanContact[];
}

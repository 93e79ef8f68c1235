// What controllers may read and write of a simulation: the same interface in Sim α and Sim β, so the
// controllers never touch MuJoCo bindings and run unchanged in both.
import type { HumanId, Role } from '../body/roles';

export type V3 = Float64Array | number[];

export interface BodyView {
  readonly time: number;
  readonly timestep: number;
  bodyId(human: HumanId, role: Role): number;
  /** Mass of the human's whole body (the kinematic tree under its waist), kg. */
  humanMassKg(human: HumanId): number;
  /** World position of a body's centre of mass (the centre of its ellipsoid). */
  pos(body: number, out: Float64Array): Float64Array;
  /** World linear velocity of that point. */
  vel(body: number, out: Float64Array): Float64Array;
  /** World orientation quaternion (w x y z). */
  quat(body: number, out: Float64Array): Float64Array;
  /** World angular velocity. */
  angVel(body: number, out: Float64Array): Float64Array;
  /** Add a force (N) at the body's centre of mass and a torque (N·m), world frame. */
  addWrench(body: number, force: V3, torque: V3): void;
  /** Zero every applied wrench (before the controllers add this step's). */
  clearWrenches(): void;
  /** Set a posture actuator's target (joint angle, rad). */
  setCtrl(actuator: number, value: number): void;
  actuatorId(name: string): number;
  /** Current angle of the joint an actuator drives, rad. */
  actuatorAngle(actuator: number): number;
  /** Gravity magnitude, m/s². */
  readonly gravityMps2: number;
}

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
  /** World position of a body's frame origin (the joint to its parent). */
  origin(body: number, out: Float64Array): Float64Array;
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

  // Joint-space reads of the torque controller (issue 12).
  /** Degrees of freedom of the whole model (the columns of a Jacobian). */
  readonly nv: number;
  /** The dof an actuator's joint moves. */
  actuatorDof(actuator: number): number;
  /** Velocity of one dof, rad/s or m/s. */
  dofVel(dof: number): number;
  /** qfrc_bias of one dof: gravity, Coriolis and centrifugal force, N·m or N. */
  biasForce(dof: number): number;
  /** Jacobians (3 × nv each, row-major, world frame) of a body's centre of mass: translation and rotation. */
  jacobian(body: number, jacp: Float64Array, jacr: Float64Array): void;
  /** A controller's own state (mjData.userdata, part of the integration state), by index. */
  userData(index: number): number;
  setUserData(index: number, value: number): void;
  /** Centre of mass of a whole human and its velocity. */
  centreOfMass(human: HumanId, out: Float64Array): Float64Array;
  centreOfMassVel(human: HumanId, out: Float64Array): Float64Array;
}

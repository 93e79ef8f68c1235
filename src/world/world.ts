// One world: MuJoCo (Sim) plus both humans' controller rigs, and the one step both simulations take
// (docs/design-notes.md §1): mj_step1 (fresh kinematics) → the commands for this step →
// both controllers → mj_step2 → contacts. Sim α and Sim β are both a World; they differ only in what
// produces the commands and what reads the results, so "the same controller code in both" holds by structure.
import { generateSceneMjcf, type SceneOptions } from '../body/mjcf';
import type { HumanId, Role } from '../body/roles';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from '../control/gains';
import { pressingAtMost, type HumanCommand } from '../control/human-controller';
import { controlBoth, rigHumans, type Rigs } from '../control/humans';
import { rotateInverse, sub, toVec3, type Vec3 } from '../math/vec';
import type { Mujoco } from '../physics/load-mujoco';
import { Sim, type HumanContact } from '../physics/sim';

/** What both humans are told for one step. */
export interface StepCommands {
  vh: HumanCommand;
  avatar: HumanCommand;
}

/** Neither human told to do anything: each holds its guard (the tests' and benches' quiet steps). */
export const NO_COMMANDS: StepCommands = { vh: { bodyTargets: [] }, avatar: { bodyTargets: [] } };

/** A push from outside (a test's or bench's disturbance, not a control): a force on one body for this step. */
export interface Push {
  human: HumanId;
  role: Role;
  forceN: Vec3;
}

export interface BodyRefName {
  human: HumanId;
  role: Role;
}

export class World {
  readonly sim: Sim;
  private readonly rigs: Rigs;
  private readonly tmp = { p: new Float64Array(3), v: new Float64Array(3), q: new Float64Array(4) };

  constructor(
    mj: Mujoco,
    readonly scene: SceneOptions,
    gains: ControlGains = DEFAULT_CONTROL_GAINS,
  ) {
    this.sim = new Sim(mj, generateSceneMjcf(scene));
    this.rigs = rigHumans(this.sim, scene, gains);
  }

  get time(): number {
    return this.sim.time;
  }
  get timestep(): number {
    return this.sim.timestep;
  }
  /** Cross-human contacts found by the last step. */
  get contacts(): readonly HumanContact[] {
    return this.sim.contacts;
  }

  /**
   * One step. `commands` is called after mj_step1, so whatever decides them (the mind, a prediction request)
   * reads this step's kinematics. Throws DivergenceError when MuJoCo had to reset the state.
   */
  step(commands: (t: number) => StepCommands, push?: Push): readonly HumanContact[] {
    this.sim.beginStep();
    const c = commands(this.sim.time);
    controlBoth(this.sim, this.rigs, c.vh, pressingAtMost(c.avatar, this.sim.avatarTouchingVh()));
    if (push) this.sim.addWrench(this.sim.bodyId(push.human, push.role), push.forceN, [0, 0, 0]);
    this.sim.endStep();
    return this.sim.contacts;
  }

  bodyPos(human: HumanId, role: Role): Vec3 {
    return toVec3(this.sim.pos(this.sim.bodyId(human, role), this.tmp.p));
  }
  bodyVel(human: HumanId, role: Role): Vec3 {
    return toVec3(this.sim.vel(this.sim.bodyId(human, role), this.tmp.v));
  }
  bodyQuat(human: HumanId, role: Role): [number, number, number, number] {
    const q = this.sim.quat(this.sim.bodyId(human, role), this.tmp.q);
    return [q[0], q[1], q[2], q[3]];
  }
  centreOfMass(human: HumanId): Vec3 {
    return toVec3(this.sim.centreOfMass(human, this.tmp.p));
  }
  /** A world point in a body's local frame (relative to its centre of mass, axes of the body frame). */
  localPoint(human: HumanId, role: Role, p: Vec3): Vec3 {
    return rotateInverse(this.bodyQuat(human, role), sub(p, this.bodyPos(human, role)));
  }
  /** The bodies' positions, flattened (accuracy checks). */
  positionsOf(bodies: readonly BodyRefName[]): number[] {
    return bodies.flatMap((b) => this.bodyPos(b.human, b.role));
  }

  getState(): Float64Array {
    return this.sim.getState();
  }
  setState(state: Float64Array): void {
    this.sim.setState(state);
  }
  get stateSize(): number {
    return this.sim.stateSize;
  }
  reset(): void {
    this.sim.reset();
  }
  dispose(): void {
    this.sim.dispose();
  }
}

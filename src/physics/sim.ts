// The physics boundary: the one module that owns MuJoCo objects (model, data, buffers) and talks to the
// bindings. Everything else sees BodyView, plain typed arrays and plain objects (docs/design-notes.md §7).
// Its parts: the model's lookup tables (model-index.ts), the live views of mjData (data-views.ts), the humans'
// contacts (human-contacts.ts), velocities (velocity.ts), the integration state (integration-state.ts) and
// divergence (divergence.ts).
import type { MjData, MjModel } from '@mujoco/mujoco';
import type { HumanId, Role } from '../body/roles';
import type { BodyView, V3 } from './body-view';
import { DataViews, type DataArrays } from './data-views';
import { DivergenceWatch } from './divergence';
import { ContactReader, type HumanContact } from './human-contacts';
import { IntegrationState } from './integration-state';
import type { Mujoco } from './load-mujoco';
import { ModelIndex, type GeomInfo } from './model-index';
import { bodyVelocity, humanVelocity } from './velocity';

export { DivergenceError } from './divergence';
export type { HumanContact } from './human-contacts';
export type { BodyRef } from './model-index';

/** Thrown for a model MuJoCo cannot compile, with MuJoCo's own message. */
export class ModelError extends Error {}

export class Sim implements BodyView {
  private readonly model: MjModel;
  private readonly data: MjData;
  private readonly index: ModelIndex;
  private readonly views: DataViews;
  private readonly state: IntegrationState;
  private readonly contactReader: ContactReader;
  private readonly divergence: DivergenceWatch;
  private readonly jacpBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly jacrBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly guardKey: number;
  /** Cross-human contacts found by the last step. */
  contacts: HumanContact[] = [];

  constructor(
    private readonly mj: Mujoco,
    xml: string,
  ) {
    try {
      this.model = mj.MjModel.from_xml_string(xml);
    } catch (e) {
      throw new ModelError(`MuJoCo could not load the model: ${errorText(mj, e)}`);
    }
    const m = this.model;
    this.data = new mj.MjData(m);
    this.index = new ModelIndex(mj, m);
    this.state = new IntegrationState(mj, m, this.data);
    this.contactReader = new ContactReader(mj, m, this.data, this.index.geomRefs);
    this.divergence = new DivergenceWatch(mj, this.data);
    this.jacpBuffer = new mj.DoubleBuffer(3 * m.nv);
    this.jacrBuffer = new mj.DoubleBuffer(3 * m.nv);
    this.guardKey = mj.mj_name2id(m, mj.mjtObj.mjOBJ_KEY.value, 'guard');
    this.views = new DataViews(this.data);
    this.reset();
  }

  private get v(): DataArrays {
    return this.views.current;
  }

  get time(): number {
    return this.data.time;
  }
  get timestep(): number {
    return this.model.opt.timestep;
  }
  get nbody(): number {
    return this.model.nbody;
  }
  get stateSize(): number {
    return this.state.size;
  }

  /** Both humans in the guard stance at time 0, nothing applied. */
  reset(): void {
    if (this.guardKey >= 0) this.mj.mj_resetDataKeyframe(this.model, this.data, this.guardKey);
    else this.mj.mj_resetData(this.model, this.data);
    this.mj.mj_forward(this.model, this.data);
    this.contacts = [];
  }

  bodyId(human: HumanId, role: Role): number {
    return this.index.bodyId(human, role);
  }
  humanMassKg(human: HumanId): number {
    return this.index.humanMassKg(human);
  }
  actuatorId(name: string): number {
    return this.index.actuatorId(name);
  }

  pos(body: number, out: Float64Array): Float64Array {
    return copyRow(this.v.xipos, 3 * body, 3, out);
  }
  /** Centre of mass of a whole human (its tree under the waist). */
  centreOfMass(human: HumanId, out: Float64Array): Float64Array {
    return copyRow(this.v.subtreeCom, 3 * this.bodyId(human, 'waist'), 3, out);
  }
  /** World position of a body's frame origin (the joint to its parent). */
  origin(body: number, out: Float64Array): Float64Array {
    return copyRow(this.v.xpos, 3 * body, 3, out);
  }
  /** A controller's own state, kept in mjData.userdata so that snapshots, Sim β and the replay carry it. */
  userData(index: number): number {
    return this.v.userdata[index];
  }
  setUserData(index: number, value: number): void {
    this.v.userdata[index] = value;
  }
  quat(body: number, out: Float64Array): Float64Array {
    return copyRow(this.v.xquat, 4 * body, 4, out);
  }
  angVel(body: number, out: Float64Array): Float64Array {
    return copyRow(this.v.cvel, 6 * body, 3, out);
  }
  vel(body: number, out: Float64Array): Float64Array {
    return bodyVelocity(this.v, this.index.rootId, body, out);
  }
  addWrench(body: number, force: V3, torque: V3): void {
    const f = this.v.xfrc;
    for (let i = 0; i < 3; i++) {
      f[6 * body + i] += force[i];
      f[6 * body + 3 + i] += torque[i];
    }
  }
  actuatorAngle(actuator: number): number {
    return this.v.qpos[this.index.actuatorQposAdr[actuator]];
  }
  get nv(): number {
    return this.model.nv;
  }
  actuatorDof(actuator: number): number {
    return this.index.actuatorDofAdr[actuator];
  }
  dofVel(dof: number): number {
    return this.v.qvel[dof];
  }
  biasForce(dof: number): number {
    return this.v.qfrcBias[dof];
  }
  jacobian(body: number, jacp: Float64Array, jacr: Float64Array): void {
    this.mj.mj_jacBodyCom(this.model, this.data, this.jacpBuffer, this.jacrBuffer, body);
    jacp.set(this.jacpBuffer.GetView() as Float64Array);
    jacr.set(this.jacrBuffer.GetView() as Float64Array);
  }
  /** Mass-weighted mean of the human's body velocities. */
  centreOfMassVel(human: HumanId, out: Float64Array): Float64Array {
    return humanVelocity(this.v, this.index, human, out);
  }
  /** The wrench applied to a body this step (xfrc_applied: force, torque), world frame. */
  appliedWrench(body: number, out: Float64Array): Float64Array {
    return copyRow(this.v.xfrc, 6 * body, 6, out);
  }
  /** The force each actuator exerts (actuator_force), N·m for a hinge's motor, copied out. */
  actuatorForces(): Float64Array {
    return Float64Array.from(this.data.actuator_force as Float64Array);
  }
  get gravityMps2(): number {
    const g = this.model.opt.gravity as Float64Array;
    return Math.hypot(g[0], g[1], g[2]);
  }
  setCtrl(actuator: number, value: number): void {
    this.v.ctrl[actuator] = value;
  }

  /** Zero the applied wrenches; controllers then add theirs for the coming step. */
  clearWrenches(): void {
    this.v.xfrc.fill(0);
  }

  /**
   * First half of a step (mj_step1): kinematics and velocities of the current state, so controllers read
   * fresh positions; they then write xfrc_applied and ctrl, and endStep() integrates.
   */
  beginStep(): void {
    this.divergence.begin(this.data.time);
    this.mj.mj_step1(this.model, this.data);
    this.contactReader.scan();
  }

  /** Between beginStep and endStep: the avatar's bodies touching the VH in this step's state. */
  avatarTouchingVh(): Set<Role> {
    return this.contactReader.avatarRolesTouching();
  }

  /** Second half (mj_step2); throws DivergenceError if MuJoCo reset a diverging state in either half. */
  endStep(): void {
    this.mj.mj_step2(this.model, this.data);
    this.divergence.check(this.data.time);
    this.contacts = this.contactReader.read();
  }

  /** A whole step with whatever wrenches and controls are set. */
  step(): void {
    this.beginStep();
    this.endStep();
  }

  /** Full integration state (mjSTATE_INTEGRATION), copied out. */
  getState(): Float64Array {
    return this.state.get();
  }
  setState(state: Float64Array): void {
    this.state.set(state);
  }

  /** Geoms for the renderer: static description. */
  geoms(): GeomInfo[] {
    return this.index.geoms();
  }
  /** Live geom poses (positions 3/geom, rotation matrices 9/geom, row-major). */
  geomPoses(): { xpos: Float64Array; xmat: Float64Array } {
    return { xpos: this.v.geomXpos, xmat: this.v.geomXmat };
  }

  get geomTypePlane(): number {
    return this.mj.mjtGeom.mjGEOM_PLANE.value;
  }
  get geomTypeBox(): number {
    return this.mj.mjtGeom.mjGEOM_BOX.value;
  }

  dispose(): void {
    this.state.dispose();
    this.contactReader.dispose();
    this.jacpBuffer.delete();
    this.jacrBuffer.delete();
    this.data.delete();
    this.model.delete();
  }
}

function copyRow(src: Float64Array, at: number, n: number, out: Float64Array): Float64Array {
  for (let i = 0; i < n; i++) out[i] = src[at + i];
  return out;
}

/** Emscripten throws numbers (pointers) or Errors; turn either into text. */
function errorText(mj: Mujoco, e: unknown): string {
  if (e instanceof Error) return e.message;
  const withMsg = mj as unknown as { getExceptionMessage?: (p: unknown) => [string, string] };
  if (typeof e === 'number' && withMsg.getExceptionMessage) return withMsg.getExceptionMessage(e).join(': ');
  return String(e);
}

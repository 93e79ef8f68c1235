// The physics boundary: the one module that owns MuJoCo objects (model, data, buffers) and talks to the
// bindings. Everything else sees BodyView, plain typed arrays and plain objects (docs/design-notes.md §7).
import type { MjData, MjModel, MjWarningStatVec } from '@mujoco/mujoco';
import { HUMANS, type HumanId, type Role } from '../body/roles';
import type { BodyView, V3 } from './body-view';
import type { Mujoco } from './load-mujoco';

/** A contact between the two humans, read after one step. */
export interface HumanContact {
  vhRole: Role;
  avatarRole: Role;
  /** World position, m. */
  pos: [number, number, number];
  /** Normal force, N. */
  normalForceN: number;
  /** The whole contact force (normal and friction) the VH exerts on the avatar's body, world frame, N. */
  forceOnAvatarN: [number, number, number];
}

export interface BodyRef {
  human: HumanId;
  role: Role;
}

/** Thrown for a model MuJoCo cannot compile, with MuJoCo's own message. */
export class ModelError extends Error {}

/** MuJoCo reset a diverging state (bad accelerations, positions or velocities) at Sim time timeS. */
export class DivergenceError extends Error {
  constructor(readonly timeS: number) {
    super(`the simulation diverged at t=${timeS.toFixed(3)} s; MuJoCo reset it`);
  }
}

export class Sim implements BodyView {
  private readonly model: MjModel;
  private readonly data: MjData;
  private readonly stateSpec: number;
  private readonly stateBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly forceBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly jacpBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly jacrBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private readonly bodyMassKg: Float64Array;
  /** Each human's bodies, for its centre-of-mass velocity. */
  private readonly humanBodies: Record<HumanId, number[]> = { vh: [], avatar: [] };
  private readonly bodyIds = new Map<string, number>();
  private readonly bodyRefs: (BodyRef | undefined)[] = [];
  private readonly geomHuman: (BodyRef | undefined)[] = [];
  private readonly actuatorIds = new Map<string, number>();
  private readonly massKg: Record<HumanId, number>;
  private readonly guardKey: number;
  /** mjData's warning counters, live (writes reach MuJoCo); an element read from it is a copy to delete. */
  private readonly warnings: MjWarningStatVec;
  /** The counters MuJoCo bumps when it resets a diverging state: bad positions, velocities, accelerations. */
  private readonly resetWarnings: number[];
  private views!: {
    xipos: Float64Array;
    xpos: Float64Array;
    xquat: Float64Array;
    cvel: Float64Array;
    subtreeCom: Float64Array;
    xfrc: Float64Array;
    ctrl: Float64Array;
    qpos: Float64Array;
    qvel: Float64Array;
    qfrcBias: Float64Array;
    geomXpos: Float64Array;
    geomXmat: Float64Array;
    userdata: Float64Array;
  };
  private readonly rootId: Int32Array;
  private readonly actuatorQposAdr: Int32Array;
  private readonly actuatorDofAdr: Int32Array;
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
    this.data = new mj.MjData(this.model);
    this.stateSpec = mj.mjtState.mjSTATE_INTEGRATION.value;
    this.stateBuffer = new mj.DoubleBuffer(mj.mj_stateSize(this.model, this.stateSpec));
    this.forceBuffer = new mj.DoubleBuffer(6);
    const m = this.model;
    this.jacpBuffer = new mj.DoubleBuffer(3 * m.nv);
    this.jacrBuffer = new mj.DoubleBuffer(3 * m.nv);
    this.bodyMassKg = Float64Array.from(m.body_mass as Float64Array);
    const bodyObj = mj.mjtObj.mjOBJ_BODY.value;
    this.rootId = Int32Array.from(m.body_rootid as Int32Array);
    for (let b = 0; b < m.nbody; b++) {
      const name = mj.mj_id2name(m, bodyObj, b);
      const ref = parseBodyName(name);
      this.bodyRefs.push(ref);
      if (ref) {
        this.bodyIds.set(name, b);
        this.humanBodies[ref.human].push(b);
      }
    }
    const geomBody = m.geom_bodyid as Int32Array;
    for (let g = 0; g < m.ngeom; g++) this.geomHuman.push(this.bodyRefs[geomBody[g]]);
    const actObj = mj.mjtObj.mjOBJ_ACTUATOR.value;
    for (let a = 0; a < m.nu; a++) this.actuatorIds.set(mj.mj_id2name(m, actObj, a), a);
    const trn = m.actuator_trnid as Int32Array;
    const qadr = m.jnt_qposadr as Int32Array;
    this.actuatorQposAdr = Int32Array.from({ length: m.nu }, (_, a) => qadr[trn[2 * a]]);
    const dadr = m.jnt_dofadr as Int32Array;
    this.actuatorDofAdr = Int32Array.from({ length: m.nu }, (_, a) => dadr[trn[2 * a]]);
    const subtreeMass = m.body_subtreemass as Float64Array;
    this.massKg = { vh: subtreeMass[this.bodyId('vh', 'waist')], avatar: subtreeMass[this.bodyId('avatar', 'waist')] };
    this.guardKey = mj.mj_name2id(m, mj.mjtObj.mjOBJ_KEY.value, 'guard');
    // Taken once and never deleted: the handle is mjData's own vector, which delete() would free.
    this.warnings = this.data.warning;
    const w = mj.mjtWarning;
    this.resetWarnings = [w.mjWARN_BADQPOS.value, w.mjWARN_BADQVEL.value, w.mjWARN_BADQACC.value];
    this.acquireViews();
    this.reset();
  }

  /** Views into the WASM heap go stale (length 0) when it grows; take them again. */
  private acquireViews(): void {
    const d = this.data;
    this.views = {
      xipos: d.xipos as Float64Array,
      xpos: d.xpos as Float64Array,
      xquat: d.xquat as Float64Array,
      cvel: d.cvel as Float64Array,
      subtreeCom: d.subtree_com as Float64Array,
      xfrc: d.xfrc_applied as Float64Array,
      ctrl: d.ctrl as Float64Array,
      qpos: d.qpos as Float64Array,
      qvel: d.qvel as Float64Array,
      qfrcBias: d.qfrc_bias as Float64Array,
      geomXpos: d.geom_xpos as Float64Array,
      geomXmat: d.geom_xmat as Float64Array,
      userdata: d.userdata as Float64Array,
    };
  }

  private get v() {
    if (this.views.xipos.length === 0) this.acquireViews();
    return this.views;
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
    return this.stateBuffer.GetElementCount();
  }

  /** Both humans in the guard stance at time 0, nothing applied. */
  reset(): void {
    if (this.guardKey >= 0) this.mj.mj_resetDataKeyframe(this.model, this.data, this.guardKey);
    else this.mj.mj_resetData(this.model, this.data);
    this.mj.mj_forward(this.model, this.data);
    this.contacts = [];
  }

  bodyId(human: HumanId, role: Role): number {
    const id = this.bodyIds.get(`${human}/${role}`);
    if (id === undefined) throw new Error(`no body ${human}/${role} in this model`);
    return id;
  }
  humanMassKg(human: HumanId): number {
    return this.massKg[human];
  }
  actuatorId(name: string): number {
    const id = this.actuatorIds.get(name);
    if (id === undefined) throw new Error(`no actuator ${name} in this model`);
    return id;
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
  /** cvel holds [ω, v] with v taken at the subtree centre of mass of the body's tree root; shift it. */
  vel(body: number, out: Float64Array): Float64Array {
    const { cvel: c, xipos: x, subtreeCom: s } = this.v;
    const r = this.rootId[body];
    const dx = x[3 * body] - s[3 * r];
    const dy = x[3 * body + 1] - s[3 * r + 1];
    const dz = x[3 * body + 2] - s[3 * r + 2];
    const wx = c[6 * body];
    const wy = c[6 * body + 1];
    const wz = c[6 * body + 2];
    out[0] = c[6 * body + 3] + wy * dz - wz * dy;
    out[1] = c[6 * body + 4] + wz * dx - wx * dz;
    out[2] = c[6 * body + 5] + wx * dy - wy * dx;
    return out;
  }
  addWrench(body: number, force: V3, torque: V3): void {
    const f = this.v.xfrc;
    for (let i = 0; i < 3; i++) {
      f[6 * body + i] += force[i];
      f[6 * body + 3 + i] += torque[i];
    }
  }
  actuatorAngle(actuator: number): number {
    return this.v.qpos[this.actuatorQposAdr[actuator]];
  }
  get nv(): number {
    return this.model.nv;
  }
  actuatorDof(actuator: number): number {
    return this.actuatorDofAdr[actuator];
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
    const v = new Float64Array(3);
    out.fill(0);
    let mass = 0;
    for (const b of this.humanBodies[human]) {
      this.vel(b, v);
      const m = this.bodyMassKg[b];
      for (let i = 0; i < 3; i++) out[i] += m * v[i];
      mass += m;
    }
    for (let i = 0; i < 3; i++) out[i] /= mass;
    return out;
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
    this.stepStartS = this.data.time;
    if (this.stepStartS === 0) this.clearResetWarnings();
    this.mj.mj_step1(this.model, this.data);
  }
  /** The time before this step's mj_step1: a reset there (bad positions or velocities) also takes time back. */
  private stepStartS = 0;

  /**
   * Second half (mj_step2). MuJoCo resets the data to t = 0 when positions, velocities (in mj_step1) or
   * accelerations (in mj_step2) blow up, and then integrates once, to Δt; a step from t > 0 thus ends where it
   * started or earlier, which costs nothing to check. A step from t = 0 ends at Δt either way: there the warning
   * counters (cleared before it; each read costs microseconds, too much for every step) tell.
   */
  endStep(): void {
    const before = this.stepStartS;
    this.mj.mj_step2(this.model, this.data);
    if (this.data.time <= before || (before === 0 && this.resetWarningCount() > 0)) throw new DivergenceError(before);
    this.readContacts();
  }

  private clearResetWarnings(): void {
    const zero = new this.mj.MjWarningStat();
    for (const k of this.resetWarnings) this.warnings.set(k, zero);
    zero.delete();
  }

  private resetWarningCount(): number {
    let n = 0;
    for (const k of this.resetWarnings) {
      const stat = this.warnings.get(k);
      n += stat?.number ?? 0;
      stat?.delete();
    }
    return n;
  }

  /** A whole step with whatever wrenches and controls are set. */
  step(): void {
    this.beginStep();
    this.endStep();
  }

  private readContacts(): void {
    this.contacts = [];
    if (this.data.ncon === 0) return;
    const vec = this.data.contact;
    try {
      const n = vec.size();
      for (let i = 0; i < n; i++) {
        const c = vec.get(i);
        if (!c) continue;
        const a = this.geomHuman[c.geom1];
        const b = this.geomHuman[c.geom2];
        if (a && b && a.human !== b.human) {
          this.mj.mj_contactForce(this.model, this.data, i, this.forceBuffer);
          const p = c.pos as Float64Array;
          const f = this.forceBuffer.GetView() as Float64Array;
          // Rows of frame are the contact axes (normal first, from geom1 to geom2); the force in that frame
          // is what geom1 exerts on geom2.
          const fr = c.frame as Float64Array;
          const sign = a.human === 'vh' ? 1 : -1;
          const world: [number, number, number] = [0, 1, 2].map(
            (k) => sign * (f[0] * fr[k] + f[1] * fr[3 + k] + f[2] * fr[6 + k]),
          ) as [number, number, number];
          const [vhRef, avRef] = a.human === 'vh' ? [a, b] : [b, a];
          this.contacts.push({
            vhRole: vhRef.role,
            avatarRole: avRef.role,
            pos: [p[0], p[1], p[2]],
            normalForceN: f[0],
            forceOnAvatarN: world,
          });
        }
        c.delete();
      }
    } finally {
      vec.delete();
    }
  }

  /** Full integration state (mjSTATE_INTEGRATION), copied out. */
  getState(): Float64Array {
    this.mj.mj_getState(this.model, this.data, this.stateBuffer, this.stateSpec);
    return Float64Array.from(this.stateBuffer.GetView() as Float64Array);
  }
  setState(state: Float64Array): void {
    if (state.length !== this.stateSize)
      throw new Error(`state has ${state.length} numbers, the model needs ${this.stateSize}`);
    this.mj.mj_setState(this.model, this.data, state as unknown as number[], this.stateSpec);
    // Positions for readers, without mj_forward, which would overwrite the restored solver warm start.
    this.mj.mj_kinematics(this.model, this.data);
    this.mj.mj_comPos(this.model, this.data);
    this.mj.mj_comVel(this.model, this.data);
  }

  /** Geoms for the renderer: static description. */
  geoms(): { type: number; size: Float64Array; rgba: Float32Array; body: BodyRef | undefined; name: string }[] {
    const m = this.model;
    const types = m.geom_type as Int32Array;
    const sizes = m.geom_size as Float64Array;
    const rgba = m.geom_rgba as Float32Array;
    const geomObj = this.mj.mjtObj.mjOBJ_GEOM.value;
    const out = [];
    for (let g = 0; g < m.ngeom; g++) {
      out.push({
        type: types[g],
        size: sizes.slice(3 * g, 3 * g + 3),
        rgba: rgba.slice(4 * g, 4 * g + 4),
        body: this.geomHuman[g],
        name: this.mj.mj_id2name(m, geomObj, g),
      });
    }
    return out;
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
    this.stateBuffer.delete();
    this.forceBuffer.delete();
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

function parseBodyName(name: string): BodyRef | undefined {
  const [human, role] = name.split('/');
  return (HUMANS as readonly string[]).includes(human) && role
    ? { human: human as HumanId, role: role as Role }
    : undefined;
}

/** Emscripten throws numbers (pointers) or Errors; turn either into text. */
function errorText(mj: Mujoco, e: unknown): string {
  if (e instanceof Error) return e.message;
  const withMsg = mj as unknown as { getExceptionMessage?: (p: unknown) => [string, string] };
  if (typeof e === 'number' && withMsg.getExceptionMessage) return withMsg.getExceptionMessage(e).join(': ');
  return String(e);
}

// The model's lookup tables, read once when a Sim is made: bodies and actuators by name, each body's and geom's
// human and role, the address arrays the per-step reads index, and the geoms' static description for the renderer.
import type { MjModel } from '@mujoco/mujoco';
import { HUMANS, type HumanId, type Role } from '../body/roles';
import type { Mujoco } from './load-mujoco';

export interface BodyRef {
  human: HumanId;
  role: Role;
}

/** A geom as the renderer draws it. */
export interface GeomInfo {
  type: number;
  size: Float64Array;
  rgba: Float32Array;
  body: BodyRef | undefined;
  name: string;
}

export class ModelIndex {
  readonly bodyMassKg: Float64Array;
  /** Each body's tree root (cvel's velocities are taken at the root's subtree centre of mass). */
  readonly rootId: Int32Array;
  /** Each human's bodies, for its centre-of-mass velocity. */
  readonly humanBodies: Record<HumanId, number[]> = { vh: [], avatar: [] };
  /** The human body each geom belongs to (undefined: the floor). */
  readonly geomRefs: (BodyRef | undefined)[] = [];
  /** Each actuator's joint: its qpos and dof addresses. */
  readonly actuatorQposAdr: Int32Array;
  readonly actuatorDofAdr: Int32Array;
  private readonly bodyIds = new Map<string, number>();
  private readonly actuatorIds = new Map<string, number>();
  private readonly massKg: Record<HumanId, number>;

  constructor(
    private readonly mj: Mujoco,
    private readonly model: MjModel,
  ) {
    const m = model;
    this.bodyMassKg = Float64Array.from(m.body_mass as Float64Array);
    this.rootId = Int32Array.from(m.body_rootid as Int32Array);
    const bodyObj = mj.mjtObj.mjOBJ_BODY.value;
    const bodyRefs: (BodyRef | undefined)[] = [];
    for (let b = 0; b < m.nbody; b++) {
      const name = mj.mj_id2name(m, bodyObj, b);
      const ref = parseBodyName(name);
      bodyRefs.push(ref);
      if (ref) {
        this.bodyIds.set(name, b);
        this.humanBodies[ref.human].push(b);
      }
    }
    const geomBody = m.geom_bodyid as Int32Array;
    for (let g = 0; g < m.ngeom; g++) this.geomRefs.push(bodyRefs[geomBody[g]]);
    const actObj = mj.mjtObj.mjOBJ_ACTUATOR.value;
    for (let a = 0; a < m.nu; a++) this.actuatorIds.set(mj.mj_id2name(m, actObj, a), a);
    const trn = m.actuator_trnid as Int32Array;
    const qadr = m.jnt_qposadr as Int32Array;
    this.actuatorQposAdr = Int32Array.from({ length: m.nu }, (_, a) => qadr[trn[2 * a]]);
    const dadr = m.jnt_dofadr as Int32Array;
    this.actuatorDofAdr = Int32Array.from({ length: m.nu }, (_, a) => dadr[trn[2 * a]]);
    const subtreeMass = m.body_subtreemass as Float64Array;
    this.massKg = { vh: subtreeMass[this.bodyId('vh', 'waist')], avatar: subtreeMass[this.bodyId('avatar', 'waist')] };
  }

  bodyId(human: HumanId, role: Role): number {
    const id = this.bodyIds.get(`${human}/${role}`);
    if (id === undefined) throw new Error(`no body ${human}/${role} in this model`);
    return id;
  }

  /** Mass of the human's whole body (the kinematic tree under its waist), kg. */
  humanMassKg(human: HumanId): number {
    return this.massKg[human];
  }

  actuatorId(name: string): number {
    const id = this.actuatorIds.get(name);
    if (id === undefined) throw new Error(`no actuator ${name} in this model`);
    return id;
  }

  /** Every geom's static description, copied out. */
  geoms(): GeomInfo[] {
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
        body: this.geomRefs[g],
        name: this.mj.mj_id2name(m, geomObj, g),
      });
    }
    return out;
  }
}

/** The MJCF generator names each human body `human/role` (roles.ts's bodyName); the world body is neither human's. */
function parseBodyName(name: string): BodyRef | undefined {
  const [human, role] = name.split('/');
  return (HUMANS as readonly string[]).includes(human) && role
    ? { human: human as HumanId, role: role as Role }
    : undefined;
}

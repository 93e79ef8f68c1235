// The contacts between the two humans after a step: which bodies touch, where, and with what force (contacts with
// the floor, or within one human, are left out).
import type { MjContact, MjData, MjModel } from '@mujoco/mujoco';
import type { Role } from '../body/roles';
import type { Mujoco } from './load-mujoco';
import type { BodyRef } from './model-index';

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

export class ContactReader {
  /** mj_contactForce's output: the force and torque in the contact frame. */
  private readonly forceBuffer: InstanceType<Mujoco['DoubleBuffer']>;

  constructor(
    private readonly mj: Mujoco,
    private readonly model: MjModel,
    private readonly data: MjData,
    private readonly geomRefs: readonly (BodyRef | undefined)[],
  ) {
    this.forceBuffer = new mj.DoubleBuffer(6);
  }

  /** The cross-human contacts of mjData's current contact list. */
  read(): HumanContact[] {
    const contacts: HumanContact[] = [];
    this.eachHumanPair((c, i, a, b) => {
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
      contacts.push({
        vhRole: vhRef.role,
        avatarRole: avRef.role,
        pos: [p[0], p[1], p[2]],
        normalForceN: f[0],
        forceOnAvatarN: world,
      });
    });
    return contacts;
  }

  /** The avatar's bodies in mjData's current contact list touching the VH (no forces: after mj_step1 there are none yet). */
  avatarRolesTouching(): Set<Role> {
    const roles = new Set<Role>();
    this.eachHumanPair((_c, _i, a, b) => roles.add(a.human === 'avatar' ? a.role : b.role));
    return roles;
  }

  /** Each contact of mjData's list between the two humans, with its index and both geoms' bodies; every copy freed. */
  private eachHumanPair(visit: (c: MjContact, i: number, a: BodyRef, b: BodyRef) => void): void {
    if (this.data.ncon === 0) return;
    const vec = this.data.contact;
    try {
      const n = vec.size();
      for (let i = 0; i < n; i++) {
        const c = vec.get(i);
        if (!c) continue;
        try {
          const a = this.geomRefs[c.geom1];
          const b = this.geomRefs[c.geom2];
          if (a && b && a.human !== b.human) visit(c, i, a, b);
        } finally {
          c.delete();
        }
      }
    } finally {
      vec.delete();
    }
  }

  dispose(): void {
    this.forceBuffer.delete();
  }
}

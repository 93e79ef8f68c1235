// The contacts between the two humans after a step: which bodies touch, where, and with what force (contacts with
// the floor, or within one human, are left out).
import type { MjData, MjModel } from '@mujoco/mujoco';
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

/** A cross-human contact of the current list, as the scan found it (its force comes after mj_step2). */
interface HumanPair {
  index: number;
  vhRole: Role;
  avatarRole: Role;
  /** +1 when geom1 is the VH's (the contact frame's normal points from geom1 to geom2). */
  sign: 1 | -1;
  pos: [number, number, number];
  frame: Float64Array;
}

/**
 * Reads mjData's contact list once a step, after mj_step1 has found it (scan), and the forces of its cross-human
 * pairs after mj_step2 has solved them (read): mj_step2 does not collide again, so the list is the same. Each read
 * of the list copies every contact out of the WASM heap, most of them the feet's on the floor.
 */
export class ContactReader {
  /** mj_contactForce's output: the force and torque in the contact frame. */
  private readonly forceBuffer: InstanceType<Mujoco['DoubleBuffer']>;
  private pairs: HumanPair[] = [];

  constructor(
    private readonly mj: Mujoco,
    private readonly model: MjModel,
    private readonly data: MjData,
    private readonly geomRefs: readonly (BodyRef | undefined)[],
  ) {
    this.forceBuffer = new mj.DoubleBuffer(6);
  }

  /** Find the cross-human pairs of mjData's current contact list (after mj_step1); every copy freed. */
  scan(): void {
    this.pairs = [];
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
          if (a && b && a.human !== b.human) {
            const p = c.pos as Float64Array;
            const [vh, avatar] = a.human === 'vh' ? [a, b] : [b, a];
            this.pairs.push({
              index: i,
              vhRole: vh.role,
              avatarRole: avatar.role,
              sign: a.human === 'vh' ? 1 : -1,
              pos: [p[0], p[1], p[2]],
              frame: Float64Array.from(c.frame as Float64Array),
            });
          }
        } finally {
          c.delete();
        }
      }
    } finally {
      vec.delete();
    }
  }

  /** The avatar's bodies touching the VH in the scanned list (no forces: after mj_step1 there are none yet). */
  avatarRolesTouching(): Set<Role> {
    return new Set(this.pairs.map((p) => p.avatarRole));
  }

  /** The scanned pairs with the forces mj_step2 found for them. */
  read(): HumanContact[] {
    const ncon = this.data.ncon;
    return this.pairs
      .filter((pair) => pair.index < ncon)
      .map((pair) => {
        this.mj.mj_contactForce(this.model, this.data, pair.index, this.forceBuffer);
        const f = this.forceBuffer.GetView() as Float64Array;
        // Rows of frame are the contact axes (normal first); the force in that frame is what geom1 exerts on geom2.
        const fr = pair.frame;
        const world = [0, 1, 2].map((k) => pair.sign * (f[0] * fr[k] + f[1] * fr[3 + k] + f[2] * fr[6 + k])) as [
          number,
          number,
          number,
        ];
        return {
          vhRole: pair.vhRole,
          avatarRole: pair.avatarRole,
          pos: pair.pos,
          normalForceN: f[0],
          forceOnAvatarN: world,
        };
      });
  }

  dispose(): void {
    this.forceBuffer.delete();
  }
}

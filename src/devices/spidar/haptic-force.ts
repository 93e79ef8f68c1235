// The force the SPIDAR-H shows on each of the user's hands (paper 2.4, as the original implementation):
// the contact force on that avatar hand plus a tenth of the contact force on the avatar's torso, limited
// to a maximum (4 N by default), never NaN. World frame; calibration.ts turns it into the device frame.
import type { Role, Side } from '../../body/roles';
import { add, scale, type Vec3 } from '../../math/vec';

/** Share of the torso's contact force added to each hand's. */
export const TORSO_FORCE_SHARE = 0.1;
const TORSO_ROLES: ReadonlySet<Role> = new Set<Role>(['chest', 'waist', 'head']);
const HAND_ROLES: Partial<Record<Role, Side>> = { left_hand: 'left', right_hand: 'right' };

export interface ContactForce {
  avatarRole: Role;
  /** The force the VH exerts on the avatar's body, world frame, N. */
  forceOnAvatarN: readonly number[];
}

export interface HapticForce {
  forceN: Vec3;
  /** The contact force was larger than the maximum and was scaled down to it. */
  clamped: boolean;
}

const ZERO: Vec3 = [0, 0, 0];
const finite = (f: readonly number[]) => f.length === 3 && f.every(Number.isFinite);

/** Scale a force down to maxN if it is longer; a non-finite force (or maximum) gives zero. */
export function limitForce(f: Vec3, maxN: number): HapticForce {
  if (!finite(f) || !(maxN >= 0) || !Number.isFinite(maxN)) return { forceN: ZERO, clamped: false };
  const n = Math.hypot(f[0], f[1], f[2]);
  return n > maxN ? { forceN: scale(f, maxN / n), clamped: true } : { forceN: f, clamped: false };
}

/** Both hands' forces from one Sim α step's contacts. Non-finite contact forces are left out. */
export function hapticForces(contacts: readonly ContactForce[], maxN: number): Record<Side, HapticForce> {
  let torso = ZERO;
  const hands: Record<Side, Vec3> = { left: ZERO, right: ZERO };
  for (const c of contacts) {
    if (!finite(c.forceOnAvatarN)) continue;
    const f: Vec3 = [c.forceOnAvatarN[0], c.forceOnAvatarN[1], c.forceOnAvatarN[2]];
    const side = HAND_ROLES[c.avatarRole];
    if (side) hands[side] = add(hands[side], f);
    else if (TORSO_ROLES.has(c.avatarRole)) torso = add(torso, f);
  }
  const share = scale(torso, TORSO_FORCE_SHARE);
  return { left: limitForce(add(hands.left, share), maxN), right: limitForce(add(hands.right, share), maxN) };
}

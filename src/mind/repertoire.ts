// The reaction repertoire beyond Table 1 (ours): which body move and which arm move answer a ①, by the predicted
// time to contact and the region, and the two new target motions, step back and parry, as pure functions.
import type { Role } from '../body/roles';
import { add, dot, norm, scale, sub, type Vec3 } from '../math/vec';
import type { MindParams } from './params';

export type BodyMove = 'dodge' | 'step back';
export type ArmMove = 'block' | 'parry';

/** A parry answers a punch whose hand moves within this angle of its line to the contact (a straight punch), rad. */
export const PARRY_MAX_ANGLE_RAD = Math.PI / 6;

/**
 * The repertoire's choice: a ① at the chest, or one on a new target (a punch that changed its aim), is answered by
 * stepping back; a straight punch at the head with time to meet it is parried; otherwise Table 1's dodge and
 * block. A slip for a punch that switched sides moves into its new line, and has no time to turn. The 20 kg chest cannot
 * lean out of a fast punch's way in time (mouse click-punches at the chest landed 5 times in 10 with the lean),
 * while the whole body carried back by the pelvis hold takes it out of reach. The paper's repertoire is dodge and
 * block only.
 */
export function chooseMoves(
  region: Role,
  timeToContactS: number,
  straight: boolean,
  retargeted: boolean,
  p: Pick<MindParams, 'repertoire' | 'parryMinTimeS'>,
): { body: BodyMove; arm: ArmMove } {
  const full = p.repertoire === 'full';
  return {
    body: full && (region === 'chest' || retargeted) ? 'step back' : 'dodge',
    arm: full && region === 'head' && straight && timeToContactS >= p.parryMinTimeS ? 'parry' : 'block',
  };
}

/** Whether a hand at a moving with velocity v comes straight at the contact point c. */
export function isStraightPunch(a: Vec3, v: Vec3, c: Vec3): boolean {
  const line = sub(c, a);
  const denom = norm(line) * norm(v);
  return denom > 0 && dot(line, v) / denom >= Math.cos(PARRY_MAX_ANGLE_RAD);
}

/** The horizontal unit vector of a → c (the punch's direction on the floor); [0, 0, 0] for a vertical punch. */
function horizontalDirection(a: Vec3, c: Vec3): Vec3 {
  const d: Vec3 = [c[0] - a[0], c[1] - a[1], 0];
  const n = norm(d);
  return n > 0 ? scale(d, 1 / n) : [0, 0, 0];
}

/** Step back: the body (waist, chest and head alike) moves distanceM along the punch's horizontal direction. */
export function stepBackShift(a: Vec3, c: Vec3, distanceM: number): Vec3 {
  return scale(horizontalDirection(a, c), distanceM);
}

/**
 * Parry: the hand meets the punch line at i = a + s(c − a) (the guard's p′) and carries on across it by sweepM,
 * horizontally, in the direction it crossed from, so the fist is pushed aside rather than met head-on.
 */
export function parryTarget(a: Vec3, c: Vec3, vhHand: Vec3, s: number, sweepM: number): Vec3 {
  const i = add(a, scale(sub(c, a), s));
  const f = horizontalDirection(a, c);
  let across: Vec3 = [-f[1], f[0], 0];
  if (dot(across, sub(i, vhHand)) < 0) across = scale(across, -1);
  return add(i, scale(across, sweepM));
}

// Role names of the bodies of one human, as used by the controllers, the mind and the automation API.
import type { JointName, LinkName } from './params';

export type Side = 'left' | 'right';
export const SIDES: readonly Side[] = ['left', 'right'];
export type HumanId = 'vh' | 'avatar';
export const HUMANS: readonly HumanId[] = ['vh', 'avatar'];

export const CENTRAL_ROLES = ['waist', 'chest', 'head'] as const;
export const ARM_LINKS = ['upper_arm', 'forearm', 'hand'] as const;
export const LEG_LINKS = ['thigh', 'shank', 'foot', 'toe'] as const;

export type Role =
  (typeof CENTRAL_ROLES)[number] | `${Side}_${(typeof ARM_LINKS)[number] | (typeof LEG_LINKS)[number]}`;

/** Bodies of one human in tree order (parents first). */
export function humanRoles(upperBody: boolean): Role[] {
  const roles: Role[] = [...CENTRAL_ROLES];
  for (const side of SIDES) for (const l of ARM_LINKS) roles.push(`${side}_${l}`);
  if (!upperBody) for (const side of SIDES) for (const l of LEG_LINKS) roles.push(`${side}_${l}`);
  return roles;
}

/** The paper's link (Table 2 row) a role is built from. */
export function linkOfRole(role: Role): LinkName {
  return role.replace(/^(left|right)_/, '') as LinkName;
}

export function hand(side: Side): Role {
  return `${side}_hand`;
}

/** MJCF name of a human's body: `vh/left_hand`. */
export function bodyName(human: HumanId, role: Role): string {
  return `${human}/${role}`;
}

/** MJCF name of one hinge: `vh/left_shoulder_flexion`. */
export function jointName(human: HumanId, joint: JointName, dof: string, side?: Side): string {
  return `${human}/${side ? `${side}_` : ''}${joint}_${dof}`;
}

// The round's score and the touches the page shows and plays: a user punch ends landed (its fist touched the VH's
// head or chest), blocked (it touched only the VH's arms) or dodged (it touched nothing); a VH fist on the
// avatar's head or chest lands on you.
import type { Role, Side } from '../body/roles';
import type { HumanContact } from '../physics/sim';

export type PunchOutcome = 'landed' | 'blocked' | 'dodged';

export interface Score {
  landed: number;
  /** The VH's attacks, each counted once as it strikes. */
  vhAttacks: number;
  /** The VH's attacks that landed on you (its fist touched your head or chest), each counted once. */
  landedOnYou: number;
  blocked: number;
  dodged: number;
  /** Touches shown and played so far (each begun touch of touchOf). */
  feedback: number;
}

export const EMPTY_SCORE: Readonly<Score> = {
  landed: 0,
  vhAttacks: 0,
  landedOnYou: 0,
  blocked: 0,
  dodged: 0,
  feedback: 0,
};

/** A new touch the page shows: where, and what it means. */
export interface Touch {
  kind: 'landed' | 'blocked' | 'on you';
  vhRole: Role;
  avatarRole: Role;
  pos: [number, number, number];
}

const isTarget = (r: Role) => r === 'head' || r === 'chest';
const isFist = (r: Role) => r === 'left_hand' || r === 'right_hand';
const isArm = (r: Role) => r.endsWith('_hand') || r.endsWith('_forearm') || r.endsWith('_upper_arm');

/** A user punch's outcome from the VH bodies its fist touched. */
export function punchOutcome(touched: ReadonlySet<Role>): PunchOutcome {
  if ([...touched].some(isTarget)) return 'landed';
  return touched.size ? 'blocked' : 'dodged';
}

/**
 * What a contact that has just begun means, if anything: a fist on a head or chest, or on a guarding arm. A VH fist
 * on you means something only while that arm attacks (`attacking`): a fallen VH lying against you, or its guard
 * brushing your head, is no punch.
 */
export function touchOf(c: HumanContact, attacking: (arm: Side) => boolean = () => true): Touch | undefined {
  const at = { vhRole: c.vhRole, avatarRole: c.avatarRole, pos: c.pos };
  if (isFist(c.avatarRole) && isTarget(c.vhRole)) return { kind: 'landed', ...at };
  const vhFist = vhFistOf(c);
  if (vhFist && isTarget(c.avatarRole)) return attacking(vhFist) ? { kind: 'on you', ...at } : undefined;
  if (isFist(c.avatarRole) && isArm(c.vhRole)) return { kind: 'blocked', ...at };
  return undefined;
}

const fistSide = (r: Role): Side | undefined => (r === 'left_hand' ? 'left' : r === 'right_hand' ? 'right' : undefined);

/** Which of the avatar's fists a contact is of, if any. */
export const userFistOf = (c: HumanContact): Side | undefined => fistSide(c.avatarRole);
/** The VH's fist in a contact, if one of its bodies is a fist. */
export const vhFistOf = (c: HumanContact): Side | undefined => fistSide(c.vhRole);

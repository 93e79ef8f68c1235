// Target-action state machines (paper 3.5, Fig. 9; our reading in docs/design-notes.md §4.4): body {wait, dodge},
// each arm {wait, attack, guard}, never both arms attacking. docs/state-machine.md is the full table,
// and a test checks this code against every row of it.
import type { Side } from '../body/roles';
import type { Pattern } from './classify';

export type BodyState = 'wait' | 'dodge';
export type ArmState = 'wait' | 'attack' | 'guard';

export interface ActionState {
  body: BodyState;
  left: ArmState;
  right: ArmState;
}

export type ActionEvent =
  /**
   * The decision contact of a prediction; preferredGuard = the arm better placed to intercept; blockArm (ours,
   * for a ③) = the VH arm the user's hand meets.
   */
  | { kind: 'decision'; pattern: Pattern; preferredGuard: Side; blockArm?: Side }
  /** A part's reach finished or was abandoned. */
  | { kind: 'done'; part: 'body' | Side }
  /** A spontaneous attack with this arm. */
  | { kind: 'attack'; arm: Side }
  /** The threat being answered is over (ours: a feint stopped short): dodge and guards end. */
  | { kind: 'over' };

export const WAITING: ActionState = { body: 'wait', left: 'wait', right: 'wait' };

/** Whether the VH is answering a threat: dodging or guarding. */
export const reacting = (s: ActionState): boolean => s.body === 'dodge' || s.left === 'guard' || s.right === 'guard';

const other = (s: Side): Side => (s === 'left' ? 'right' : 'left');

export function transition(s: ActionState, e: ActionEvent): ActionState {
  switch (e.kind) {
    case 'decision': {
      // ③ on a waiting arm (ours): the fist will meet that arm, so it guards (and braces) where it is.
      if (e.pattern === 3 && e.blockArm && s[e.blockArm] === 'wait') return { ...s, [e.blockArm]: 'guard' };
      // ② ③ keep going (the VH's attack or guard works); ④ ⑤ are low: nothing changes.
      if (e.pattern !== 1) return s;
      // ① the user's attack would hit: dodge, give up an attack, guard with the free (or better placed) arm.
      const free = (['left', 'right'] as const).filter((a) => s[a] !== 'attack');
      const guard = free.length === 1 ? free[0] : e.preferredGuard;
      const next: ActionState = { body: 'dodge', left: 'wait', right: 'wait' };
      next[guard] = 'guard';
      return next;
    }
    case 'done':
      return e.part === 'body' ? { ...s, body: 'wait' } : { ...s, [e.part]: 'wait' };
    case 'attack':
      if (s.body !== 'wait' || s[e.arm] !== 'wait' || s[other(e.arm)] === 'attack') return s;
      return { ...s, [e.arm]: 'attack' };
    case 'over': {
      const calm = (a: ArmState): ArmState => (a === 'guard' ? 'wait' : a);
      return { body: 'wait', left: calm(s.left), right: calm(s.right) };
    }
  }
}

// Contact classification (paper 3.4, Fig. 8; docs/design-notes.md §4.3). Pairs are (VH body, user body).
import type { Role } from '../body/roles';

/** ① user's attack hits, ② VH's attack hits, ③ VH guards the user's attack, ④ user guards the VH's attack, ⑤ other. */
export type Pattern = 1 | 2 | 3 | 4 | 5;
export type Importance = 'high' | 'medium' | 'low';

export const IMPORTANCE_RANK: Record<Importance, number> = { high: 2, medium: 1, low: 0 };
export const PATTERN_GLYPH: Record<Pattern, string> = { 1: '①', 2: '②', 3: '③', 4: '④', 5: '⑤' };

const isHand = (r: Role) => r.endsWith('_hand');
const isForearm = (r: Role) => r.endsWith('_forearm');
const isTorsoTarget = (r: Role) => r === 'head' || r === 'chest';

export function classifyContact(vh: Role, user: Role): { pattern: Pattern; importance: Importance } {
  if (isTorsoTarget(vh) && isHand(user)) return { pattern: 1, importance: 'high' };
  if (isHand(vh) && isTorsoTarget(user)) return { pattern: 2, importance: 'medium' };
  if ((isHand(vh) || isForearm(vh)) && isHand(user)) return { pattern: 3, importance: 'medium' };
  if (isHand(vh) && isForearm(user)) return { pattern: 4, importance: 'low' };
  return { pattern: 5, importance: 'low' };
}

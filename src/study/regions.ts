// The legibility study's attacks (paper 4.3): the avatar punches one of four regions of the VH with either arm.
import { SIDES, type Side } from '../body/roles';

export type RegionPart = 'head' | 'chest';
/** A region of the VH; left and right are the VH's own (its +y is its left). */
export type Region = `${RegionPart}-${Side}`;

/** The paper's order (Fig. 17, 18): 左頭, 右頭, 左胸, 右胸. Matrices index rows and columns by it. */
export const REGIONS: readonly Region[] = ['head-left', 'head-right', 'chest-left', 'chest-right'];

/** One of the 8 attacks: a region of the VH and the avatar's attacking arm (the avatar's own left or right). */
export interface Attack {
  region: Region;
  arm: Side;
}

export const ATTACKS: readonly Attack[] = REGIONS.flatMap((region) => SIDES.map((arm) => ({ region, arm })));

export const regionPart = (r: Region): RegionPart => (r.startsWith('head') ? 'head' : 'chest');
export const regionSide = (r: Region): Side => (r.endsWith('left') ? 'left' : 'right');
export const regionOf = (part: RegionPart, side: Side): Region => `${part}-${side}`;
export const regionIndex = (r: Region): number => REGIONS.indexOf(r);
export const isRegion = (x: unknown): x is Region => REGIONS.includes(x as Region);
export const isSide = (x: unknown): x is Side => SIDES.includes(x as Side);
export const sameAttack = (a: Attack, b: Attack): boolean => a.region === b.region && a.arm === b.arm;

/** The text form of an attack, in CSV and clip ids: region, slash, the arm (`head-left/right-arm`). */
export const attackKey = (a: Attack): string => `${a.region}/${a.arm}-arm`;

export function parseAttackKey(key: string): Attack | undefined {
  const m = /^([a-z]+-[a-z]+)\/([a-z]+)-arm$/.exec(key);
  return m && isRegion(m[1]) && isSide(m[2]) ? { region: m[1], arm: m[2] } : undefined;
}

import { describe, expect, it } from 'vitest';
import { ATTACKS, REGIONS, attackKey, parseAttackKey, regionIndex, regionOf, regionPart, regionSide } from './regions';

describe('regions and attacks', () => {
  it('are the paper order 左頭, 右頭, 左胸, 右胸, and 4 regions × 2 arms', () => {
    expect(REGIONS).toEqual(['head-left', 'head-right', 'chest-left', 'chest-right']);
    expect(ATTACKS).toHaveLength(8);
    expect(new Set(ATTACKS.map(attackKey)).size).toBe(8);
    for (const r of REGIONS) {
      expect(regionOf(regionPart(r), regionSide(r))).toBe(r);
      expect(REGIONS[regionIndex(r)]).toBe(r);
    }
  });
  it('write an attack as region/arm and read it back', () => {
    expect(attackKey({ region: 'head-left', arm: 'right' })).toBe('head-left/right-arm');
    for (const a of ATTACKS) expect(parseAttackKey(attackKey(a))).toEqual(a);
    for (const bad of ['head-up/left-arm', 'head-left/left', 'head-left', 'chest-right/both-arm', ''])
      expect(parseAttackKey(bad)).toBeUndefined();
  });
});

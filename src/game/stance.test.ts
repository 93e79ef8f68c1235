import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../math/vec';
import { Stance } from './stance';

const guard = { head: { pos: [0, 0, 1.5] as Vec3, reachM: 0.15 }, chest: { pos: [0, 0, 1.1] as Vec3, reachM: 0.2 } };
const DT = 0.001;
const run = (s: Stance, chest: Vec3, seconds: number) => {
  for (let i = 0; i < Math.round(seconds / DT); i++) s.follow(chest, DT);
};

describe('the VH’s stance', () => {
  it('follows a VH that stepped away, within a few seconds, horizontally only', () => {
    const s = new Stance(guard);
    run(s, [-0.3, 0.1, 1.0], 4);
    expect(s.targets.chest.pos[0]).toBeCloseTo(-0.3, 1);
    expect(s.targets.head.pos[1]).toBeCloseTo(0.1, 1);
    expect(s.targets.head.pos[2]).toBe(1.5);
    expect(s.targets.chest.reachM).toBe(0.2);
    expect(s.guardChest).toEqual([0, 0, 1.1]);
    s.reset();
    expect(s.targets).toEqual(guard);
  });

  it('moves little for a dodge of 0.25 s that comes back', () => {
    const s = new Stance(guard);
    run(s, [0, 0.25, 1.1], 0.25);
    run(s, [0, 0, 1.1], 0.25);
    expect(Math.abs(s.targets.head.pos[1])).toBeLessThan(0.06);
  });
});

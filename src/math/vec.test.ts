import { describe, expect, it } from 'vitest';
import { boxLowestZ, clampNorm } from './vec';

describe('clampNorm', () => {
  it('keeps a short vector and shortens a long one to the limit', () => {
    expect(clampNorm([3, 4, 0], 10)).toEqual([3, 4, 0]);
    const c = clampNorm([30, 40, 0], 10);
    expect(c[0]).toBeCloseTo(6, 12);
    expect(c[1]).toBeCloseTo(8, 12);
  });
  it('stays finite, at the limit, for a finite vector whose square overflows', () => {
    const c = clampNorm([1e300, -1e300, 0], 250);
    expect(c.every(Number.isFinite)).toBe(true);
    expect(Math.hypot(...c)).toBeCloseTo(250, 9);
    expect(c[0]).toBeGreaterThan(0);
  });
});

describe('boxLowestZ', () => {
  it('is the centre less the half height, level, and the lowest corner, tipped', () => {
    expect(boxLowestZ([0, 0, 1], [1, 0, 0, 0], [0.1, 0.05, 0.02])).toBeCloseTo(0.98, 12);
    // Pitched 90° about y: the box's x half axis points down.
    const q = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
    expect(boxLowestZ([0, 0, 1], q, [0.1, 0.05, 0.02])).toBeCloseTo(0.9, 12);
    // Pitched 30°: the toe corner 0.1·sin 30° + 0.02·cos 30° below the centre.
    const a = Math.PI / 12;
    const q30 = [Math.cos(a), 0, Math.sin(a), 0];
    expect(boxLowestZ([0, 0, 1], q30, [0.1, 0.05, 0.02])).toBeCloseTo(1 - 0.05 - 0.02 * Math.cos(2 * a), 12);
  });
});

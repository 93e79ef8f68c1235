import { describe, expect, it } from 'vitest';
import { clampNorm } from './vec';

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

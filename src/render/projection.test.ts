import { describe, expect, it } from 'vitest';
import { offAxisFrustum } from './projection';

describe('life-size off-axis projection', () => {
  const screen = { widthM: 1.6, heightM: 1.2, bottomM: 0.5, distanceM: 1.0 };
  it('passes through the screen edges, scaled to the near plane', () => {
    const f = offAxisFrustum(screen, 0, 1.5, 0.1);
    expect(f.left).toBeCloseTo(-0.08, 12);
    expect(f.right).toBeCloseTo(0.08, 12);
    expect(f.bottom).toBeCloseTo(-0.1, 12);
    expect(f.top).toBeCloseTo(0.02, 12);
  });
  it('shifts opposite to the eye, so the world stays put on the screen', () => {
    const centred = offAxisFrustum(screen, 0, 1.1, 1);
    const moved = offAxisFrustum(screen, 0.2, 1.1, 1);
    expect(moved.left - centred.left).toBeCloseTo(-0.2, 12);
    expect(moved.right - moved.left).toBeCloseTo(screen.widthM, 12);
  });
});

import { describe, expect, it } from 'vitest';
import { AdaptiveQuality, MIN_PIXEL_RATIO } from './adaptive-quality';

describe('adaptive quality', () => {
  it('lowers the pixel ratio, then the shadows, while frames are over budget', () => {
    const a = new AdaptiveQuality(2, true);
    let q = a.frame(100, 12);
    expect(q.pixelRatio).toBeCloseTo(1.6, 12);
    for (let i = 0; i < 20; i++) q = a.frame(100, 12);
    expect(q.pixelRatio).toBe(MIN_PIXEL_RATIO);
    expect(q.shadows).toBe(false);
  });
  it('brings them back when there is room, shadows first, and holds in between', () => {
    const a = new AdaptiveQuality(1, true);
    for (let i = 0; i < 20; i++) a.frame(100, 12);
    let q = a.quality;
    while (!q.shadows) {
      expect(q.pixelRatio, 'shadows come back first').toBe(MIN_PIXEL_RATIO);
      q = a.frame(2, 12);
    }
    for (let i = 0; i < 40; i++) q = a.frame(2, 12);
    expect(q.pixelRatio).toBe(1);
    // Between half the budget and the budget, nothing changes.
    const held = new AdaptiveQuality(1, false);
    for (let i = 0; i < 5; i++) held.frame(9, 12);
    expect(held.quality).toEqual({ pixelRatio: 1, shadows: false });
  });
});

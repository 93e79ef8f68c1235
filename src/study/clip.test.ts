import { describe, expect, it } from 'vitest';
import { clipId, shownUntilS, type Clip } from './clip';

describe('clip', () => {
  const clip: Clip = {
    id: 'x',
    attack: { region: 'chest-right', arm: 'left' },
    condition: 'reaction',
    seed: 1,
    dtS: 0.1,
    punchStartS: 0.3,
    contactDueS: 0.8,
    frames: [0, 0.5, 1.2].map((t) => ({ t, bodies: {} })),
  };
  it('stops at a share of the punch, or plays whole at 1', () => {
    expect(shownUntilS(clip, 0.6)).toBeCloseTo(0.6, 12);
    expect(shownUntilS(clip, 0.8)).toBeCloseTo(0.7, 12);
    expect(shownUntilS(clip, 1)).toBe(1.2);
  });
  it('names a recording by attack, condition and variation', () => {
    expect(clipId(clip.attack, 'none', 3)).toBe('chest-right/left-arm/none/3');
  });
});

import { describe, expect, it } from 'vitest';
import type { Role } from '../body/roles';
import { seededRandom } from '../math/random';
import type { Vec3 } from '../math/vec';
import type { Clip, ClipFrame } from './clip';
import type { Condition } from './design';
import { clipFeatures, featureRoles, leaveOneOut } from './observer';
import { ATTACKS, attackKey, type Attack, type Region } from './regions';

const REST: Partial<Record<Role, Vec3>> = {
  head: [0, 0, 1.6],
  chest: [0, 0, 1.3],
  left_hand: [0.3, 0.2, 1.4],
  right_hand: [0.3, -0.2, 1.4],
};

/** Where each region's reaction moves which body (a head slip, a chest lean with a raised hand). */
const REACTION: Record<Region, Partial<Record<Role, Vec3>>> = {
  'head-left': { head: [0, -1, 0] },
  'head-right': { head: [0, 1, 0] },
  'chest-left': { chest: [-1, 0, 0], left_hand: [0, 0, 1] },
  'chest-right': { chest: [-1, 0, 0], right_hand: [0, 0, 1] },
};

/**
 * 1 s at 50 frames/s, the punch from 0.3 s, the fist due at 0.6 s; with reaction the bodies move 5 cm from
 * reactS over 0.3 s; every coordinate has up to ±3 mm of seeded noise.
 */
function clip(attack: Attack, condition: Condition, seed: number, reactS = 0.35, rest = REST): Clip {
  const random = seededRandom(seed);
  const frames: ClipFrame[] = [];
  for (let i = 0; i <= 50; i++) {
    const t = i * 0.02;
    const s = condition === 'reaction' ? 0.05 * Math.min(1, Math.max(0, (t - reactS) / 0.3)) : 0;
    const bodies: ClipFrame['bodies'] = {};
    for (const [role, p] of Object.entries(rest) as [Role, Vec3][]) {
      const d = REACTION[attack.region][role] ?? [0, 0, 0];
      const pos = p.map((x, k) => x + s * d[k] + 0.003 * (2 * random() - 1)) as Vec3;
      bodies[role] = { pos, quat: [1, 0, 0, 0] };
    }
    frames.push({ t, bodies });
  }
  return {
    id: `${attackKey(attack)}/${condition}/${seed}`,
    attack,
    condition,
    seed,
    dtS: 0.02,
    punchStartS: 0.3,
    contactDueS: 0.6,
    frames,
  };
}

const library = (reactS?: number) =>
  (['reaction', 'none'] as const).flatMap((condition) =>
    ATTACKS.flatMap((a, i) => Array.from({ length: 5 }, (_, v) => clip(a, condition, 100 * i + v, reactS))),
  );

describe('automated observer: features', () => {
  it('are each body’s visible displacement from the window start at 1/4, 1/2, 3/4 and the end of the window', () => {
    const c = clip(ATTACKS[0], 'none', 1);
    for (const f of c.frames) f.bodies.head!.pos = [0.1 * f.t, 0, 1.6];
    const whole = clipFeatures(c, 'whole');
    expect(whole).toHaveLength(4 * 4 * 3);
    // Each shrunk by VISIBLE_MOTION_M (5 mm).
    expect(whole.slice(0, 12).map((x) => +x.toFixed(9))).toEqual([0.02, 0, 0, 0.045, 0, 0, 0.07, 0, 0, 0.095, 0, 0]);
    const anticipation = clipFeatures(c, 'anticipation');
    expect(anticipation[9]).toBeCloseTo(0.025, 9);
    expect(anticipation[0]).toBeCloseTo(0.0025, 9);
    // A sub-millimetre drift is not visible.
    for (const f of c.frames) f.bodies.head!.pos = [1e-4 * f.t, 0, 1.6];
    expect(
      clipFeatures(c, 'whole')
        .slice(0, 12)
        .every((x) => x === 0),
    ).toBe(true);
  });
  it('read the forearms when every clip has them, and need the head, chest and hands', () => {
    const arms = { ...REST, left_forearm: [0.2, 0.2, 1.3] as Vec3, right_forearm: [0.2, -0.2, 1.3] as Vec3 };
    const withArms = clip(ATTACKS[0], 'reaction', 1, 0.35, arms);
    expect(clipFeatures(withArms, 'whole')).toHaveLength(6 * 4 * 3);
    expect(featureRoles([withArms, clip(ATTACKS[1], 'reaction', 2)])).not.toContain('left_forearm');
    const { head: _, ...headless } = REST;
    expect(() => featureRoles([clip(ATTACKS[0], 'reaction', 1, 0.35, headless)])).toThrow(/head/);
  });
});

describe('automated observer: leave-one-out', () => {
  it('tells the regions apart when each moves the VH its own way, and not when the motion is the same', () => {
    const [reaction, none] = leaveOneOut(library(), 'whole');
    expect(reaction.condition).toBe('reaction');
    expect(reaction.clips).toBe(40);
    expect(reaction.accuracy).toBeGreaterThanOrEqual(0.95);
    expect(reaction.matrix.answersPerRow).toEqual([10, 10, 10, 10]);
    expect(none.condition).toBe('none');
    expect(none.accuracy).toBeLessThanOrEqual(0.5);
    expect(none.matrix.counts.flat().reduce((s, c) => s + c, 0)).toBe(40);
  });
  it('in the anticipation window sees only what moves before the fist is due', () => {
    const late = library(0.65).filter((c) => c.condition === 'reaction');
    const [whole] = leaveOneOut(late, 'whole');
    const [anticipation] = leaveOneOut(late, 'anticipation');
    expect(whole.accuracy).toBeGreaterThanOrEqual(0.95);
    expect(anticipation.accuracy).toBeLessThanOrEqual(0.5);
    expect(leaveOneOut(library(), 'anticipation')[0].accuracy).toBeGreaterThanOrEqual(0.95);
  });
  it('is deterministic', () => {
    expect(leaveOneOut(library(), 'whole')).toEqual(leaveOneOut(library(), 'whole'));
  });
  it('needs two clips of a condition', () => {
    expect(() => leaveOneOut([clip(ATTACKS[0], 'none', 1)], 'whole')).toThrow(/at least 2 clips of condition none/);
  });
});

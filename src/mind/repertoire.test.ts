import { describe, expect, it } from 'vitest';
import { dist, dot, sub, type Vec3 } from '../math/vec';
import { DEFAULT_MIND_PARAMS } from './params';
import { chooseMoves, isStraightPunch, parryTarget, stepBackShift } from './repertoire';

const p = DEFAULT_MIND_PARAMS;

describe('the reaction repertoire (ours)', () => {
  it('chooses by the region, the time to contact and a change of target', () => {
    expect(chooseMoves('head', 0.05, true, false, p)).toEqual({ body: 'dodge', arm: 'block' });
    expect(chooseMoves('head', p.parryMinTimeS, true, false, p)).toEqual({ body: 'dodge', arm: 'parry' });
    expect(chooseMoves('head', p.parryMinTimeS, false, false, p)).toEqual({ body: 'dodge', arm: 'block' });
    expect(chooseMoves('chest', 0.05, true, false, p)).toEqual({ body: 'step back', arm: 'block' });
    expect(chooseMoves('head', 1, true, false, p)).toEqual({ body: 'dodge', arm: 'parry' });
    expect(chooseMoves('head', 0.05, true, true, p)).toEqual({ body: 'step back', arm: 'block' });
    expect(chooseMoves('chest', 1, true, false, { ...p, repertoire: 'paper' })).toEqual({
      body: 'dodge',
      arm: 'block',
    });
    expect(chooseMoves('head', 1, true, false, { ...p, repertoire: 'paper' })).toEqual({ body: 'dodge', arm: 'block' });
  });
  it('calls a punch straight when the hand moves within 30° of its line to the contact', () => {
    const a: Vec3 = [0, 0, 1.5];
    const c: Vec3 = [0.6, 0, 1.5];
    expect(isStraightPunch(a, [3, 0.5, 0], c)).toBe(true);
    expect(isStraightPunch(a, [1, 1, 0], c)).toBe(false);
    expect(isStraightPunch(a, [0, 0, 0], c)).toBe(false);
  });
  it('steps back along the punch, horizontally', () => {
    const s = stepBackShift([0, 0, 1.2], [0.5, 0, 1.6], 0.2);
    expect(s[0]).toBeCloseTo(0.2, 12);
    expect(s[1]).toBeCloseTo(0, 12);
    expect(s[2]).toBe(0);
  });
  it('parries across the punch line from the side the hand is on', () => {
    const a: Vec3 = [0, 0, 1.5];
    const c: Vec3 = [0.6, 0, 1.5];
    const i: Vec3 = [0.36, 0, 1.5];
    const fromLeft = parryTarget(a, c, [0.45, 0.15, 1.4], 0.6, 0.1);
    const fromRight = parryTarget(a, c, [0.45, -0.15, 1.4], 0.6, 0.1);
    expect(dist(fromLeft, i)).toBeCloseTo(0.1, 12);
    // The hand ends on the far side of the line from where it started.
    expect(fromLeft[1]).toBeCloseTo(-0.1, 12);
    expect(fromRight[1]).toBeCloseTo(0.1, 12);
    expect(dot(sub(fromLeft, i), sub(c, a))).toBeCloseTo(0, 12);
  });
});

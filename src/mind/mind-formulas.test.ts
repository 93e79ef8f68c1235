import { describe, expect, it } from 'vitest';
import { humanRoles, type Role } from '../body/roles';
import { classifyContact } from './classify';
import { decisionContact, shouldStopPredicting, type PredictedContact } from './decision';
import { solveLinear } from '../math/linear';
import { evalHandFit, fitHand, fitPolynomial, HandHistory, recencyWeights } from './extrapolate';
import { DEFAULT_MIND_PARAMS, validateMindParams } from './params';
import { seededRandom } from '../math/random';
import { attackTarget, closestOnSegment, dodgeDuration, dodgeTarget, guardDuration, guardTarget } from './targets';
import { attackTrigger } from './trigger';

describe('weighted least-squares extrapolation (appendix B)', () => {
  it('recovers exact polynomials of the fitted degree', () => {
    const xs = Array.from({ length: 10 }, (_, i) => -i * 0.006);
    const poly = (x: number) => 0.3 - 2.5 * x + 40 * x * x - 900 * x ** 3;
    const a = fitPolynomial(xs, xs.map(poly), recencyWeights(10), 3);
    [0.3, -2.5, 40, -900].forEach((c, i) => expect(a[i]).toBeCloseTo(c, 6));
  });
  it('uses the weights w_i = 1 − i/N', () => {
    expect(recencyWeights(4)).toEqual([1, 0.75, 0.5, 0.25]);
    // With a line through noisy points, the weighted normal equations match a direct solution.
    const xs = [0, -1, -2, -3];
    const ys = [1, 0.2, -0.9, -2.2];
    const w = recencyWeights(4);
    const s = (f: (i: number) => number) => xs.reduce((acc, _x, i) => acc + w[i] * f(i), 0);
    const X = [
      [s(() => 1), s((i) => xs[i])],
      [s((i) => xs[i]), s((i) => xs[i] ** 2)],
    ];
    const Y = [s((i) => ys[i]), s((i) => xs[i] * ys[i])];
    expect(fitPolynomial(xs, ys, w, 1)).toEqual(solveLinear(X, Y).map((v): unknown => expect.closeTo(v, 12)));
  });
  it('extrapolates a straight punch exactly at degree 1 and stays close on noisy data', () => {
    const v = [-4, 0.5, 0.8];
    const samples = Array.from({ length: 10 }, (_, i) => ({
      t: 1 - i * 0.006,
      pos: [0.5 + v[0] * -i * 0.006, v[1] * -i * 0.006, 1.3 + v[2] * -i * 0.006] as [number, number, number],
    }));
    const fit = fitHand(samples, 1);
    const ahead = evalHandFit(fit, 1.1);
    expect(ahead.pos[0]).toBeCloseTo(0.5 + v[0] * 0.1, 9);
    expect(ahead.vel[2]).toBeCloseTo(v[2], 9);
    const rand = seededRandom(5);
    const noisy = samples.map((s) => ({
      t: s.t,
      pos: s.pos.map((p) => p + (rand() - 0.5) * 0.002) as [number, number, number],
    }));
    const n = evalHandFit(fitHand(noisy, 1), 1.1);
    expect(Math.abs(n.pos[0] - ahead.pos[0])).toBeLessThan(0.03);
    expect(Math.abs(n.vel[0] - v[0])).toBeLessThan(0.5);
  });
  it('refuses a degree the samples cannot determine', () => {
    expect(() => fitPolynomial([0, 0, 0], [1, 2, 3], [1, 1, 1], 1)).toThrow(/singular/);
  });
  it('samples the hand at the set interval, newest first', () => {
    const h = new HandHistory(3, 0.006);
    for (let k = 0; k <= 20; k++) h.offer(k * 0.001, [k, 0, 0]);
    expect(h.full).toBe(true);
    expect(h.newestFirst().map((s) => s.pos[0])).toEqual([18, 12, 6]);
  });
});

describe('attack trigger (3.3)', () => {
  const head: [number, number, number] = [0, 0, 1.6];
  const p = DEFAULT_MIND_PARAMS;
  it('fires for a fast hand heading at the VH within π/8 and 0.5 s', () => {
    const r = attackTrigger([0.5, 0, 1.5], [-4, 0, 0.8], [head], p);
    expect(r.attacking).toBe(true);
    expect(r.timeToContactS).toBeCloseTo((0.5 * 4 + 0.1 * 0.8) / (4 ** 2 + 0.8 ** 2), 9);
  });
  it('stays quiet when slow, aimed elsewhere or too far', () => {
    expect(attackTrigger([0.5, 0, 1.5], [-1.9, 0, 0], [head], p).attacking).toBe(false);
    expect(attackTrigger([0.5, 0, 1.6], [-3, 3 * Math.tan(Math.PI / 8 + 0.01), 0], [head], p).attacking).toBe(false);
    expect(attackTrigger([0.5, 0, 1.6], [-3, 3 * Math.tan(Math.PI / 8 - 0.01), 0], [head], p).attacking).toBe(true);
    expect(attackTrigger([2.5, 0, 1.6], [-3, 0, 0], [head], p).attacking).toBe(false);
  });
});

describe('contact classification (Fig. 8)', () => {
  const roles = humanRoles(false);
  it('classifies every (VH body, user body) pair by the table', () => {
    const expected = (vh: Role, user: Role) => {
      const hand = (r: Role) => r === 'left_hand' || r === 'right_hand';
      const fore = (r: Role) => r === 'left_forearm' || r === 'right_forearm';
      if ((vh === 'head' || vh === 'chest') && hand(user)) return [1, 'high'];
      if (hand(vh) && (user === 'head' || user === 'chest')) return [2, 'medium'];
      if ((hand(vh) || fore(vh)) && hand(user)) return [3, 'medium'];
      if (hand(vh) && fore(user)) return [4, 'low'];
      return [5, 'low'];
    };
    let n = 0;
    for (const vh of roles) {
      for (const user of roles) {
        const c = classifyContact(vh, user);
        expect([c.pattern, c.importance], `${vh} × ${user}`).toEqual(expected(vh, user));
        n++;
      }
    }
    expect(n).toBe(17 * 17);
    expect(classifyContact('head', 'left_hand')).toEqual({ pattern: 1, importance: 'high' });
    expect(classifyContact('right_forearm', 'left_hand')).toEqual({ pattern: 3, importance: 'medium' });
    expect(classifyContact('left_forearm', 'left_forearm')).toEqual({ pattern: 5, importance: 'low' });
  });
});

describe('decision rule (3.4)', () => {
  const c = (vh: Role, user: Role, t: number): PredictedContact => ({
    vhRole: vh,
    userRole: user,
    ...classifyContact(vh, user),
    pos: [0, 0, 0],
    vhLocal: [0, 0, 0],
    userLocal: [0, 0, 0],
    realTimeS: 0,
    predictedTimeS: t,
    normalForceN: 1,
  });
  it('picks the most important contact, the earliest among equals', () => {
    const mixed = [
      c('waist', 'left_hand', 0.1),
      c('left_hand', 'right_hand', 0.2),
      c('right_hand', 'left_hand', 0.15),
      c('chest', 'left_hand', 0.3),
      c('head', 'right_hand', 0.25),
    ];
    expect(decisionContact(mixed)).toMatchObject({ vhRole: 'head', predictedTimeS: 0.25 });
    expect(decisionContact(mixed.slice(0, 3))).toMatchObject({ vhRole: 'right_hand', predictedTimeS: 0.15 });
    expect(decisionContact([c('waist', 'left_hand', 0.1), c('left_hand', 'left_forearm', 0.05)])).toMatchObject({
      pattern: 4,
    });
    expect(decisionContact([])).toBeUndefined();
  });
  it('stops at a high contact, after the window past a medium one, never for low ones alone', () => {
    expect(shouldStopPredicting([c('head', 'left_hand', 0.2)], 0.2, 0.15)).toBe(true);
    expect(shouldStopPredicting([c('left_hand', 'left_hand', 0.2)], 0.3, 0.15)).toBe(false);
    expect(shouldStopPredicting([c('left_hand', 'left_hand', 0.2)], 0.35, 0.15)).toBe(true);
    expect(shouldStopPredicting([c('waist', 'left_hand', 0.2), c('left_hand', 'left_forearm', 0.1)], 5, 0.15)).toBe(
      false,
    );
  });
});

describe('target motions (3.6, Figs. 10–11)', () => {
  it('clamps the closest point to the segment', () => {
    expect(closestOnSegment([0, 0, 0], [1, 0, 0], [0.3, 2, 0])).toEqual([0.3, 0, 0]);
    expect(closestOnSegment([0, 0, 0], [1, 0, 0], [3, 1, 0])).toEqual([1, 0, 0]);
    expect(closestOnSegment([0, 0, 0], [1, 0, 0], [-2, 1, 0])).toEqual([0, 0, 0]);
  });
  it('computes the dodge point r = b + u(b − q) for a hand-worked case', () => {
    // a = hand, p = contact, p' = p + s(p − a) = (0, 0, 0) + 0.5 (−1, 0, 0) = (−0.5, 0, 0); b off the line.
    const { r, q } = dodgeTarget([1, 0, 0], [0, 0.1, 0], [0, 0, 0], 0.5, 2, 0, [1, 0, 0]);
    expect(q).toEqual([0, 0, 0]);
    expect(r.map((x) => +x.toFixed(12))).toEqual([0, 0.3, 0]);
  });
  it('clamps q to p′ when b lies beyond it, and enforces the least distance', () => {
    const { r, q } = dodgeTarget([1, 0, 0], [-1, 0.05, 0], [0, 0, 0], 0.5, 1, 0.25, [1, 0, 0]);
    expect(q).toEqual([-0.5, 0, 0]);
    expect(r.map((x) => +x.toFixed(12))).toEqual([-1.5, 0.1, 0]);
    const near = dodgeTarget([1, 0, 0], [0, 0.02, 0], [0, 0, 0], 0.5, 1, 0.25, [1, 0, 0]).r;
    expect(Math.hypot(near[0], near[1] - 0.02, near[2])).toBeCloseTo(0.25, 9);
    expect(near[1]).toBeGreaterThan(0.02);
  });
  it('slips sideways when the punch aims at the body’s centre, and leans away with a back share', () => {
    const { r } = dodgeTarget([1, 0, 1.6], [0, 0, 1.6], [0.09, 0, 1.6], 0.5, 1.5, 0.25, [1, 0, 1.6]);
    expect(Math.hypot(r[0], r[1])).toBeCloseTo(0.25, 9);
    expect(Math.abs(r[1])).toBeCloseTo(0.25, 9);
    const back = dodgeTarget([1, 0, 1.6], [0, 0, 1.6], [0.09, 0, 1.6], 0.5, 1.5, 0.25, [1, 0, 1.6], 0.5).r;
    expect(back[0]).toBeCloseTo(-0.125, 9);
  });
  it('computes the guard point on a–p′ nearest the forearm, and its duration', () => {
    // p' = a + 0.5 (p − a) = (0.5, 0, 0); the forearm at (0.2, 0.3, 0) projects to (0.2, 0, 0).
    expect(guardTarget([1, 0, 0], [0, 0, 0], [0.2, 0.3, 0], 0.5)).toEqual([0.5, 0, 0]);
    expect(guardTarget([1, 0, 0], [0, 0, 0], [0.7, 0.3, 0], 0.5).map((x) => +x.toFixed(12))).toEqual([0.7, 0, 0]);
    expect(guardDuration(1, 1.3, 0.4, 0.05)).toBeCloseTo(0.12, 12);
    expect(guardDuration(1, 1.05, 0.4, 0.05)).toBe(0.05);
    expect(dodgeDuration(1, 1.3, 1, 0.1)).toBeCloseTo(0.3, 12);
    expect(dodgeDuration(1, 1.3, 0.5, 0.1)).toBeCloseTo(0.15, 12);
  });
  it('attacks the nearer of head and chest, switching at random, jittered', () => {
    const always = attackTarget([0, 0, 1.3], [0.7, 0, 1.6], [0.7, 0, 1.2], 0, 0, () => 0.9);
    expect(always).toEqual({ region: 'chest', pos: [0.7, 0, 1.2] });
    expect(attackTarget([0, 0, 1.3], [0.7, 0, 1.6], [0.7, 0, 1.2], 1, 0, () => 0.5).region).toBe('head');
    const j = attackTarget([0, 0, 1.3], [0.7, 0, 1.6], [0.7, 0, 1.2], 0, 0.04, seededRandom(2)).pos;
    expect(Math.max(Math.abs(j[0] - 0.7), Math.abs(j[1]), Math.abs(j[2] - 1.2))).toBeLessThanOrEqual(0.04);
  });
});

describe('mind parameters', () => {
  it('hold the paper’s constraints', () => {
    expect(validateMindParams(DEFAULT_MIND_PARAMS)).toEqual([]);
    expect(validateMindParams({ ...DEFAULT_MIND_PARAMS, guardU: 0.7, guardS: 0.6 }).join()).toMatch(/guardU/);
    expect(validateMindParams({ ...DEFAULT_MIND_PARAMS, guardS: 1 }).join()).toMatch(/guardS/);
    expect(validateMindParams({ ...DEFAULT_MIND_PARAMS, dodgeS: 0 }).join()).toMatch(/dodgeS/);
    expect(validateMindParams({ ...DEFAULT_MIND_PARAMS, fitDegree: 10 }).join()).toMatch(/fitDegree/);
    expect(validateMindParams({ ...DEFAULT_MIND_PARAMS, horizonS: Number.NaN }).join()).toMatch(/horizonS/);
  });
});

import { describe, expect, it } from 'vitest';
import { add, scale, type Vec3 } from '../math/vec';
import { approachTrigger } from './trigger';

const P = { threatMarginM: 0.05, threatHorizonS: 0.5, approachMinSpeedMps: 0.3 };
const head = { pos: [0, 0, 1.55] as Vec3, reachM: 0.2 };
const chest = { pos: [0, 0, 1.25] as Vec3, reachM: 0.25 };
/** A straight path at constant velocity from p0 at t = 0. */
const line = (p0: Vec3, v: Vec3) => (t: number) => add(p0, scale(v, t));

describe('approach trigger', () => {
  it('fires on a slow (1 m/s) punch at the head, with its time to reach the threat radius', () => {
    const p0: Vec3 = [0.6, 0, 1.55];
    const v: Vec3 = [-1, 0, 0];
    const r = approachTrigger(line(p0, v), 0, p0, v, [head, chest], P);
    expect(r.attacking).toBe(true);
    expect(r.target).toBe(0);
    expect(r.timeToContactS).toBeCloseTo(0.35, 2);
  });

  it('does not fire on a hand moving away, or on one passing by out of reach', () => {
    const p0: Vec3 = [0.4, 0, 1.55];
    expect(approachTrigger(line(p0, [1, 0, 0]), 0, p0, [1, 0, 0], [head, chest], P).attacking).toBe(false);
    const side: Vec3 = [0.5, 0.4, 1.55];
    const v: Vec3 = [-3, 0, 0];
    expect(approachTrigger(line(side, v), 0, side, v, [head, chest], P).attacking).toBe(false);
  });

  it('does not fire on a hand at rest, nor on a punch that arrives beyond the horizon', () => {
    const p0: Vec3 = [0.45, 0, 1.5];
    expect(approachTrigger(line(p0, [0, 0, 0]), 0, p0, [0, 0, 0], [head, chest], P).attacking).toBe(false);
    const far: Vec3 = [1.2, 0, 1.55];
    expect(approachTrigger(line(far, [-1, 0, 0]), 0, far, [-1, 0, 0], [head, chest], P).attacking).toBe(false);
  });

  it('follows a curved predicted path (a hook) rather than the current direction of travel', () => {
    const p0: Vec3 = [0.45, 0.35, 1.5];
    const v: Vec3 = [-0.8, -0.6, 0];
    // The velocity now points beside the head, but the path curves in on it.
    const hook = (t: number): Vec3 => [0.45 - 0.9 * t, 0.35 - 1.6 * t + 1.4 * t * t, 1.5 + 0.1 * t];
    expect(approachTrigger(hook, 0, p0, v, [head], P).attacking).toBe(true);
  });
});

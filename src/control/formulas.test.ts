import { describe, expect, it } from 'vitest';
import { durationForPeakSpeed, minimumJerk } from '../math/min-jerk';
import { pdForce, pdTorque } from './pd';
import { quatErrorVec } from '../math/vec';

describe('task-space PD (paper 3.1)', () => {
  it('is k (x_g − x) + b (ẋ_g − ẋ)', () => {
    const f = pdForce([0.1, 0.2, 0.3], [1, 0, -1], [0.4, 0.2, 0.1], [0, 2, 0], 100, 10);
    expect(f[0]).toBeCloseTo(100 * 0.3 + 10 * -1, 12);
    expect(f[1]).toBeCloseTo(100 * 0 + 10 * 2, 12);
    expect(f[2]).toBeCloseTo(100 * -0.2 + 10 * 1, 12);
  });
  it('caps the force magnitude, keeping its direction', () => {
    const f = pdForce([0, 0, 0], [0, 0, 0], [3, 4, 0], [0, 0, 0], 100, 0, 50);
    expect(Math.hypot(...f)).toBeCloseTo(50, 12);
    expect(f[0] / f[1]).toBeCloseTo(3 / 4, 12);
  });
  it('turns a quaternion error into axis × angle', () => {
    const a = 0.7;
    const target = [Math.cos(a / 2), 0, 0, Math.sin(a / 2)];
    expect(quatErrorVec(target, [1, 0, 0, 0])).toEqual([0, 0, expect.closeTo(a, 12)]);
    // The same orientation written with the opposite sign gives no error, and the short way is taken.
    expect(quatErrorVec([-1, 0, 0, 0], [1, 0, 0, 0]).map(Math.abs)).toEqual([0, 0, 0]);
    const tq = pdTorque([1, 0, 0, 0], [0, 0, 1], target, [0, 0, 0], 10, 2);
    expect(tq[2]).toBeCloseTo(10 * a - 2, 12);
  });
});

describe('minimum-jerk reach (appendix C)', () => {
  const x0 = [0.1, -0.2, 1.0];
  const xf = [0.5, 0.2, 1.4];
  it('matches x0 + (xf − x0)(10τ³ − 15τ⁴ + 6τ⁵) and the paper’s printed form', () => {
    for (const tau of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
      const p = minimumJerk(x0, xf, 2, 2.5, 2 + 0.5 * tau);
      const s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5;
      const printed = x0.map((a, i) => a + (a - xf[i]) * (15 * tau ** 4 - 6 * tau ** 5 - 10 * tau ** 3));
      p.pos.forEach((v, i) => {
        expect(v).toBeCloseTo(x0[i] + (xf[i] - x0[i]) * s, 12);
        expect(v).toBeCloseTo(printed[i], 12);
      });
    }
  });
  it('has the analytic velocity, zero at both ends and 1.875 d/T at mid-time', () => {
    const T = 0.5;
    const d = Math.hypot(0.4, 0.4, 0.4);
    expect(Math.hypot(...minimumJerk(x0, xf, 0, T, 0).vel)).toBe(0);
    expect(Math.hypot(...minimumJerk(x0, xf, 0, T, T).vel)).toBe(0);
    expect(Math.hypot(...minimumJerk(x0, xf, 0, T, T / 2).vel)).toBeCloseTo((1.875 * d) / T, 12);
    const h = 1e-6;
    const t = 0.17;
    const fd = (minimumJerk(x0, xf, 0, T, t + h).pos[0] - minimumJerk(x0, xf, 0, T, t - h).pos[0]) / (2 * h);
    expect(minimumJerk(x0, xf, 0, T, t).vel[0]).toBeCloseTo(fd, 6);
  });
  it('holds the end points outside [t0, tf] and picks the duration for a peak speed', () => {
    expect(minimumJerk(x0, xf, 1, 2, 0).pos).toEqual(x0);
    expect(minimumJerk(x0, xf, 1, 2, 3).pos).toEqual(xf);
    expect(durationForPeakSpeed(0.4, 6)).toBeCloseTo(0.125, 12);
  });
});

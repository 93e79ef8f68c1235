import { describe, expect, it } from 'vitest';
import { minimumJerk } from '../math/min-jerk';
import { punchTarget, shapedPunch } from '../input/punch';
import { seededRandom } from '../math/random';
import { dist, sub, type Vec3 } from '../math/vec';
import type { Sample } from './extrapolate';
import { evalReachFit, fitReach, REACH_PARAMS, sampleReachFits } from './reach-model';

const x0: Vec3 = [0.5, -0.2, 1.3];
const xf: Vec3 = [0.1, -0.1, 1.5];

/** Samples every dt from `fromS` to `toS` (newest first, like HandHistory). */
function sampled(path: (t: number) => Vec3, fromS: number, toS: number, dtS = 0.006): Sample[] {
  const out: Sample[] = [];
  for (let t = fromS; t <= toS + 1e-12; t += dtS) out.unshift({ t, pos: path(t) });
  return out;
}

describe('reach-model extrapolation', () => {
  it.each([
    [0.125, 0.03],
    [0.125, 0.06],
    [0.4, 0.15],
    [0.75, 0.3],
  ])('recovers the end point within 1 mm and a %s s duration within 2 ms after %s s', (T, seenS) => {
    const reach = (t: number) => minimumJerk(x0, xf, 1, 1 + T, t).pos;
    const fit = fitReach(sampled(reach, 0.7, 1 + seenS));
    expect(dist(fit.end, xf)).toBeLessThan(0.001);
    expect(Math.abs(fit.durationS - T)).toBeLessThan(0.002);
    expect(dist(evalReachFit(fit, 1 + T / 2).pos, reach(1 + T / 2))).toBeLessThan(0.001);
  });
  it('evaluates a path whose velocity is the derivative of its position, held at both ends', () => {
    const fit = fitReach(sampled((t) => minimumJerk(x0, xf, 1, 1.2, t).pos, 0.8, 1.1));
    for (const t of [1.03, 1.1, 1.17]) {
      const h = 1e-6;
      const fd = sub(evalReachFit(fit, t + h).pos, evalReachFit(fit, t - h).pos).map((x) => x / (2 * h));
      expect(dist(fd, evalReachFit(fit, t).vel)).toBeLessThan(1e-5);
    }
    const before = evalReachFit(fit, 0.5);
    const after = evalReachFit(fit, 2);
    expect(dist(before.pos, fit.start) + dist(after.pos, fit.end)).toBeLessThan(1e-12);
    expect(dist(before.vel, [0, 0, 0]) + dist(after.vel, [0, 0, 0])).toBe(0);
  });
  it('fits only the movement: a long rest before it changes nothing', () => {
    const reach = (t: number) => minimumJerk(x0, xf, 1, 1.15, t).pos;
    const short = fitReach(sampled(reach, 0.8, 1.06));
    const long = fitReach(sampled(reach, -2, 1.06));
    expect(long.sampleCount).toBe(short.sampleCount);
    // The sample times differ in their last bits (accumulated from another start), hence not exactly equal.
    expect(dist(long.end, short.end)).toBeLessThan(1e-5);
  });
  it.each(['hook', 'uppercut'] as const)('fits a %s closely; its end is predicted once 70 percent is seen', (shape) => {
    const p = shapedPunch({ hand: 'left', from: x0, target: xf, home: x0, startS: 1, peakSpeedMps: 6, shape });
    const path = (t: number) => punchTarget(p, t)?.pos ?? x0;
    for (const share of [0.3, 0.5, 0.7]) {
      const fit = fitReach(sampled(path, 0.8, 1 + share * p.durationS));
      expect(fit.residualRmsM).toBeLessThan(0.0005);
      if (share === 0.7) {
        expect(dist(evalReachFit(fit, 1 + p.durationS).pos, xf)).toBeLessThan(0.005);
        expect(dist(fit.bend, [0, 0, 0])).toBeGreaterThan(0.1);
      }
    }
  });
  it('draws the same ensemble of plausible reaches from the same seed, spread by the fit’s uncertainty', () => {
    const rand = seededRandom(3);
    const jittered = (t: number) => minimumJerk(x0, xf, 1, 1.15, t).pos.map((x) => x + (rand() - 0.5) * 0.004) as Vec3;
    const noisy = sampled(jittered, 0.85, 1.07);
    const fit = fitReach(noisy);
    expect(fit.covarianceChol).toHaveLength(REACH_PARAMS.length ** 2);
    const a = sampleReachFits(fit, 16, seededRandom(42));
    const b = sampleReachFits(fit, 16, seededRandom(42));
    expect(a).toEqual(b);
    expect(a).toHaveLength(16);
    expect(sampleReachFits(fit, 16, seededRandom(43))).not.toEqual(a);
    const ends = a.map((f) => dist(f.end, fit.end));
    expect(Math.max(...ends)).toBeGreaterThan(0.001);
    // JSON round trip: the fits are plain data for postMessage.
    expect(JSON.parse(JSON.stringify(a[0]))).toEqual(a[0]);
    // An early fit is less certain than a late one.
    const late = fitReach(sampled((t) => minimumJerk(x0, xf, 1, 1.15, t).pos, 0.85, 1.12));
    const early = fitReach(sampled((t) => minimumJerk(x0, xf, 1, 1.15, t).pos, 0.85, 1.04));
    const spread = (f: typeof fit) =>
      sampleReachFits(f, 64, seededRandom(1)).reduce((s, g) => s + dist(g.end, f.end), 0);
    expect(spread(early)).toBeGreaterThan(spread(late));
  });
});

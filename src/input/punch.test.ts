import { describe, expect, it } from 'vitest';
import { minimumJerk } from '../math/min-jerk';
import { dist, norm, sub, type Vec3 } from '../math/vec';
import {
  punchEndS,
  punchStopped,
  punchPeakSpeedMps,
  punchTarget,
  punchTurnPoint,
  shapedPunch,
  shapeVia,
  type Punch,
} from './punch';

const from: Vec3 = [0.5, -0.2, 1.3];
const target: Vec3 = [0.1, -0.15, 1.5];
const home: Vec3 = [0.48, -0.2, 1.3];
const base: Punch = { hand: 'left', from, target, home, startS: 1, durationS: 0.2, returnS: 0.3 };

/** Largest jump of position and of velocity between neighbouring instants dt apart, over the whole punch. */
function largestJumps(p: Punch, dtS: number): { posM: number; velMps: number } {
  let posM = 0;
  let velMps = 0;
  let prev = punchTarget(p, p.startS)!;
  for (let t = p.startS + dtS; t <= punchEndS(p); t += dtS) {
    const cur = punchTarget(p, t)!;
    posM = Math.max(posM, dist(cur.pos, prev.pos));
    velMps = Math.max(velMps, dist(cur.vel, prev.vel));
    prev = cur;
  }
  return { posM, velMps };
}

/** Largest gap between the reported velocity and the central difference of the position. */
function velocityMismatch(p: Punch, dtS: number): number {
  let worst = 0;
  for (let t = p.startS + dtS; t < punchEndS(p) - dtS; t += dtS) {
    const fd = sub(punchTarget(p, t + dtS / 2)!.pos, punchTarget(p, t - dtS / 2)!.pos).map((x) => x / dtS);
    worst = Math.max(worst, dist(fd, punchTarget(p, t)!.vel));
  }
  return worst;
}

const shaped: Record<string, Punch> = {
  straight: { ...base },
  hook: { ...base, shape: 'hook' },
  uppercut: { ...base, shape: 'uppercut' },
  feint: { ...base, feintShare: 0.6 },
  retarget: { ...base, retarget: { atShare: 0.5, target: [0.12, 0.1, 1.25] } },
  hookRetarget: { ...base, shape: 'hook', retarget: { atShare: 0.5, target: [0.12, 0.1, 1.25] } },
};

describe('shaped punches', () => {
  it('keep the plain punch exactly as it was', () => {
    for (let t = 1; t <= 1.5; t += 0.01) {
      const want = t <= 1.2 ? minimumJerk(from, target, 1, 1.2, t) : minimumJerk(target, home, 1.2, 1.5, t);
      expect(punchTarget(base, t)).toEqual(want);
    }
    expect(punchTarget({ ...base, shape: 'straight' }, 1.1)).toEqual(punchTarget(base, 1.1));
  });
  it.each(Object.entries(shaped))('%s: position and velocity are continuous and consistent', (_name, p) => {
    const fine = largestJumps(p, 1e-5);
    // At the fastest ~3 m/s, 10 µs moves 30 µm; velocity changes by at most acceleration × dt.
    expect(fine.posM).toBeLessThan(1e-4);
    expect(fine.velMps).toBeLessThan(2e-2);
    expect(velocityMismatch(p, 1e-5)).toBeLessThan(1e-4);
    expect(punchTarget(p, p.startS)!.pos).toEqual(from);
    expect(norm(punchTarget(p, p.startS + p.durationS)!.vel)).toBeLessThan(1e-12);
    expect(dist(punchTarget(p, punchEndS(p))!.pos, home)).toBeLessThan(1e-12);
  });
  it('hooks come in from the punching hand’s side, uppercuts from below', () => {
    const mid = (p: Punch) => punchTarget(p, p.startS + p.durationS / 2)!.pos;
    // The left hand punching towards −x: its left (up × direction) is −y.
    expect(mid(shaped.hook)[1]).toBeLessThan(mid(base)[1] - 0.05);
    expect(mid({ ...shaped.hook, hand: 'right' })[1]).toBeGreaterThan(mid(base)[1] + 0.05);
    expect(mid(shaped.uppercut)[2]).toBeLessThan(mid(base)[2] - 0.05);
    const end = punchTarget(shaped.uppercut, 1.2 - 1e-3)!.vel;
    expect(end[2]).toBeGreaterThan(0);
    expect(dist(punchTarget(shaped.hook, 1.2)!.pos, target)).toBeLessThan(1e-12);
    expect(shapeVia('straight', 'left', from, target)).toEqual([0.3, -0.175, 1.4]);
  });
  it('a feint stops at its share of the path and goes home; a retarget arrives at the new target', () => {
    expect(dist(punchTurnPoint(shaped.feint), [0.26, -0.17, 1.42])).toBeLessThan(1e-12);
    expect(dist(punchTarget(shaped.retarget, 1.2)!.pos, [0.12, 0.1, 1.25])).toBeLessThan(1e-12);
    // Until the switch (phase 0.5 is τ = 0.5) it is the plain punch.
    const before = punchTarget(shaped.retarget, 1.09)!;
    const plain = punchTarget(base, 1.09)!;
    expect(dist(before.pos, plain.pos) + dist(before.vel, plain.vel)).toBeLessThan(1e-12);
    expect(dist(punchTarget(shaped.retarget, 1.15)!.pos, punchTarget(base, 1.15)!.pos)).toBeGreaterThan(0.05);
  });
  it('measures the peak speed and builds a punch with a chosen one', () => {
    // A straight minimum-jerk move peaks at 1.875 · distance / duration.
    expect(punchPeakSpeedMps(base)).toBeCloseTo((1.875 * dist(from, target)) / 0.2, 6);
    for (const shape of ['straight', 'hook', 'uppercut'] as const) {
      for (const peakSpeedMps of [1, 6]) {
        const p = shapedPunch({ hand: 'right', from, target, home, startS: 2, peakSpeedMps, shape });
        expect(punchPeakSpeedMps(p)).toBeCloseTo(peakSpeedMps, 9);
        expect(dist(punchTurnPoint(p), target)).toBeLessThan(1e-12);
      }
    }
    const f = shapedPunch({ hand: 'left', from, target, home, startS: 0, peakSpeedMps: 4, feintShare: 0.6 });
    expect(punchPeakSpeedMps(f)).toBeCloseTo(4, 9);
    expect(f.durationS).toBeCloseTo((1.875 * 0.6 * dist(from, target)) / 4, 6);
    const retarget = shaped.retarget.retarget;
    const r = shapedPunch({ hand: 'left', from, target, home, startS: 0, peakSpeedMps: 8, retarget });
    expect(punchPeakSpeedMps(r)).toBeCloseTo(8, 9);
    expect(() => shapedPunch({ hand: 'left', from, target: from, home, startS: 0, peakSpeedMps: 4 })).toThrow();
  });
});

describe('a punch whose fist the other human stops', () => {
  const fist: Vec3 = [0.3, -0.18, 1.35];
  it('goes home from where the fist was stopped, over its return time', () => {
    const stopped = punchStopped(base, 1.1, fist);
    expect(stopped.stopped).toEqual({ atS: 1.1, pos: fist });
    expect(punchEndS(stopped)).toBeCloseTo(1.1 + base.returnS, 12);
    for (let t = 1; t < 1.1; t += 0.01) expect(punchTarget(stopped, t)).toEqual(punchTarget(base, t));
    for (let t = 1.1; t <= punchEndS(stopped); t += 0.01) {
      expect(punchTarget(stopped, t)).toEqual(minimumJerk(fist, home, 1.1, punchEndS(stopped), t));
    }
    expect(punchTarget(stopped, punchEndS(stopped) + 0.01)).toBeUndefined();
  });
  it('only on its way out, and only the first time', () => {
    const stopped = punchStopped(base, 1.1, fist);
    expect(punchStopped(stopped, 1.15, target)).toBe(stopped);
    expect(punchStopped(base, 1.2, fist)).toBe(base);
    expect(punchStopped(base, 0.9, fist)).toBe(base);
    for (const p of Object.values(shaped)) expect(punchStopped(p, 1.05, fist).stopped?.pos).toEqual(fist);
  });
});

import { describe, expect, it } from 'vitest';
import { SIDES } from '../body/roles';
import { legAngles } from '../body/leg-ik';
import {
  betweenSoles,
  landingAnkle,
  nearestOnSole,
  outsideSupportM,
  shareCop,
  swingFootFor,
  type FootPrint,
} from './stepping';

const SOLE = { heelM: 0.04, toeM: 0.16, halfWidthM: 0.03 };
const foot = (x: number, y: number): FootPrint => ({ ankle: [x, y, 0.07], yawRad: 0 });
const FEET: [FootPrint, FootPrint] = [foot(0, 0.15), foot(0, -0.15)];

describe('the support polygon and the capture point', () => {
  it('measures how far a point is outside the feet (negative inside)', () => {
    expect(outsideSupportM([0.05, 0], FEET, SOLE)).toBeCloseTo(-0.09, 9);
    expect(outsideSupportM([-0.1, 0], FEET, SOLE)).toBeCloseTo(0.06, 9);
    expect(outsideSupportM([0.05, 0.3], FEET, SOLE)).toBeCloseTo(0.12, 9);
  });

  it('steps with the foot the body falls towards, the trailing one straight back, the one it does not stand on', () => {
    expect(swingFootFor([-0.1, 0.2], [0, 0, 0.9], FEET)).toBe(0);
    expect(swingFootFor([-0.1, -0.2], [0, 0, 0.9], FEET)).toBe(1);
    expect(swingFootFor([-0.3, 0], [0, 0, 0.9], [foot(-0.05, 0.15), foot(0, -0.15)])).toBe(0);
    // Just landed on the left foot far back: the right foot, which bears little, steps next.
    expect(swingFootFor([-0.3, 0.2], [-0.25, 0.1, 0.9], [foot(-0.35, 0.15), foot(0, -0.15)])).toBe(1);
  });

  it('puts the stance foot’s centre of pressure at the sole point nearest the capture point', () => {
    expect(nearestOnSole([-0.3, 0.5], FEET[0], SOLE)).toEqual([-0.04, 0.18]);
    expect(nearestOnSole([0.05, 0.16], FEET[0], SOLE)).toEqual([0.05, 0.16]);
  });

  it('lands the stepping foot beyond where the capture point will be, never crossing the legs or too far', () => {
    const geom = { minWidthM: 0.22, maxLengthM: 0.4, beyondM: 0.03, sideBeyondM: 0.02 };
    const stance = FEET[1];
    // Already landing (no time left): the sole's centre 3 cm beyond the capture point, away from the stance foot, and
    // 2 cm outwards of it.
    const [x, y] = landingAnkle([-0.1, 0.1], stance, [-0.04, -0.15], 0, SOLE, geom, 3.2, 0);
    const centre = x + (SOLE.toeM - SOLE.heelM) / 2;
    const away = [-0.1, 0.25].map((c) => c / Math.hypot(0.1, 0.25));
    expect(centre).toBeCloseTo(-0.1 + 0.03 * away[0], 9);
    expect(y).toBeCloseTo(0.1 + 0.02, 9);
    // A capture point straight behind the stance foot: the step keeps the legs' width.
    const behind = landingAnkle([-0.2, -0.15], stance, [-0.04, -0.15], 0, SOLE, geom, 3.2, 0);
    expect(behind[1]).toBeCloseTo(-0.15 + 0.22, 9);
    // Far away: no longer than a step.
    const far = landingAnkle([-2, 0.1], stance, [-0.04, -0.15], 0, SOLE, geom, 3.2, 0.2);
    expect(Math.hypot(far[0], far[1] + 0.15)).toBeCloseTo(0.4, 9);
  });

  it('holds a landed step’s centre of mass on the line between the soles’ centres, nearest the capture point', () => {
    // Sole centres 6 cm ahead of the ankles: (0.06, 0.15) and (0.06, −0.15).
    expect(betweenSoles([0.3, 0.05], FEET, SOLE)).toEqual([0.06, 0.05]);
    expect(betweenSoles([0, 0.4], FEET, SOLE)).toEqual([0.06, 0.15]);
  });
});

describe('sharing a centre of pressure between the feet', () => {
  const atCentres = (share: number) => [0.06, 0.15 * share - 0.15 * (1 - share)] as [number, number];

  it('shares the weight alone where it can, each foot pressing at its sole’s centre', () => {
    const { leftShare, points } = shareCop(atCentres(0.75), FEET, SOLE, 0.15, 0.75);
    expect(leftShare).toBeCloseTo(0.75, 9);
    expect(points[0][0]).toBeCloseTo(0.06, 9);
    expect(points[0][1]).toBeCloseTo(0.15, 9);
    expect(points[1][1]).toBeCloseTo(-0.15, 9);
  });

  it('reaches a staggered stance’s front through the front foot, with the weight on it', () => {
    const staggered: [FootPrint, FootPrint] = [foot(0.15, 0.15), foot(-0.15, -0.15)];
    // Ahead of the rear toes and right of the front foot: only the front foot's toes reach that far forwards.
    const cop: [number, number] = [0.22, 0.08];
    const { leftShare, points } = shareCop(cop, staggered, SOLE, 0.15, 0.5);
    const got = [0, 1].map((i) => leftShare * points[0][i] + (1 - leftShare) * points[1][i]);
    expect(got[0]).toBeCloseTo(cop[0], 3);
    expect(got[1]).toBeCloseTo(cop[1], 3);
    expect(leftShare).toBeGreaterThan(0.6);
  });

  it('keeps each foot on its sole and at least the least share, out of reach', () => {
    const { leftShare, points } = shareCop([0.06, 1], FEET, SOLE, 0.15, 0.5);
    expect(leftShare).toBeCloseTo(0.85, 9);
    expect(points[0][1]).toBeCloseTo(0.15 + SOLE.halfWidthM, 9);
    expect(points[1][1]).toBeCloseTo(-0.15 + SOLE.halfWidthM, 9);
  });
});

describe('the leg’s inverse kinematics', () => {
  it('puts the ankle back where it was, by the model’s joint axes, for bent and turned legs', () => {
    // The model's leg (body/mjcf.ts): flexion about −y, abduction about +x (left) or −x (right), internal rotation
    // about −z (left) or +z (right), knee about +y.
    const rotY = (a: number, v: number[]) => [
      Math.cos(a) * v[0] + Math.sin(a) * v[2],
      v[1],
      -Math.sin(a) * v[0] + Math.cos(a) * v[2],
    ];
    const rotX = (a: number, v: number[]) => [
      v[0],
      Math.cos(a) * v[1] - Math.sin(a) * v[2],
      Math.sin(a) * v[1] + Math.cos(a) * v[2],
    ];
    const rotZ = (a: number, v: number[]) => [
      Math.cos(a) * v[0] - Math.sin(a) * v[1],
      Math.sin(a) * v[0] + Math.cos(a) * v[1],
      v[2],
    ];
    const ankleAt = (flex: number, abd: number, rot: number, knee: number, outwards: number) => {
      const shank = rotY(knee, [0, 0, -0.4]);
      const leg = rotZ(-outwards * rot, [shank[0], shank[1], shank[2] - 0.4]);
      return rotY(-flex, rotX(outwards * abd, leg));
    };
    for (const [flex, abd, rot, knee] of [
      [0.3, 0.1, 0, 0.6],
      [-0.4, 0.2, 0.3, 0.9],
      [0.1, -0.15, -0.5, 0.3],
      [0.5, 0.05, 0.6, 1.2],
    ]) {
      for (const side of SIDES) {
        const outwards = side === 'left' ? 1 : -1;
        const d = ankleAt(flex, abd, rot, knee, outwards) as [number, number, number];
        const a = legAngles(d, 0.4, 0.4, side, rot);
        expect(a.hipFlexionRad).toBeCloseTo(flex, 9);
        expect(a.hipAbductionRad).toBeCloseTo(abd, 9);
        expect(a.kneeFlexionRad).toBeCloseTo(knee, 9);
      }
    }
  });

  it('straightens the leg towards a point out of reach', () => {
    const a = legAngles([0.3, 0, -1], 0.4, 0.4, 'left');
    expect(a.kneeFlexionRad).toBeCloseTo(0, 6);
    expect(a.hipFlexionRad).toBeCloseTo(Math.atan2(0.3, 1), 6);
  });
});

// The motion-capture pipeline on synthetic BVH text (the licensed takes stay out of the repository): parsing,
// forward kinematics (against three.js's BVHLoader), punch detection, retargeting and the cubic between frames.
import { Vector3, type Bone } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { describe, expect, it } from 'vitest';
import { minimumJerk } from '../math/min-jerk';
import { dist, norm, sub, type Vec3 } from '../math/vec';
import {
  BACK_WITHIN_M,
  BANDAI_RIG,
  BvhError,
  findPunches,
  handPath,
  jointPositions,
  metresPerUnit,
  outwardPeak,
  parseBvh,
  retargetPunch,
  retargetedAt,
} from './bvh-punch';
import { MocapSource } from './mocap-source';

const RIG = BANDAI_RIG;
const FPS = 30;
/** The synthetic performer's shoulders stand 140 units high; mapped onto 1.4 m, a unit is 1 cm. */
const SHOULDER_UNITS = 140;
const GUARD_ELBOW_DEG = 120;
/** Upper arm and forearm, units: the arm is 25 units long bent at the guard, 50 straight. */
const BONE_UNITS = 25;

interface Take {
  frames: number;
  /** Left-hand punches: the elbow straightens over outS from each start, and bends back over backS. */
  punchStartsS: number[];
  outS: number;
  backS: number;
  /** The hips step forward this far during each punch, units. */
  stepUnits: number;
  /** The hips' turn about the vertical and their tilt sideways, degrees (constants: the performer faces aside). */
  hipsYawDeg: number;
  hipsTiltDeg: number;
}

const TAKE: Take = {
  frames: 90,
  punchStartsS: [0.5, 1.4, 2.3],
  outS: 0.15,
  backS: 0.4,
  stepUnits: 20,
  hipsYawDeg: 0,
  hipsTiltDeg: 0,
};

/** 0 (guard) … 1 (straight) … 0 for the punch starting at t0. */
function straightening(take: Take, t: number): number {
  for (const t0 of take.punchStartsS) {
    if (t >= t0 && t < t0 + take.outS) return minimumJerk([0, 0, 0], [1, 0, 0], t0, t0 + take.outS, t).pos[0];
    const t1 = t0 + take.outS;
    if (t >= t1 && t < t1 + take.backS) return 1 - minimumJerk([0, 0, 0], [1, 0, 0], t1, t1 + take.backS, t).pos[0];
  }
  return 0;
}

/** A take in BVH: root Hips (6 channels), two arms (3 rotation channels a joint) ending in Hand_L / Hand_R. */
function syntheticBvh(take: Take): string {
  const arm = (side: 'L' | 'R', x: number) => `  JOINT UpperArm_${side}
  {
    OFFSET ${x} 40 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT LowerArm_${side}
    {
      OFFSET 0 0 ${BONE_UNITS}
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT Hand_${side}
      {
        OFFSET 0 0 ${BONE_UNITS}
        CHANNELS 3 Zrotation Xrotation Yrotation
        End Site
        {
          OFFSET 0 0 5
        }
      }
    }
  }`;
  const rows: string[] = [];
  for (let f = 0; f < take.frames; f++) {
    const t = f / FPS;
    const s = straightening(take, t);
    const left = GUARD_ELBOW_DEG * (1 - s);
    // The guard hand sways slowly: it moves, but never punches.
    const right = GUARD_ELBOW_DEG + 5 * Math.sin(2 * Math.PI * 0.7 * t);
    const hips = [0, SHOULDER_UNITS - 40, take.stepUnits * s, take.hipsTiltDeg, 0, take.hipsYawDeg];
    const shoulderL = [0, 10, 0];
    rows.push([...hips, ...shoulderL, 0, -left, 0, 0, 0, 0, 0, 0, 0, 0, -right, 0, 0, 0, 0].join(' '));
  }
  return `HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
${arm('L', 15)}
${arm('R', -15)}
}
MOTION
Frames: ${take.frames}
Frame Time: ${1 / FPS}
${rows.join('\n')}
`;
}

const parse = (take: Take = TAKE) => parseBvh(syntheticBvh(take));
const metres = (take: Take = TAKE) => {
  const m = parse(take);
  const k = metresPerUnit(m, RIG, 1.4);
  return { m, k, paths: [handPath(m, RIG, 'left', k), handPath(m, RIG, 'right', k)] };
};

describe('parseBvh', () => {
  it('reads the joints, their channels and the frames', () => {
    const m = parse();
    expect(m.joints.map((j) => j.name)).toEqual([
      'Hips',
      'UpperArm_L',
      'LowerArm_L',
      'Hand_L',
      'UpperArm_R',
      'LowerArm_R',
      'Hand_R',
    ]);
    expect(m.joints.map((j) => j.parent)).toEqual([-1, 0, 1, 2, 0, 4, 5]);
    expect(m.joints.map((j) => j.firstChannel)).toEqual([0, 6, 9, 12, 15, 18, 21]);
    expect(m.frameTimeS).toBeCloseTo(1 / FPS, 12);
    expect(m.frames).toHaveLength(TAKE.frames);
    expect(m.frames[0]).toHaveLength(24);
  });

  it('says where a broken file goes wrong', () => {
    const text = syntheticBvh(TAKE);
    expect(() => parseBvh(text.slice(0, text.length - 40))).toThrow(/the text ends where frame 89/);
    expect(() => parseBvh(text.replace('OFFSET 15 40 0', 'OFFSET 15 forty 0'))).toThrow(BvhError);
    expect(() => parseBvh(text.replace('OFFSET 15 40 0', 'OFFSET 15 forty 0'))).toThrow(/OFFSET y should be a number/);
    expect(() => parseBvh(text.replace('MOTION', 'MOTON'))).toThrow(/expected MOTION, got "MOTON"/);
  });
});

describe('jointPositions', () => {
  it('agrees with three.js BVHLoader where the conventions agree (no position channels below the root)', () => {
    const take = { ...TAKE, hipsYawDeg: 35, hipsTiltDeg: 3 };
    const text = syntheticBvh(take);
    const m = parseBvh(text);
    const { skeleton, clip } = new BVHLoader().parse(text);
    for (const frame of [0, 17, 20, 61]) {
      for (const track of clip.tracks) {
        const [name, property] = track.name.split('.');
        const bone = skeleton.getBoneByName(name) as Bone;
        const v = Array.from(track.values);
        if (property === 'position') bone.position.fromArray(v, 3 * frame);
        else bone.quaternion.fromArray(v, 4 * frame);
      }
      skeleton.bones[0].updateMatrixWorld(true);
      const ours = jointPositions(m, frame);
      for (const [j, joint] of m.joints.entries()) {
        const theirs = (skeleton.getBoneByName(joint.name) as Bone).getWorldPosition(new Vector3()).toArray();
        // Its tracks are single precision.
        expect(dist(ours[j], theirs)).toBeLessThan(1e-4);
      }
    }
  });

  it('takes a joint’s position channels as its translation, in place of OFFSET (not added to it)', () => {
    const text = `HIERARCHY
ROOT A
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT B
  {
    OFFSET 0 10 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 0 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.1
1 2 3 0 0 0 0 10 0 0 0 0
1 2 3 90 0 0 0 10 0 0 0 0
`;
    const m = parseBvh(text);
    expect(dist(jointPositions(m, 0)[1], [1, 12, 3])).toBeLessThan(1e-12);
    // A quarter turn about Z takes the bone from +Y to −X.
    expect(dist(jointPositions(m, 1)[1], [-9, 2, 3])).toBeLessThan(1e-12);
  });
});

describe('handPath and findPunches', () => {
  it('scales by the shoulders’ height and removes the hips’ step', () => {
    const { m, k, paths } = metres();
    expect(k).toBeCloseTo(1.4 / SHOULDER_UNITS, 12);
    const still = metres({ ...TAKE, stepUnits: 0 }).paths[0];
    for (let f = 0; f < m.frames.length; f++) expect(dist(paths[0].pos[f], still.pos[f])).toBeLessThan(1e-9);
    // z up: the hand, below the shoulder and above the hips, has a positive height over the hips.
    expect(paths[0].pos[0][2]).toBeGreaterThan(0.2);
    expect(paths[0].extensionM[0]).toBeCloseTo(2 * BONE_UNITS * Math.cos(Math.PI / 3) * k, 9);
  });

  it('finds each punch of the punching hand, none of the swaying one, from guard to full extension and back', () => {
    const { paths } = metres();
    const punches = findPunches(paths);
    expect(punches.map((p) => p.hand)).toEqual(['left', 'left', 'left']);
    for (const [i, p] of punches.entries()) {
      const t0 = TAKE.punchStartsS[i];
      const frame = (t: number) => t * FPS;
      expect(p.start).toBeGreaterThanOrEqual(Math.floor(frame(t0)) - 1);
      expect(p.start).toBeLessThanOrEqual(Math.ceil(frame(t0)));
      expect(p.peak).toBeGreaterThan(p.start);
      expect(p.peak).toBeLessThan(p.end);
      expect(Math.abs(p.end - frame(t0 + TAKE.outS))).toBeLessThanOrEqual(1);
      expect(p.back).toBeGreaterThan(p.end);
      expect(p.back).toBeLessThanOrEqual(Math.ceil(frame(t0 + TAKE.outS + TAKE.backS)));
      const e = paths[0].extensionM;
      expect(e[p.back]).toBeLessThanOrEqual(e[p.start] + BACK_WITHIN_M);
      expect(e[p.back - 1]).toBeGreaterThan(e[p.start] + BACK_WITHIN_M);
    }
  });
});

describe('retargetPunch', () => {
  const from: Vec3 = [0.47, -0.13, 1.31];
  const to: Vec3 = [0.12, -0.03, 1.48];
  const { paths } = metres();
  const punch = findPunches(paths)[1];

  it('starts at the guard, reaches the target at full extension and ends back at the guard', () => {
    const r = retargetPunch(paths[0], punch, from, to);
    expect(dist(retargetedAt(r, 0).pos, from)).toBeLessThan(1e-12);
    expect(dist(retargetedAt(r, r.arriveS).pos, to)).toBeLessThan(1e-12);
    expect(dist(retargetedAt(r, r.durationS).pos, from)).toBeLessThan(1e-12);
    expect(retargetedAt(r, r.durationS + 1).vel).toEqual([0, 0, 0]);
  });

  it('keeps the performer’s speed: a longer reach takes longer at the same peak, near the true one', () => {
    const chord = dist(paths[0].pos[punch.end], paths[0].pos[punch.start]);
    const near = retargetPunch(paths[0], punch, from, [from[0] - chord, from[1], from[2]]);
    const far = retargetPunch(paths[0], punch, from, [from[0] - 2 * chord, from[1], from[2]]);
    expect(near.scale).toBeCloseTo(1, 12);
    expect(far.durationS).toBeCloseTo(2 * near.durationS, 12);
    const a = outwardPeak(near);
    const b = outwardPeak(far);
    expect(b.speedMps).toBeCloseTo(a.speedMps, 1);
    expect(b.atS).toBeCloseTo(2 * a.atS, 2);
    // The forearm's tip: radius × the min-jerk peak of the elbow's angle, m/s. 30 fps under-samples the peak.
    const trueMps = BONE_UNITS * 0.01 * 1.875 * ((GUARD_ELBOW_DEG * Math.PI) / 180 / TAKE.outS);
    expect(a.speedMps).toBeGreaterThan(0.85 * trueMps);
    expect(a.speedMps).toBeLessThan(1.1 * trueMps);
  });

  it('is smooth at 1 kHz: velocity the derivative of position, without jumps', () => {
    const r = retargetPunch(paths[0], punch, from, to);
    /** The largest change of velocity between instants dt apart. */
    const largestJump = (dt: number) => {
      let worst = 0;
      for (let t = 0; t < r.durationS - dt; t += dt)
        worst = Math.max(worst, dist(retargetedAt(r, t + dt).vel, retargetedAt(r, t).vel));
      return worst;
    };
    // Continuous velocity: its changes shrink with the interval (a jump would stay whatever the interval).
    expect(largestJump(1e-4)).toBeLessThan(0.2 * largestJump(1e-3));
    const dt = 1e-3;
    let worstMismatch = 0;
    for (let t = dt; t < r.durationS - dt; t += dt) {
      const fd = sub(retargetedAt(r, t + dt / 2).pos, retargetedAt(r, t - dt / 2).pos).map((x) => x / dt);
      worstMismatch = Math.max(worstMismatch, dist(fd, retargetedAt(r, t).vel));
    }
    // The cubic's acceleration steps at the frames (C1, not C2): a central difference across one errs ≈ 1 cm/s.
    expect(worstMismatch).toBeLessThan(0.02);
  });
});

describe('MocapSource', () => {
  it('replays a punch from its start to its end, holding the guard outside', () => {
    const { paths } = metres();
    const r = retargetPunch(paths[0], findPunches(paths)[0], [0.47, -0.13, 1.31], [0.12, -0.03, 1.48]);
    const source = new MocapSource();
    source.throwPunch(r, 2);
    expect(source.handTarget('left', 1.999)).toBeUndefined();
    expect(source.handTarget('right', 2.1)).toBeUndefined();
    const at = source.handTarget('left', 2 + r.arriveS)!;
    expect(dist(at.pos, retargetedAt(r, r.arriveS).pos)).toBeLessThan(1e-9);
    expect(dist(at.vel, retargetedAt(r, r.arriveS).vel)).toBeLessThan(1e-6);
    expect(norm(source.handTarget('left', 2 + r.arriveS / 2)!.vel)).toBeGreaterThan(1);
    expect(source.handTarget('left', 2 + r.durationS + 1e-6)).toBeUndefined();
    source.clear();
    expect(source.handTarget('left', 2 + r.arriveS / 2)).toBeUndefined();
  });
});

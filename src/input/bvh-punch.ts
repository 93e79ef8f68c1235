// Real punches from motion capture (pure): BVH text → joint positions by forward kinematics → the fist's path
// relative to the hips → the punches (hand-speed peaks) → each punch retargeted from the avatar's guard hand to a
// target point, in real time, and a cubic through the 30 fps samples for Sim α's 1 kHz.
import type { Side } from '../body/roles';
import { add, cross, dist, dot, norm, scale, sub, type Vec3 } from '../math/vec';
import type { HandTarget } from './source';

export interface BvhJoint {
  name: string;
  /** Index of the parent joint; −1 for the root. Parents come before their children. */
  parent: number;
  offset: Vec3;
  channels: string[];
  /** Where this joint's channels start in a frame's values. */
  firstChannel: number;
}

export interface BvhMotion {
  joints: BvhJoint[];
  frameTimeS: number;
  /** One row of channel values per frame (positions in skeleton units, rotations in degrees). */
  frames: number[][];
}

/** Thrown for text that is not a BVH file this parser reads, saying where it went wrong. */
export class BvhError extends Error {}

/** The HIERARCHY and MOTION sections of a BVH file. End Sites carry no channels and are skipped. */
export function parseBvh(text: string): BvhMotion {
  const tokens = text.split(/\s+/).filter((s) => s.length > 0);
  let i = 0;
  const next = (what: string): string => {
    if (i >= tokens.length) throw new BvhError(`BVH: the text ends where ${what} should be`);
    return tokens[i++];
  };
  const expect = (word: string): void => {
    const got = next(word);
    if (got !== word) throw new BvhError(`BVH: expected ${word}, got "${got}" (token ${i})`);
  };
  const number = (what: string): number => {
    const s = next(what);
    const x = Number(s);
    if (!Number.isFinite(x)) throw new BvhError(`BVH: ${what} should be a number, got "${s}" (token ${i})`);
    return x;
  };
  const joints: BvhJoint[] = [];
  let channelCount = 0;
  const joint = (parent: number): void => {
    const name = next('a joint name');
    expect('{');
    expect('OFFSET');
    const offset: Vec3 = [number('OFFSET x'), number('OFFSET y'), number('OFFSET z')];
    expect('CHANNELS');
    const n = number('the channel count');
    const channels = Array.from({ length: n }, () => next('a channel name'));
    const index = joints.length;
    joints.push({ name, parent, offset, channels, firstChannel: channelCount });
    channelCount += n;
    for (let word = next('JOINT, End or }'); word !== '}'; word = next('JOINT, End or }')) {
      if (word === 'JOINT') joint(index);
      else if (word === 'End') {
        expect('Site');
        expect('{');
        expect('OFFSET');
        for (const axis of ['x', 'y', 'z']) number(`End Site OFFSET ${axis}`);
        expect('}');
      } else throw new BvhError(`BVH: expected JOINT, End or }, got "${word}" (token ${i})`);
    }
  };
  expect('HIERARCHY');
  expect('ROOT');
  joint(-1);
  expect('MOTION');
  expect('Frames:');
  const frameCount = number('the frame count');
  expect('Frame');
  expect('Time:');
  const frameTimeS = number('the frame time');
  if (!(frameTimeS > 0)) throw new BvhError(`BVH: the frame time must be positive, got ${frameTimeS}`);
  const frames = Array.from({ length: frameCount }, (_, f) =>
    Array.from({ length: channelCount }, (_, c) => number(`frame ${f}'s value ${c}`)),
  );
  return { joints, frameTimeS, frames };
}

type Mat = [Vec3, Vec3, Vec3];

const matMul = (a: Mat, b: Mat): Mat =>
  a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j])) as Mat;
const matVec = (m: Mat, v: Vec3): Vec3 => [dot(m[0], v), dot(m[1], v), dot(m[2], v)];

function axisRotation(axis: 'X' | 'Y' | 'Z', deg: number): Mat {
  const a = (deg * Math.PI) / 180;
  const c = Math.cos(a);
  const s = Math.sin(a);
  if (axis === 'X')
    return [
      [1, 0, 0],
      [0, c, -s],
      [0, s, c],
    ];
  if (axis === 'Y')
    return [
      [c, 0, s],
      [0, 1, 0],
      [-s, 0, c],
    ];
  return [
    [c, -s, 0],
    [s, c, 0],
    [0, 0, 1],
  ];
}

const IDENTITY: Mat = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * Every joint's position at one frame, skeleton units and axes. A joint's rotation channels compose in the
 * order listed (the BVH convention). Its position channels, where it has them, are its translation from the
 * parent in place of OFFSET: the Bandai Namco takes give every joint six channels whose positions repeat the
 * offsets, and adding the two (three.js's BVHLoader does) would double every bone.
 */
export function jointPositions(m: BvhMotion, frame: number): Vec3[] {
  const values = m.frames[frame];
  const rot: Mat[] = [];
  const pos: Vec3[] = [];
  for (const joint of m.joints) {
    const local: Vec3 = [...joint.offset];
    let r = IDENTITY;
    for (const [k, channel] of joint.channels.entries()) {
      const v = values[joint.firstChannel + k];
      const axis = channel[0] as 'X' | 'Y' | 'Z';
      if (channel.endsWith('position')) local['XYZ'.indexOf(axis)] = v;
      else if (channel.endsWith('rotation')) r = matMul(r, axisRotation(axis, v));
    }
    const parentRot = joint.parent < 0 ? IDENTITY : rot[joint.parent];
    const parentPos: Vec3 = joint.parent < 0 ? [0, 0, 0] : pos[joint.parent];
    pos.push(add(parentPos, matVec(parentRot, local)));
    rot.push(matMul(parentRot, r));
  }
  return pos;
}

/** The joints a punch is read from. */
export interface BvhRig {
  hips: string;
  /** The shoulder (glenohumeral) joints: the arm's extension is the hand's distance from them. */
  shoulders: Record<Side, string>;
  hands: Record<Side, string>;
}

/** The Bandai Namco Research Motion Dataset's skeleton (Shoulder_* there is the clavicle; UpperArm_* the shoulder). */
export const BANDAI_RIG: BvhRig = {
  hips: 'Hips',
  shoulders: { left: 'UpperArm_L', right: 'UpperArm_R' },
  hands: { left: 'Hand_L', right: 'Hand_R' },
};

/** BVH's Y-up axes to MuJoCo's z-up ones (a quarter turn about x: right-handed both). */
const zUp = (p: Vec3): Vec3 => [p[0], -p[2], p[1]];

function jointIndex(m: BvhMotion, name: string): number {
  const j = m.joints.findIndex((x) => x.name === name);
  if (j < 0) throw new BvhError(`BVH: no joint named ${name}`);
  return j;
}

/**
 * Metres per skeleton unit: the performer's shoulder height (the shoulder joints above the floor, Y = 0, at the
 * first frame) maps onto the avatar's. The takes' units are the skeleton's own, so its height sets the scale.
 */
export function metresPerUnit(m: BvhMotion, rig: BvhRig, avatarShoulderHeightM: number): number {
  const p = jointPositions(m, 0);
  const shoulderY = (p[jointIndex(m, rig.shoulders.left)][1] + p[jointIndex(m, rig.shoulders.right)][1]) / 2;
  if (!(shoulderY > 0)) throw new BvhError('BVH: the shoulders are not above the floor at the first frame');
  return avatarShoulderHeightM / shoulderY;
}

/** One hand through a take: its position relative to the hips, and the arm's extension, per frame. */
export interface HandPath {
  hand: Side;
  dtS: number;
  /** Hand − hips, metres, z up (the hips' translation removed: a step in does not count as punching). */
  pos: Vec3[];
  /** The hand's distance from its shoulder joint, m. */
  extensionM: number[];
}

export function handPath(m: BvhMotion, rig: BvhRig, hand: Side, mPerUnit: number): HandPath {
  const hips = jointIndex(m, rig.hips);
  const h = jointIndex(m, rig.hands[hand]);
  const sh = jointIndex(m, rig.shoulders[hand]);
  const pos: Vec3[] = [];
  const extensionM: number[] = [];
  for (let f = 0; f < m.frames.length; f++) {
    const p = jointPositions(m, f);
    pos.push(scale(zUp(sub(p[h], p[hips])), mPerUnit));
    extensionM.push(dist(p[h], p[sh]) * mPerUnit);
  }
  return { hand, dtS: m.frameTimeS, pos, extensionM };
}

/** A punch in a take, as frame indices of its hand's path. */
export interface MocapPunch {
  hand: Side;
  /** The hand leaves its guard: the extension rate last below START_RATE_SHARE of its peak. */
  start: number;
  /** The extension rate's peak. */
  peak: number;
  /** Full extension: the arm stops lengthening. */
  end: number;
  /** Back at the guard (findPunches: backAt). */
  back: number;
}

/** A punch's extension-rate peak is at least this share of the take's fastest (the guard hand's sway is not one). */
export const PUNCH_PEAK_SHARE = 0.5;
/** Peaks closer than this are one punch, s. */
export const PUNCH_MIN_GAP_S = 0.3;
/** A punch starts where its extension rate last fell below this share of its peak. */
export const START_RATE_SHARE = 0.1;

/** The hand is back at its guard once the arm is within this of its length at the punch's start, m. */
export const BACK_WITHIN_M = 0.03;

/**
 * Where the hand is back from a punch that reached full extension at frame `end`: the first frame the arm is
 * within BACK_WITHIN_M of its length at the punch's start again, else its shortest up to `limit` (the next punch's
 * start, or the take's end).
 */
function backAt(path: HandPath, p: MocapPunch, limit: number): number {
  const e = path.extensionM;
  let shortest = p.end;
  for (let k = p.end + 1; k <= limit; k++) {
    if (e[k] <= e[p.start] + BACK_WITHIN_M) return k;
    if (e[k] < e[shortest]) shortest = k;
  }
  return shortest;
}

/** The rate the arm lengthens at, m/s, by central differences (one-sided at the ends). */
function extensionRate(p: HandPath): number[] {
  const e = p.extensionM;
  const n = e.length;
  return e.map((_, k) => {
    const [lo, hi] = [Math.max(0, k - 1), Math.min(n - 1, k + 1)];
    return (e[hi] - e[lo]) / ((hi - lo) * p.dtS);
  });
}

/**
 * The punches of a take: peaks of a hand's extension rate (a punch lengthens the arm; its retraction and the
 * body's sway move the hand fast too, but do not), in time order, from the hands' paths.
 */
export function findPunches(paths: readonly HandPath[]): MocapPunch[] {
  const rates = paths.map(extensionRate);
  const threshold = PUNCH_PEAK_SHARE * Math.max(0, ...rates.flat());
  const punches: MocapPunch[] = [];
  for (const [i, path] of paths.entries()) {
    const r = rates[i];
    const n = r.length;
    const mine: MocapPunch[] = [];
    for (let k = 1; k < n - 1; k++) {
      if (r[k] < threshold || r[k] < r[k - 1] || r[k] < r[k + 1]) continue;
      const last = mine[mine.length - 1];
      if (last && (k - last.peak) * path.dtS < PUNCH_MIN_GAP_S) {
        if (r[k] > r[last.peak]) mine.pop();
        else continue;
      }
      let start = k;
      while (start > 0 && r[start - 1] > START_RATE_SHARE * r[k]) start--;
      if (start > 0) start--;
      let end = k;
      while (end < n - 1 && r[end + 1] > 0) end++;
      if (end < n - 1) end++;
      mine.push({ hand: path.hand, start, peak: k, end, back: end });
    }
    for (const [j, p] of mine.entries()) p.back = backAt(path, p, j + 1 < mine.length ? mine[j + 1].start : n - 1);
    punches.push(...mine);
  }
  return punches.sort((a, b) => a.start - b.start);
}

/**
 * A punch's path moved onto the avatar: from its guard hand to a target point, as a cubic through the take's
 * samples. The take's path is turned and scaled (one factor) so its start meets the guard and its full extension
 * the target, and its time is scaled by the same factor, so the speeds are the performer's (m/s). Its way back
 * is eased onto the guard by the end, where the hand's target gives way to the guard again.
 */
export interface RetargetedPunch {
  hand: Side;
  /** The samples' spacing, s: the take's frame time times the scale. */
  dtS: number;
  /** World points: the guard (index 1) … the target … the guard (index length − 2), and one beyond each end, whose
   * only use is the cubic's end tangents. */
  points: Vec3[];
  /** Start to full extension at the target, s. */
  arriveS: number;
  durationS: number;
  /** The take's distance over the avatar's: the time scale. */
  scale: number;
}

const unit = (v: Vec3): Vec3 => scale(v, 1 / norm(v));

/** An orthonormal frame along a direction: it, its horizontal left, and the up between (z up). */
function chordFrame(d: Vec3): [Vec3, Vec3, Vec3] {
  const e1 = unit(d);
  const side = cross([0, 0, 1], e1);
  // A vertical chord has no horizontal left: any horizontal does.
  const e2: Vec3 = norm(side) > 1e-9 ? unit(side) : [0, 1, 0];
  return [e1, e2, cross(e1, e2)];
}

const smoothstep = (x: number) => x * x * (3 - 2 * x);

export function retargetPunch(path: HandPath, punch: MocapPunch, from: Vec3, to: Vec3): RetargetedPunch {
  const last = path.pos.length - 1;
  const p = (k: number) => path.pos[Math.max(0, Math.min(last, k))];
  const chord = sub(p(punch.end), p(punch.start));
  const reach = sub(to, from);
  const s = norm(reach) / norm(chord);
  if (!Number.isFinite(s) || s <= 0) throw new Error('retargetPunch: the punch or the reach has no length');
  const src = chordFrame(chord);
  const dst = chordFrame(reach);
  const place = (q: Vec3): Vec3 => {
    const d = sub(q, p(punch.start));
    return add(
      from,
      scale(add(add(scale(dst[0], dot(d, src[0])), scale(dst[1], dot(d, src[1]))), scale(dst[2], dot(d, src[2]))), s),
    );
  };
  const residual = sub(place(p(punch.back)), from);
  const points: Vec3[] = [];
  for (let k = punch.start - 1; k <= punch.back + 1; k++) {
    const w = k <= punch.end ? 0 : k >= punch.back ? 1 : smoothstep((k - punch.end) / (punch.back - punch.end));
    points.push(sub(place(p(k)), scale(residual, w)));
  }
  const dtS = path.dtS * s;
  return {
    hand: punch.hand,
    dtS,
    points,
    arriveS: (punch.end - punch.start) * dtS,
    durationS: (punch.back - punch.start) * dtS,
    scale: s,
  };
}

/** Where a retargeted punch's hand is tS after its start (held at its ends outside), and its velocity. */
export function retargetedAt(r: RetargetedPunch, tS: number): HandTarget {
  const segments = r.points.length - 3;
  const x = Math.max(0, Math.min(segments, tS / r.dtS));
  const i = Math.min(segments - 1, Math.floor(x));
  const u = x - i;
  const [p0, p1, p2, p3] = [r.points[i], r.points[i + 1], r.points[i + 2], r.points[i + 3]];
  // Uniform Catmull-Rom: a cubic Hermite whose tangents are the neighbours' central differences.
  const m1 = scale(sub(p2, p0), 0.5);
  const m2 = scale(sub(p3, p1), 0.5);
  const [u2, u3] = [u * u, u * u * u];
  const pos = add(
    add(scale(p1, 2 * u3 - 3 * u2 + 1), scale(m1, u3 - 2 * u2 + u)),
    add(scale(p2, -2 * u3 + 3 * u2), scale(m2, u3 - u2)),
  );
  const held = tS < 0 || tS > r.durationS;
  const dpos = add(
    add(scale(p1, 6 * u2 - 6 * u), scale(m1, 3 * u2 - 4 * u + 1)),
    add(scale(p2, -6 * u2 + 6 * u), scale(m2, 3 * u2 - 2 * u)),
  );
  return { pos, vel: held ? [0, 0, 0] : scale(dpos, 1 / r.dtS) };
}

/** The fastest the hand moves on its way out (start to full extension), m/s, and when, s after the start. */
export function outwardPeak(r: RetargetedPunch, stepS = 1e-3): { speedMps: number; atS: number } {
  let best = { speedMps: 0, atS: 0 };
  for (let t = 0; t <= r.arriveS; t += stepS) {
    const v = norm(retargetedAt(r, t).vel);
    if (v > best.speedMps) best = { speedMps: v, atS: t };
  }
  return best;
}

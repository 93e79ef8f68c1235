// The figure's body parts, generated from the collision geoms' half-axes: each link's shapes in its geom's frame
// (x forward, y left, z up along the link, centred on the ellipsoid), coloured, and the rings of the bridges.
// Proportions beyond the geoms' sizes (a limb's taper, the glove's size, where the eyes sit) are ours.
import type { LinkName } from '../body/params';
import type { Vec3 } from '../math/vec';
import { capsule, ellipsoid, grid, profile, ringStack, type MeshData } from './figure-geometry';
import type { FigureStyle } from './figure-style';

/** Half-axes of one human's links (its geoms' sizes: forward, left, up), m. */
export type LinkSizes = Partial<Record<LinkName, ArrayLike<number>>>;

export interface ColouredPart {
  data: MeshData;
  colour: number;
}

/** Vertices around a limb, a torso and a head; rings per end cap and down a head. */
const LIMB_SEGMENTS = 10;
const CAP_RINGS = 3;
const BODY_SEGMENTS = 18;
const BODY_RINGS = 10;
const HEAD_SEGMENTS = 18;
const HEAD_RINGS = 12;
const FEATURE_SEGMENTS = 8;
const FEATURE_RINGS = 4;
export const EYE_SEGMENTS = 10;

/** Radii of the limbs at their joints, m: as fractions of the geom's thickness, so limbs meet without a step. */
export function jointRadii(s: LinkSizes): {
  shoulder: number;
  elbow: number;
  wrist: number;
  hip: number;
  knee: number;
  ankle: number;
} {
  const r = (l: LinkName) => s[l]?.[0] ?? 0;
  return {
    shoulder: 0.95 * r('upper_arm'),
    elbow: 0.8 * r('upper_arm'),
    wrist: 0.62 * r('forearm'),
    hip: 0.95 * r('thigh'),
    knee: 0.7 * r('thigh'),
    ankle: 0.62 * r('shank'),
  };
}

/** Rounds a profile off over the last `len` of t at either end (an elliptic quarter), so the pole closes smoothly. */
function roundEnds(t: number, bottomLen: number, topLen: number): number {
  const b = t < bottomLen ? Math.sqrt(1 - ((bottomLen - t) / bottomLen) ** 2) : 1;
  const u = 1 - t;
  const top = u < topLen ? Math.sqrt(1 - ((topLen - u) / topLen) ** 2) : 1;
  return b * top;
}

const smooth = (x: number) => {
  const c = Math.max(0, Math.min(1, x));
  return c * c * (3 - 2 * c);
};

/** The torso's half-widths at t (0 = the lumbar joint, 1 = the shoulder line): waist to broad chest to shoulders. */
export function torsoAt(s: ArrayLike<number>): (t: number) => { rx: number; ry: number } {
  return (t) => {
    const k = roundEnds(t, 0.04, 0.3);
    return { rx: s[0] * (0.8 + 0.2 * smooth(t / 0.6)) * k, ry: s[1] * (0.8 + 0.24 * smooth(t / 0.8)) * k };
  };
}

/** The torso rises this many half-heights above its centre: the slope from the shoulders up to the neck. */
const TORSO_TOP = 1.4;

/** The pelvis's half-widths at t (0 = its bottom, 1 = the lumbar joint): hips narrowing to the waistline. */
export function pelvisAt(s: ArrayLike<number>): (t: number) => { rx: number; ry: number } {
  return (t) => {
    const k = roundEnds(t, 0.3, 0.02);
    return { rx: s[0] * (0.92 - 0.14 * t) * k, ry: s[1] * (1 - 0.22 * t * t) * k };
  };
}
/** The pelvis reaches this many of its half-heights below its centre (the seat of the shorts). */
const PELVIS_BOTTOM = 1.25;

/** The head's half-widths at polar angle φ from the crown: an egg with a narrower jaw. */
function headAt(s: ArrayLike<number>, phi: number): { rx: number; ry: number; z: number } {
  const c = Math.cos(phi);
  const jaw = c < 0 ? -c : 0;
  return {
    z: s[2] * c,
    rx: s[0] * Math.sin(phi) * (1 - 0.08 * jaw),
    ry: s[1] * Math.sin(phi) * (1 - 0.28 * jaw ** 1.5),
  };
}

/** The front of the head's surface at height z and lateral offset y (head frame), m. */
function faceX(s: ArrayLike<number>, y: number, z: number): number {
  const { rx, ry } = headAt(s, Math.acos(Math.max(-1, Math.min(1, z / s[2]))));
  return rx * Math.sqrt(Math.max(0, 1 - (y / ry) ** 2));
}

/** An eye's radius and its centre in the head's frame (left eye; the right mirrors y), m. */
export function eyePlacement(s: ArrayLike<number>): { radius: number; centre: Vec3 } {
  const radius = 0.17 * s[1];
  const y = 0.36 * s[1];
  const z = 0.1 * s[2];
  return { radius, centre: [faceX(s, y, z) - 0.45 * radius, y, z] };
}

/** The glove's fist: its centre and half-axes in the hand's frame, m (a boxing glove is far bigger than a hand). */
export function glovePlacement(s: ArrayLike<number>): { centre: Vec3; halfAxes: Vec3 } {
  const l = 2 * s[2];
  return { centre: [0.1 * l, 0, -0.2 * s[2]], halfAxes: [0.3 * l, 0.27 * l, 0.38 * l] };
}

/** The neck's radius, m, from the head's width. */
export function neckRadiusM(head: ArrayLike<number>): number {
  return 0.74 * head[1];
}

/** A ring in a part's frame for a bridge: centre, half-widths, its normal along +z of that frame. */
export interface LocalRing {
  centre: Vec3;
  rx: number;
  ry: number;
}

/** The neck's end rings: on top of the chest (chest frame) and under the skull, behind the jaw (head frame). */
export function neckRings(chest: ArrayLike<number>, head: ArrayLike<number>): { chest: LocalRing; head: LocalRing } {
  const r = neckRadiusM(head);
  return {
    chest: { centre: [-0.12 * chest[0], 0, 1.15 * chest[2]], rx: 0.92 * r, ry: r },
    head: { centre: [-0.22 * head[0], 0, -0.5 * head[2]], rx: 0.92 * r, ry: 0.95 * r },
  };
}

/** The abdomen's end rings: inside the pelvis's top (waist frame) and the torso's bottom (chest frame). */
export function abdomenRings(
  waist: ArrayLike<number>,
  chest: ArrayLike<number>,
): { waist: LocalRing; chest: LocalRing } {
  const tw = 0.85;
  const zw = waist[2] * (-PELVIS_BOTTOM + tw * (1 + PELVIS_BOTTOM));
  const pw = pelvisAt(waist)(tw);
  const tc = 0.12;
  const pc = torsoAt(chest)(tc);
  return {
    waist: { centre: [0, 0, zw], rx: 0.95 * pw.rx, ry: 0.95 * pw.ry },
    chest: { centre: [0, 0, chest[2] * (tc * (1 + TORSO_TOP) - 1)], rx: 0.95 * pc.rx, ry: 0.95 * pc.ry },
  };
}

/** The coloured shapes of one link, in its geom's frame. */
export function linkParts(link: LinkName, sizes: LinkSizes, style: FigureStyle): ColouredPart[] {
  const s = sizes[link];
  if (!s) return [];
  const j = jointRadii(sizes);
  const part = (data: MeshData, colour: number): ColouredPart => ({ data, colour });
  switch (link) {
    case 'head':
      return headParts(s, style);
    case 'chest':
      return [
        part(
          ringStack(
            profile(-s[2], TORSO_TOP * s[2], BODY_RINGS + 2, torsoAt(s)),
            TORSO_TOP * s[2],
            -s[2],
            BODY_SEGMENTS,
            2.4,
          ),
          style.shirt,
        ),
      ];
    case 'waist':
      return [
        part(
          ringStack(
            profile(-PELVIS_BOTTOM * s[2], s[2], BODY_RINGS, pelvisAt(s)),
            s[2],
            -PELVIS_BOTTOM * s[2],
            BODY_SEGMENTS,
            2.3,
          ),
          style.shorts,
        ),
      ];
    case 'upper_arm':
      return [
        part(capsule(s[2], j.shoulder, -s[2], j.elbow, LIMB_SEGMENTS, CAP_RINGS), style.skin),
        // A short sleeve: the shirt reads as a shirt from the front.
        part(capsule(s[2], 1.22 * j.shoulder, 0.3 * s[2], 1.08 * j.shoulder, LIMB_SEGMENTS, CAP_RINGS), style.shirt),
      ];
    case 'forearm':
      return [part(capsule(s[2], j.elbow, -s[2], j.wrist, LIMB_SEGMENTS, CAP_RINGS), style.skin)];
    case 'hand': {
      const g = glovePlacement(s);
      const l = 2 * s[2];
      return [
        part(ellipsoid(g.centre, g.halfAxes, 14, 9), style.glove),
        part(
          ellipsoid([0.26 * l, 0, 0.02 * l], [0.1 * l, 0.12 * l, 0.2 * l], FEATURE_SEGMENTS, FEATURE_RINGS),
          style.glove,
        ),
        part(capsule(1.1 * s[2], 0.2 * l, 0.35 * s[2], 0.22 * l, LIMB_SEGMENTS, 2), style.glove),
        // The white band round the cuff, where the laces would be.
        part(capsule(0.75 * s[2], 0.215 * l, 0.6 * s[2], 0.215 * l, LIMB_SEGMENTS, 2), style.cuff),
      ];
    }
    case 'thigh':
      return [
        part(capsule(s[2], j.hip, -s[2], j.knee, LIMB_SEGMENTS, CAP_RINGS), style.skin),
        part(capsule(s[2], 1.1 * j.hip, 0.05 * s[2], 0.6 * (j.hip + j.knee), LIMB_SEGMENTS, CAP_RINGS), style.shorts),
      ];
    case 'shank':
      return [part(capsule(s[2], j.knee, -s[2], j.ankle, LIMB_SEGMENTS, CAP_RINGS), style.skin)];
    // The shoe: the foot's and the toe's ellipsoids stretched along x until they overlap into one shoe.
    case 'foot':
      return [part(ellipsoid([0.2 * s[0], 0, 0], [1.3 * s[0], 1.15 * s[1], 1.1 * s[2]], LIMB_SEGMENTS, 6), style.shoe)];
    case 'toe':
      return [
        part(ellipsoid([-0.3 * s[0], 0, 0], [1.35 * s[0], 1.05 * s[1], 1.2 * s[2]], LIMB_SEGMENTS, 5), style.shoe),
      ];
  }
}

function headParts(s: ArrayLike<number>, style: FigureStyle): ColouredPart[] {
  const rings = [];
  for (let i = 1; i <= HEAD_RINGS; i++) {
    const h = headAt(s, (Math.PI * i) / (HEAD_RINGS + 1));
    rings.push({ z: h.z, rx: h.rx, ry: h.ry });
  }
  const feature = (c: Vec3, a: Vec3) => ellipsoid(c, a, FEATURE_SEGMENTS, FEATURE_RINGS);
  const ear = (side: 1 | -1) => feature([-0.05 * s[0], side * 0.97 * s[1], 0], [0.16 * s[0], 0.1 * s[1], 0.2 * s[2]]);
  return [
    { data: ringStack(rings, s[2], -s[2], HEAD_SEGMENTS), colour: style.skin },
    { data: hairCap(s), colour: style.hair },
    {
      data: feature([faceX(s, 0, -0.1 * s[2]), 0, -0.1 * s[2]], [0.16 * s[0], 0.12 * s[1], 0.18 * s[2]]),
      colour: style.skin,
    },
    {
      data: feature([faceX(s, 0, -0.5 * s[2]) - 0.03 * s[0], 0, -0.5 * s[2]], [0.08 * s[0], 0.3 * s[1], 0.05 * s[2]]),
      colour: style.lips,
    },
    { data: ear(1), colour: style.skin },
    { data: ear(-1), colour: style.skin },
  ];
}

/**
 * The hair: the top of a slightly larger egg down to a hairline that is high on the forehead and low at the back
 * of the head (its polar angle from the crown varies round the head).
 */
function hairCap(s: ArrayLike<number>): MeshData {
  const a: Vec3 = [1.07 * s[0], 1.07 * s[1], 1.04 * s[2]];
  const rows = 7;
  const hairline = (th: number) => Math.PI * (0.5 - 0.22 * Math.cos(th));
  return grid(
    rows,
    HEAD_SEGMENTS,
    (i, th) => {
      const phi = (hairline(th) * (i + 1)) / rows;
      return [a[0] * Math.sin(phi) * Math.cos(th), a[1] * Math.sin(phi) * Math.sin(th), a[2] * Math.cos(phi)];
    },
    [0, 0, a[2]],
    [0, 0, 0],
  );
}

/** One eye in its own frame (x = where it looks): the white and, in front, the iris. */
export function eyeParts(radius: number, style: FigureStyle): ColouredPart[] {
  return [
    { data: ellipsoid([0, 0, 0], [radius, radius, radius], EYE_SEGMENTS, 7), colour: 0xf4f1ea },
    {
      data: ellipsoid([0.72 * radius, 0, 0], [0.34 * radius, 0.56 * radius, 0.56 * radius], EYE_SEGMENTS, 4),
      colour: style.iris,
    },
  ];
}

// Where each body and joint sits, from the Table 2 link sizes and the body height (paper appendix A).
// Frames: the human's own frame, x forward, y left, z up, standing straight with arms hanging.
// Our choice where the paper is silent: links meet end to end along the vertical, the hip joints sit at the
// bottom of the waist ellipsoid, the shoulders at the top of the chest, and the gap from the chest to the
// head (the neck, which Table 2 has no link for) is what makes the top of the head equal the body height.
import { BODY_PARAMS, type LinkName, type Vec3 } from './params';

/** Half-axes (MuJoCo ellipsoid size) of a link in the human frame, metres. */
export function halfAxesM(link: LinkName, heightM: number): Vec3 {
  const [left, up, forward] = BODY_PARAMS.links[link].axesRatio;
  return [(forward * heightM) / 2, (left * heightM) / 2, (up * heightM) / 2];
}

export function linkMassKg(link: LinkName, weightKg: number): number {
  return (BODY_PARAMS.links[link].massPercent / 100) * weightKg;
}

/** Full vertical extent of a link, metres. */
function tall(link: LinkName, h: number): number {
  return 2 * halfAxesM(link, h)[2];
}

export interface BodyPlacement {
  /** Body frame (= the joint to its parent) relative to the parent body frame. */
  pos: Vec3;
  /** Geom centre relative to the body frame. */
  geomPos: Vec3;
}

export interface Layout {
  waistHeightM: number;
  shoulderHeightM: number;
  headCentreHeightM: number;
  /** Placement by link, for the left side (the right side mirrors y). */
  place: Record<LinkName, BodyPlacement>;
  armLengthM: number;
  /** Hip to knee and knee to ankle, m. */
  thighM: number;
  shankM: number;
}

/** Fraction of the foot's length behind the ankle. */
const HEEL_FRACTION = 0.25;

export function layout(heightM: number): Layout {
  const h = heightM;
  const ax = (l: LinkName) => halfAxesM(l, h);
  const ankle = tall('foot', h);
  const knee = ankle + tall('shank', h);
  const hip = knee + tall('thigh', h);
  const waistCentre = hip + ax('waist')[2];
  const lumbar = hip + tall('waist', h);
  const shoulder = lumbar + tall('chest', h);
  const headCentre = h - ax('head')[2];
  const foot = ax('foot');
  const place: Record<LinkName, BodyPlacement> = {
    waist: { pos: [0, 0, waistCentre], geomPos: [0, 0, 0] },
    chest: { pos: [0, 0, ax('waist')[2]], geomPos: [0, 0, ax('chest')[2]] },
    head: { pos: [0, 0, tall('chest', h)], geomPos: [0, 0, headCentre - shoulder] },
    upper_arm: {
      pos: [0, ax('chest')[1] + ax('upper_arm')[1], tall('chest', h)],
      geomPos: [0, 0, -ax('upper_arm')[2]],
    },
    forearm: { pos: [0, 0, -tall('upper_arm', h)], geomPos: [0, 0, -ax('forearm')[2]] },
    hand: { pos: [0, 0, -tall('forearm', h)], geomPos: [0, 0, -ax('hand')[2]] },
    thigh: { pos: [0, ax('waist')[1] - ax('thigh')[1], -ax('waist')[2]], geomPos: [0, 0, -ax('thigh')[2]] },
    shank: { pos: [0, 0, -tall('thigh', h)], geomPos: [0, 0, -ax('shank')[2]] },
    foot: { pos: [0, 0, -tall('shank', h)], geomPos: [foot[0] * (1 - 2 * HEEL_FRACTION), 0, -foot[2]] },
    toe: {
      pos: [foot[0] * 2 * (1 - HEEL_FRACTION), 0, -2 * foot[2] + ax('toe')[2]],
      geomPos: [ax('toe')[0], 0, 0],
    },
  };
  return {
    waistHeightM: waistCentre,
    shoulderHeightM: shoulder,
    headCentreHeightM: headCentre,
    place,
    armLengthM: tall('upper_arm', h) + tall('forearm', h) + tall('hand', h),
    thighM: tall('thigh', h),
    shankM: tall('shank', h),
  };
}

/**
 * Default VH–avatar distance: the avatar's straight arm, aimed from its shoulder, just reaches the front of
 * the VH's head (docs/design-notes.md §2: about 0.8 m).
 */
export function defaultDistanceM(heightM: number): number {
  const l = layout(heightM);
  const shoulderY = l.place.upper_arm.pos[1];
  const rise = l.headCentreHeightM - l.shoulderHeightM;
  const reach2 = l.armLengthM ** 2 - shoulderY ** 2 - rise ** 2;
  return halfAxesM('head', heightM)[0] + Math.sqrt(Math.max(reach2, 0));
}

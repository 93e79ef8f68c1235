// Calibration: how the SPIDAR-H's device frame maps onto the MuJoCo world, and the geometry the page uses
// to turn encoder counts into grip positions. Device frame (§4.1): x the user's right, y forward (towards
// the screen), z up. World: the avatar stands at (D, 0) facing −x, so the user's right is world +y and
// forward is world −x. A grip at its calibrated home maps onto the avatar's guard hand; moves from home
// are rotated (and scaled) into the world.
import { BODY_TEXT } from '../../body/role-labels';
import { defineCatalog, fill } from '../../i18n/catalog';
import { mulMat3, mulMat3T, type Mat3 } from '../../math/mat3';
import { add, dot, scale, sub, type Vec3 } from '../../math/vec';
import type { MessageFields } from './codec';
import type { Label } from '../../schema/param';
import { LabelledError, labelOf, shownValue } from './labels';
import { HAND_INDEX, HANDS, WIRES_PER_HAND } from './protocol';

/** Rows of the rotation device → world for a user facing the VH through the avatar's eyes. */
export const DEVICE_TO_WORLD: Mat3 = [
  [0, -1, 0],
  [1, 0, 0],
  [0, 0, 1],
];

/** Wire exit points, homes and encoder scale, device frame, m: from INFO, or measured. */
export interface DeviceGeometry {
  /** [hand][wire] anchor, hand 0 = right. */
  anchors: Vec3[][];
  /** [hand] grip centre where the encoders read zero. */
  home: Vec3[];
  metresPerCount: number;
  gripRadiusM: number;
}

export interface Calibration {
  format: typeof CALIBRATION_FORMAT;
  deviceId: number;
  geometry: DeviceGeometry;
  /** Rows of the rotation device → world (the axis mapping). */
  deviceToWorld: Mat3;
  /** World metres per device metre (1: life-size, as the paper). */
  scale: number;
  /** [hand] grip centre, device frame, that maps onto the avatar's guard hand (captured by Calibrate). */
  homeDevice: Vec3[];
  /** When Calibrate captured homeDevice (ISO time); null while it is the device's own home. */
  calibratedAt: string | null;
}

export const CALIBRATION_FORMAT = 'rvh.spidar-calibration.v1';

/** Calibrate needs the grips this still: every sample within this distance of their mean, m. */
export const CALIBRATION_MAX_SPREAD_M = 0.01;
/** Calibrate averages this many STATE samples (0.1 s at the default 500 Hz). */
export const CALIBRATION_SAMPLES = 50;

const ROTATION_TOLERANCE = 1e-3;
const SCALE_RANGE = [0.25, 4] as const;

/** A SPIDAR-H frame is about 1–3 m wide (§4.1's default is a 2 m cube), centred on the device origin, m. */
export const FRAME_WIDTH_RANGE_M = [1, 3] as const;
/** Wire pulleys from 5 to 50 mm across (§4.1: 20 mm), m. */
const PULLEY_DIAMETER_RANGE_M = [0.005, 0.05] as const;
/** Encoder counts per pulley turn: 100 to 10,000 lines in ×4 quadrature (§4.1: 500 lines, 2000 counts). */
const COUNTS_PER_TURN_RANGE = [400, 40_000] as const;
/** Wire paid out per encoder count, π × pulley diameter / counts per turn over those ranges: 3.9e-7 … 3.9e-4 m. */
export const METRES_PER_COUNT_RANGE = [
  (Math.PI * PULLEY_DIAMETER_RANGE_M[0]) / COUNTS_PER_TURN_RANGE[1],
  (Math.PI * PULLEY_DIAMETER_RANGE_M[1]) / COUNTS_PER_TURN_RANGE[0],
] as const;
/** A grip's radius, from a point to a 10 cm ball held in the hand (§4.1: 3 cm), m. */
export const GRIP_RADIUS_RANGE_M = [0, 0.1] as const;

export class CalibrationError extends LabelledError {}

function fail(why: Label): never {
  throw new CalibrationError(why);
}

export const CALIBRATION_TEXT = defineCatalog('spidar calibration', {
  fewSamples: {
    en: 'only {n} positions of the {side} grip were readable; hold both grips inside the frame',
    ja: '{side}グリップの位置が {n} 回しか読めませんでした。両方のグリップをフレームの内側で持ってください',
  },
  moved: {
    en: 'the {side} grip moved {mm} mm while calibrating; hold both grips still at home and press Calibrate again',
    ja: 'キャリブレーション中に{side}グリップが {mm} mm 動きました。両方のグリップをホームで静止させて、もう一度「キャリブレーション」を押してください',
  },
  restarted: { en: 'calibration restarted', ja: 'キャリブレーションをやり直しました' },
  outOfRange: {
    en: '{field} must be {range}; got {got}',
    ja: '{field} は{range}でなければなりません（値：{got}）',
  },
  // A field's path with which one it is: English in both languages, as the file's field names are.
  anchorExtent: {
    en: "geometry.anchors[{hand}] (the {side} hand's {axis} extent)",
    ja: "geometry.anchors[{hand}] (the {side} hand's {axis} extent)",
  },
  grip: { en: '{field}[{hand}] (the {side} grip)', ja: '{field}[{hand}] (the {side} grip)' },
  anchorRange: {
    en: "within ±{half} m of the frame's centre on each axis (a SPIDAR-H frame is {min}–{max} m wide)",
    ja: '各軸でフレーム中心から ±{half} m 以内（SPIDAR-H のフレームは幅 {min}〜{max} m）',
  },
  extentRange: { en: "{min}–{max} m (the frame's width)", ja: '{min}〜{max} m（フレームの幅）' },
  insideFrame: { en: 'inside the frame ({box} m)', ja: 'フレームの内側（{box} m）' },
  metresPerCountRange: {
    en: 'from {min} to {max} m per count (a {pulleyMin}–{pulleyMax} mm pulley, {countsMin}–{countsMax} counts a turn)',
    ja: '1 カウントあたり {min}〜{max} m（プーリー径 {pulleyMin}〜{pulleyMax} mm、1 回転 {countsMin}〜{countsMax} カウント）',
  },
  range: { en: 'from {min} to {max}', ja: '{min}〜{max}' },
  rangeM: { en: 'from {min} to {max} m', ja: '{min}〜{max} m' },
  rows: {
    en: 'deviceToWorld must be 3 rows of 3 numbers',
    ja: 'deviceToWorld は 3 つの数からなる行を 3 行並べたものです',
  },
  notRotation: {
    en: 'deviceToWorld must be a rotation (orthonormal rows)',
    ja: 'deviceToWorld は回転（正規直交な行）でなければなりません',
  },
  mirror: {
    en: 'deviceToWorld must be a rotation, not a mirror (both frames are right-handed)',
    ja: 'deviceToWorld は鏡映ではなく回転でなければなりません（どちらの座標系も右手系です）',
  },
  noGeometry: { en: 'geometry is missing', ja: 'geometry がありません' },
  anchorsShape: {
    en: 'geometry.anchors must be {hands} hands × {wires} wires × xyz',
    ja: 'geometry.anchors は {hands} 手 × {wires} 本のワイヤ × xyz の数です',
  },
  points: { en: '{field} must be {n} points', ja: '{field} は {n} 点です' },
  notJson: { en: 'the file is not JSON ({why})', ja: 'ファイルが JSON ではありません（{why}）' },
  notCalibration: {
    en: 'not a SPIDAR-H calibration (format must be "{format}")',
    ja: 'SPIDAR-H のキャリブレーションではありません（format は "{format}" です）',
  },
  deviceId: { en: 'deviceId must be a whole number', ja: 'deviceId は 0 以上の整数です' },
  calibratedAt: { en: 'calibratedAt must be a date or null', ja: 'calibratedAt は日時か null です' },
  storedIgnored: {
    en: 'The stored SPIDAR-H calibration was ignored: {why}.',
    ja: '保存されていた SPIDAR-H のキャリブレーションは使いませんでした：{why}。',
  },
  notSaved: {
    en: 'it could not be saved in this browser ({why}), so it was not applied',
    ja: 'このブラウザに保存できなかったため、適用しませんでした（{why}）',
  },
});

export function geometryFromInfo(info: MessageFields['INFO']): DeviceGeometry {
  return {
    anchors: info.anchors.map((hand) => hand.map((a) => [a[0], a[1], a[2]] as Vec3)),
    home: info.home.map((h) => [h[0], h[1], h[2]] as Vec3),
    metresPerCount: info.metres_per_count,
    gripRadiusM: info.grip_radius,
  };
}

export function defaultCalibration(deviceId: number, geometry: DeviceGeometry): Calibration {
  return {
    format: CALIBRATION_FORMAT,
    deviceId,
    geometry,
    deviceToWorld: DEVICE_TO_WORLD,
    scale: 1,
    homeDevice: geometry.home.map((h) => [...h] as Vec3),
    calibratedAt: null,
  };
}

/** Wire lengths of one hand from its encoder counts (§4.2): |home − anchor| + count × metres per count. */
export function lengthsFromCounts(
  hand: { anchors: readonly Vec3[]; home: Vec3; metresPerCount: number },
  counts: readonly number[],
): number[] {
  return hand.anchors.map((a, i) => Math.hypot(...sub(hand.home, a)) + counts[i] * hand.metresPerCount);
}

/** The world position of a device-frame grip centre: the avatar's guard hand plus the rotated move from home. */
export function gripToWorld(cal: Calibration, hand: number, pDevice: Vec3, guardWorld: Vec3): Vec3 {
  return add(guardWorld, scale(mulMat3(cal.deviceToWorld, sub(pDevice, cal.homeDevice[hand])), cal.scale));
}

/** The device-frame grip centre that maps onto a world point (the inverse of gripToWorld). */
export function worldToGrip(cal: Calibration, hand: number, pWorld: Vec3, guardWorld: Vec3): Vec3 {
  return add(cal.homeDevice[hand], mulMat3T(cal.deviceToWorld, scale(sub(pWorld, guardWorld), 1 / cal.scale)));
}

export function velocityToWorld(cal: Calibration, vDevice: Vec3): Vec3 {
  return scale(mulMat3(cal.deviceToWorld, vDevice), cal.scale);
}

/** A world force on the user's hand in the device frame (rotation only: newtons are not scaled). */
export function forceToDevice(cal: Calibration, fWorld: Vec3): Vec3 {
  return mulMat3T(cal.deviceToWorld, fWorld);
}

/** A device hand index's side in words. */
const sideOf = (hand: number): Label => (hand === HAND_INDEX.right ? BODY_TEXT.right : BODY_TEXT.left);

/** The guided step: the grips held still at home; samples[hand] are recent grip centres, device frame. */
export function calibrateHome(cal: Calibration, samples: readonly (readonly Vec3[])[], now: Date): Calibration {
  const homeDevice = samples.map((list, hand) => {
    if (list.length < CALIBRATION_SAMPLES)
      fail(fill(CALIBRATION_TEXT.fewSamples, { n: list.length, side: sideOf(hand) }));
    const mean = scale(
      list.reduce<Vec3>((s, p) => add(s, p), [0, 0, 0]),
      1 / list.length,
    );
    const spread = Math.max(...list.map((p) => Math.hypot(...sub(p, mean))));
    if (spread > CALIBRATION_MAX_SPREAD_M)
      fail(fill(CALIBRATION_TEXT.moved, { mm: (spread * 1000).toFixed(0), side: sideOf(hand) }));
    return mean;
  });
  const out = { ...cal, homeDevice, calibratedAt: now.toISOString() };
  checkHomes(out.homeDevice, 'homeDevice', out.geometry);
  return out;
}

// ---- Ranges and JSON (export, import, localStorage) ----

const isNum = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isVec3 = (v: unknown): v is Vec3 => Array.isArray(v) && v.length === 3 && v.every(isNum);
const AXES = ['x', 'y', 'z'] as const;

/** A field outside its range: the one message names the field, the range and what it got. */
function outOfRange(field: string | Label, range: Label, got: unknown): never {
  return fail(fill(CALIBRATION_TEXT.outOfRange, { field, range, got: shownValue(got) }));
}

/** Each hand's anchors within the frame: every coordinate within its half-width, spanning 1–3 m along each axis. */
function checkAnchors(anchors: readonly (readonly Vec3[])[]): void {
  const [minW, maxW] = FRAME_WIDTH_RANGE_M;
  const half = maxW / 2;
  anchors.forEach((hand, h) => {
    hand.forEach((a, w) => {
      if (a.some((c) => Math.abs(c) > half))
        outOfRange(
          `geometry.anchors[${h}][${w}]`,
          fill(CALIBRATION_TEXT.anchorRange, { half, min: minW, max: maxW }),
          a,
        );
    });
    AXES.forEach((axis, i) => {
      const span = Math.max(...hand.map((a) => a[i])) - Math.min(...hand.map((a) => a[i]));
      if (span < minW)
        outOfRange(
          fill(CALIBRATION_TEXT.anchorExtent, { hand: h, side: sideOf(h).en, axis }),
          fill(CALIBRATION_TEXT.extentRange, { min: minW, max: maxW }),
          Number(span.toPrecision(3)),
        );
    });
  });
}

/** Grip centres inside their hand's workspace: the anchors' bounding box shrunk by the grip radius (§4.3). */
function checkHomes(homes: readonly Vec3[], field: string, g: DeviceGeometry): void {
  homes.forEach((p, h) => {
    const lo = AXES.map((_, i) => Math.min(...g.anchors[h].map((a) => a[i])) + g.gripRadiusM);
    const hi = AXES.map((_, i) => Math.max(...g.anchors[h].map((a) => a[i])) - g.gripRadiusM);
    if (p.some((c, i) => c < lo[i] || c > hi[i])) {
      const box = AXES.map((a, i) => `${a} ${lo[i].toFixed(2)}…${hi[i].toFixed(2)}`).join(', ');
      outOfRange(
        fill(CALIBRATION_TEXT.grip, { field, hand: h, side: sideOf(h).en }),
        fill(CALIBRATION_TEXT.insideFrame, { box }),
        p,
      );
    }
  });
}

function checkRotation(m: unknown): Mat3 {
  if (!Array.isArray(m) || m.length !== 3 || !m.every(isVec3)) fail(CALIBRATION_TEXT.rows);
  const r = m as Mat3;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      if (Math.abs(dot(r[i], r[j]) - (i === j ? 1 : 0)) > ROTATION_TOLERANCE) fail(CALIBRATION_TEXT.notRotation);
  const det = dot(r[0], [
    r[1][1] * r[2][2] - r[1][2] * r[2][1],
    r[1][2] * r[2][0] - r[1][0] * r[2][2],
    r[1][0] * r[2][1] - r[1][1] * r[2][0],
  ]);
  if (det < 0) fail(CALIBRATION_TEXT.mirror);
  return r.map((row) => [...row] as Vec3) as Mat3;
}

/** A device geometry (a calibration file's, or INFO's) checked field by field, with physical ranges. */
export function checkGeometry(g: unknown): DeviceGeometry {
  const o = g as Partial<DeviceGeometry> | null;
  if (!o || typeof o !== 'object') fail(CALIBRATION_TEXT.noGeometry);
  if (
    !Array.isArray(o.anchors) ||
    o.anchors.length !== HANDS ||
    !o.anchors.every((h) => Array.isArray(h) && h.length === WIRES_PER_HAND && h.every(isVec3))
  )
    fail(fill(CALIBRATION_TEXT.anchorsShape, { hands: HANDS, wires: WIRES_PER_HAND }));
  if (!Array.isArray(o.home) || o.home.length !== HANDS || !o.home.every(isVec3))
    fail(fill(CALIBRATION_TEXT.points, { field: 'geometry.home', n: HANDS }));
  const [minC, maxC] = METRES_PER_COUNT_RANGE;
  if (!isNum(o.metresPerCount) || o.metresPerCount < minC || o.metresPerCount > maxC)
    outOfRange(
      'geometry.metresPerCount',
      fill(CALIBRATION_TEXT.metresPerCountRange, {
        min: minC.toExponential(1),
        max: maxC.toExponential(1),
        pulleyMin: PULLEY_DIAMETER_RANGE_M[0] * 1000,
        pulleyMax: PULLEY_DIAMETER_RANGE_M[1] * 1000,
        countsMin: COUNTS_PER_TURN_RANGE[0],
        countsMax: COUNTS_PER_TURN_RANGE[1],
      }),
      o.metresPerCount,
    );
  const [minR, maxR] = GRIP_RADIUS_RANGE_M;
  if (!isNum(o.gripRadiusM) || o.gripRadiusM < minR || o.gripRadiusM > maxR)
    outOfRange('geometry.gripRadiusM', fill(CALIBRATION_TEXT.rangeM, { min: minR, max: maxR }), o.gripRadiusM);
  const out: DeviceGeometry = {
    anchors: o.anchors.map((h) => h.map((a) => [...a] as Vec3)),
    home: o.home.map((h) => [...h] as Vec3),
    metresPerCount: o.metresPerCount,
    gripRadiusM: o.gripRadiusM,
  };
  checkAnchors(out.anchors);
  checkHomes(out.home, 'geometry.home', out);
  return out;
}

/** A calibration from JSON (an exported file or localStorage), checked field by field, with physical ranges. */
export function parseCalibration(json: unknown): Calibration {
  let o: Partial<Calibration> | null;
  try {
    o = (typeof json === 'string' ? JSON.parse(json) : json) as Partial<Calibration> | null;
  } catch (e) {
    return fail(fill(CALIBRATION_TEXT.notJson, { why: labelOf(e) }));
  }
  if (!o || typeof o !== 'object' || o.format !== CALIBRATION_FORMAT)
    fail(fill(CALIBRATION_TEXT.notCalibration, { format: CALIBRATION_FORMAT }));
  if (!Number.isInteger(o.deviceId) || (o.deviceId as number) < 0) fail(CALIBRATION_TEXT.deviceId);
  if (!isNum(o.scale) || o.scale < SCALE_RANGE[0] || o.scale > SCALE_RANGE[1])
    outOfRange('scale', fill(CALIBRATION_TEXT.range, { min: SCALE_RANGE[0], max: SCALE_RANGE[1] }), o.scale);
  if (!Array.isArray(o.homeDevice) || o.homeDevice.length !== HANDS || !o.homeDevice.every(isVec3))
    fail(fill(CALIBRATION_TEXT.points, { field: 'homeDevice', n: HANDS }));
  if (o.calibratedAt !== null && typeof o.calibratedAt !== 'string') fail(CALIBRATION_TEXT.calibratedAt);
  const geometry = checkGeometry(o.geometry);
  const homeDevice = o.homeDevice.map((h) => [...h] as Vec3);
  checkHomes(homeDevice, 'homeDevice', geometry);
  return {
    format: CALIBRATION_FORMAT,
    deviceId: o.deviceId as number,
    geometry,
    deviceToWorld: checkRotation(o.deviceToWorld),
    scale: o.scale,
    homeDevice,
    calibratedAt: o.calibratedAt ?? null,
  };
}

export const calibrationJson = (cal: Calibration): string => JSON.stringify(cal, null, 2);

const STORAGE_KEY = 'rvh.spidar.calibrations.v1';

/**
 * Where calibrations are kept: localStorage, whose setItem throws when it cannot write (quota), or the haptic
 * worker's (it has none), whose writes the page makes: a promise, rejected when the page's localStorage refused.
 */
export interface CalibrationStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void | Promise<void>;
}

/** Calibrations in localStorage, one per device id. */
export class CalibrationStore {
  constructor(private readonly storage: CalibrationStorage | undefined) {}

  private all(): Record<string, unknown> {
    try {
      const parsed: unknown = JSON.parse(this.storage?.getItem(STORAGE_KEY) ?? '{}');
      return parsed && typeof parsed === 'object' ? (parsed as Record<string, unknown>) : {};
    } catch {
      return {};
    }
  }

  /** The stored calibration of a device; a stored one that no longer validates is reported, not used. */
  load(deviceId: number): { calibration?: Calibration; warning?: Label } {
    const stored = this.all()[String(deviceId)];
    if (stored === undefined) return {};
    try {
      return { calibration: parseCalibration(stored) };
    } catch (e) {
      return { warning: fill(CALIBRATION_TEXT.storedIgnored, { why: labelOf(e) }) };
    }
  }

  /**
   * Keep a calibration for its device. If the browser will not store it (e.g. quota) a CalibrationError says why:
   * thrown at once by localStorage, or the rejection of the promise returned for a write the page makes (the
   * haptic worker's), which resolves once the page has stored it. Undefined: stored already.
   */
  save(cal: Calibration): Promise<void> | undefined {
    try {
      const written: unknown = this.storage?.setItem(
        STORAGE_KEY,
        JSON.stringify({ ...this.all(), [String(cal.deviceId)]: cal }),
      );
      return written instanceof Promise ? written.then(undefined, notSaved) : undefined;
    } catch (e) {
      notSaved(e);
    }
  }
}

function notSaved(e: unknown): never {
  return fail(fill(CALIBRATION_TEXT.notSaved, { why: labelOf(e) }));
}

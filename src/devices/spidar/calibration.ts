// Calibration: how the SPIDAR-H's device frame maps onto the MuJoCo world, and the geometry the page uses
// to turn encoder counts into grip positions. Device frame (§4.1): x the user's right, y forward (towards
// the screen), z up. World: the avatar stands at (D, 0) facing −x, so the user's right is world +y and
// forward is world −x. A grip at its calibrated home maps onto the avatar's guard hand; moves from home
// are rotated (and scaled) into the world.
import { mulMat3, mulMat3T, type Mat3 } from '../../math/mat3';
import { add, dot, scale, sub, type Vec3 } from '../../math/vec';
import type { MessageFields } from './codec';
import { HANDS, WIRES_PER_HAND } from './protocol';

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

export class CalibrationError extends Error {}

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

/** The guided step: the grips held still at home; samples[hand] are recent grip centres, device frame. */
export function calibrateHome(cal: Calibration, samples: readonly (readonly Vec3[])[], now: Date): Calibration {
  const homeDevice = samples.map((list, hand) => {
    if (list.length < CALIBRATION_SAMPLES)
      throw new CalibrationError(
        `only ${list.length} positions of the ${hand === 0 ? 'right' : 'left'} grip were readable; hold both grips inside the frame`,
      );
    const mean = scale(
      list.reduce<Vec3>((s, p) => add(s, p), [0, 0, 0]),
      1 / list.length,
    );
    const spread = Math.max(...list.map((p) => Math.hypot(...sub(p, mean))));
    if (spread > CALIBRATION_MAX_SPREAD_M)
      throw new CalibrationError(
        `the ${hand === 0 ? 'right' : 'left'} grip moved ${(spread * 1000).toFixed(0)} mm while calibrating; ` +
          'hold both grips still at home and press Calibrate again',
      );
    return mean;
  });
  return { ...cal, homeDevice, calibratedAt: now.toISOString() };
}

// ---- JSON (export, import, localStorage) ----

const isNum = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isVec3 = (v: unknown): v is Vec3 => Array.isArray(v) && v.length === 3 && v.every(isNum);

function checkRotation(m: unknown): Mat3 {
  if (!Array.isArray(m) || m.length !== 3 || !m.every(isVec3))
    throw new CalibrationError('deviceToWorld must be 3 rows of 3 numbers');
  const r = m as Mat3;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      if (Math.abs(dot(r[i], r[j]) - (i === j ? 1 : 0)) > ROTATION_TOLERANCE)
        throw new CalibrationError('deviceToWorld must be a rotation (orthonormal rows)');
  const det = dot(r[0], [
    r[1][1] * r[2][2] - r[1][2] * r[2][1],
    r[1][2] * r[2][0] - r[1][0] * r[2][2],
    r[1][0] * r[2][1] - r[1][1] * r[2][0],
  ]);
  if (det < 0)
    throw new CalibrationError('deviceToWorld must be a rotation, not a mirror (both frames are right-handed)');
  return r.map((row) => [...row] as Vec3) as Mat3;
}

function checkGeometry(g: unknown): DeviceGeometry {
  const o = g as Partial<DeviceGeometry> | null;
  if (!o || typeof o !== 'object') throw new CalibrationError('geometry is missing');
  if (
    !Array.isArray(o.anchors) ||
    o.anchors.length !== HANDS ||
    !o.anchors.every((h) => Array.isArray(h) && h.length === WIRES_PER_HAND && h.every(isVec3))
  )
    throw new CalibrationError(`geometry.anchors must be ${HANDS} hands × ${WIRES_PER_HAND} wires × xyz`);
  if (!Array.isArray(o.home) || o.home.length !== HANDS || !o.home.every(isVec3))
    throw new CalibrationError(`geometry.home must be ${HANDS} points`);
  if (!isNum(o.metresPerCount) || o.metresPerCount <= 0)
    throw new CalibrationError('geometry.metresPerCount must be a positive number');
  if (!isNum(o.gripRadiusM) || o.gripRadiusM < 0)
    throw new CalibrationError('geometry.gripRadiusM must be a number ≥ 0');
  return {
    anchors: o.anchors.map((h) => h.map((a) => [...a] as Vec3)),
    home: o.home.map((h) => [...h] as Vec3),
    metresPerCount: o.metresPerCount,
    gripRadiusM: o.gripRadiusM,
  };
}

/** A calibration from JSON (an exported file or localStorage), checked field by field. */
export function parseCalibration(json: unknown): Calibration {
  const o = (typeof json === 'string' ? JSON.parse(json) : json) as Partial<Calibration> | null;
  if (!o || typeof o !== 'object' || o.format !== CALIBRATION_FORMAT)
    throw new CalibrationError(`not a SPIDAR-H calibration (format must be "${CALIBRATION_FORMAT}")`);
  if (!Number.isInteger(o.deviceId) || (o.deviceId as number) < 0)
    throw new CalibrationError('deviceId must be a whole number');
  if (!isNum(o.scale) || o.scale < SCALE_RANGE[0] || o.scale > SCALE_RANGE[1])
    throw new CalibrationError(`scale must be from ${SCALE_RANGE[0]} to ${SCALE_RANGE[1]}`);
  if (!Array.isArray(o.homeDevice) || o.homeDevice.length !== HANDS || !o.homeDevice.every(isVec3))
    throw new CalibrationError(`homeDevice must be ${HANDS} points`);
  if (o.calibratedAt !== null && typeof o.calibratedAt !== 'string')
    throw new CalibrationError('calibratedAt must be a date or null');
  return {
    format: CALIBRATION_FORMAT,
    deviceId: o.deviceId as number,
    geometry: checkGeometry(o.geometry),
    deviceToWorld: checkRotation(o.deviceToWorld),
    scale: o.scale,
    homeDevice: o.homeDevice.map((h) => [...h] as Vec3),
    calibratedAt: o.calibratedAt ?? null,
  };
}

export const calibrationJson = (cal: Calibration): string => JSON.stringify(cal, null, 2);

const STORAGE_KEY = 'rvh.spidar.calibrations.v1';

/** Calibrations in localStorage, one per device id. */
export class CalibrationStore {
  constructor(private readonly storage: Pick<Storage, 'getItem' | 'setItem'> | undefined) {}

  private all(): Record<string, unknown> {
    try {
      const parsed: unknown = JSON.parse(this.storage?.getItem(STORAGE_KEY) ?? '{}');
      return parsed && typeof parsed === 'object' ? (parsed as Record<string, unknown>) : {};
    } catch {
      return {};
    }
  }

  /** The stored calibration of a device; a stored one that no longer validates is reported, not used. */
  load(deviceId: number): { calibration?: Calibration; warning?: string } {
    const stored = this.all()[String(deviceId)];
    if (stored === undefined) return {};
    try {
      return { calibration: parseCalibration(stored) };
    } catch (e) {
      return { warning: `the stored SPIDAR-H calibration was ignored: ${(e as Error).message}` };
    }
  }

  save(cal: Calibration): void {
    this.storage?.setItem(STORAGE_KEY, JSON.stringify({ ...this.all(), [String(cal.deviceId)]: cal }));
  }
}

// The pure parts of the page side: calibration (frames, guided home, JSON, storage) and the haptic force.
import { describe, expect, it } from 'vitest';
import { add, norm, type Vec3 } from '../../math/vec';
import {
  CALIBRATION_SAMPLES,
  CalibrationError,
  CalibrationStore,
  FRAME_WIDTH_RANGE_M,
  METRES_PER_COUNT_RANGE,
  calibrateHome,
  calibrationJson,
  defaultCalibration,
  forceToDevice,
  gripToWorld,
  parseCalibration,
  velocityToWorld,
  worldToGrip,
  type DeviceGeometry,
} from './calibration';
import { hapticForces, limitForce, TORSO_FORCE_SHARE } from './haptic-force';
import { parseUsbFilters, portMatches } from './web-serial';

const GEOMETRY: DeviceGeometry = {
  anchors: [
    [
      [1, 1, 1],
      [1, -1, -1],
      [-1, 1, -1],
      [-1, -1, 1],
    ],
    [
      [-1, -1, -1],
      [-1, 1, 1],
      [1, -1, 1],
      [1, 1, -1],
    ],
  ],
  home: [
    [0.25, 0.35, 0],
    [-0.25, 0.35, 0],
  ],
  metresPerCount: 3.14159265e-5,
  gripRadiusM: 0.03,
};
const GUARD: Vec3 = [0.5, 0.2, 1.3];
const close = (a: number[], b: number[], eps = 1e-12) =>
  a.forEach((v, i) => expect(Math.abs(v - b[i])).toBeLessThanOrEqual(eps));

function memoryStorage() {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v), map: m };
}

describe('calibration: device frame → world', () => {
  const cal = defaultCalibration(7, GEOMETRY);
  it('puts a grip at home on the avatar’s guard hand', () => {
    close(gripToWorld(cal, 0, GEOMETRY.home[0], GUARD), GUARD);
  });
  it('maps the user’s right, forward and up to the avatar’s right (+y), towards the VH (−x) and up', () => {
    close(gripToWorld(cal, 0, add(GEOMETRY.home[0], [0.1, 0, 0]), GUARD), add(GUARD, [0, 0.1, 0]));
    close(gripToWorld(cal, 0, add(GEOMETRY.home[0], [0, 0.1, 0]), GUARD), add(GUARD, [-0.1, 0, 0]));
    close(gripToWorld(cal, 1, add(GEOMETRY.home[1], [0, 0, 0.1]), GUARD), add(GUARD, [0, 0, 0.1]));
    close(velocityToWorld(cal, [1, 2, 3]), [-2, 1, 3]);
  });
  it('inverts exactly, and turns a world force into the device frame without changing its size', () => {
    const p: Vec3 = [0.1, 0.4, -0.2];
    close(worldToGrip(cal, 1, gripToWorld(cal, 1, p, GUARD), GUARD), p, 1e-12);
    const f: Vec3 = [3, -1, 2];
    expect(norm(forceToDevice(cal, f))).toBeCloseTo(norm(f), 12);
    // The VH pushing the avatar's fist back (+x world) pulls the user's hand towards them (−y device).
    close(forceToDevice(cal, [4, 0, 0]), [0, -4, 0]);
  });
  it('applies the scale to positions but not to forces', () => {
    const scaled = { ...cal, scale: 2 };
    close(gripToWorld(scaled, 0, add(GEOMETRY.home[0], [0.1, 0, 0]), GUARD), add(GUARD, [0, 0.2, 0]));
    close(forceToDevice(scaled, [1, 0, 0]), [0, -1, 0]);
  });
});

describe('calibration: the guided home step', () => {
  const cal = defaultCalibration(7, GEOMETRY);
  const still = (p: Vec3, jitter: number) =>
    Array.from({ length: CALIBRATION_SAMPLES }, (_, i) => add(p, [jitter * Math.sin(i), 0, 0]));
  it('takes the mean of steady samples as the new home', () => {
    const right: Vec3 = [0.2, 0.3, 0.05];
    const left: Vec3 = [-0.3, 0.25, 0.02];
    const next = calibrateHome(cal, [still(right, 0.001), still(left, 0)], new Date('2026-01-02T03:04:05Z'));
    close(next.homeDevice[0], right, 1e-4);
    close(next.homeDevice[1], left, 1e-12);
    expect(next.calibratedAt).toBe('2026-01-02T03:04:05.000Z');
    close(gripToWorld(next, 1, left, GUARD), GUARD, 1e-12);
  });
  it('refuses grips that move, or too few readable samples', () => {
    expect(() => calibrateHome(cal, [still([0, 0.3, 0], 0.05), still([0, 0.3, 0], 0)], new Date())).toThrow(
      /right grip moved .* hold both grips still/,
    );
    expect(() => calibrateHome(cal, [still([0, 0.3, 0], 0), still([0, 0.3, 0], 0).slice(3)], new Date())).toThrow(
      CalibrationError,
    );
  });
});

describe('calibration: JSON and localStorage', () => {
  const cal = {
    ...defaultCalibration(7, GEOMETRY),
    homeDevice: [
      [0.2, 0.3, 0.1],
      [-0.2, 0.3, 0.1],
    ] as Vec3[],
    calibratedAt: '2026-01-01T00:00:00.000Z',
  };
  it('round-trips through its exported JSON', () => {
    expect(parseCalibration(calibrationJson(cal))).toEqual(cal);
  });
  it('says what is wrong with a bad file', () => {
    expect(() => parseCalibration('{"format":"other"}')).toThrow(/not a SPIDAR-H calibration/);
    expect(() => parseCalibration({ ...cal, scale: 0 })).toThrow(/scale/);
    expect(() =>
      parseCalibration({
        ...cal,
        deviceToWorld: [
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, -1],
        ],
      }),
    ).toThrow(/mirror/);
    expect(() =>
      parseCalibration({
        ...cal,
        deviceToWorld: [
          [1, 0, 0],
          [1, 0, 0],
          [0, 0, 1],
        ],
      }),
    ).toThrow(/rotation/);
    expect(() => parseCalibration({ ...cal, geometry: { ...GEOMETRY, anchors: [GEOMETRY.anchors[0]] } })).toThrow(
      /anchors/,
    );
    expect(() =>
      parseCalibration({
        ...cal,
        homeDevice: [
          [0, 0, Number.NaN],
          [0, 0, 0],
        ],
      }),
    ).toThrow(/homeDevice/);
  });
  it('keeps one calibration per device id and reports a stored one that no longer validates', () => {
    const storage = memoryStorage();
    const store = new CalibrationStore(storage);
    expect(store.load(7)).toEqual({});
    // localStorage writes at once: no promise to wait for.
    expect(store.save(cal)).toBeUndefined();
    expect(store.save({ ...cal, deviceId: 8 })).toBeUndefined();
    expect(store.load(7).calibration).toEqual(cal);
    expect(store.load(8).calibration?.deviceId).toBe(8);
    const [key] = [...storage.map.keys()];
    storage.setItem(key, JSON.stringify({ 7: { ...cal, scale: 'big' } }));
    expect(store.load(7).warning?.en).toMatch(/ignored: scale/);
    storage.setItem(key, '{not json');
    expect(store.load(7)).toEqual({});
  });
});

describe('calibration: physical ranges', () => {
  const cal = defaultCalibration(7, GEOMETRY);
  /** The one message a bad value gets, both languages. */
  const refusal = (bad: unknown): { en: string; ja: string } => {
    try {
      parseCalibration(bad);
    } catch (e) {
      expect(e).toBeInstanceOf(CalibrationError);
      return (e as CalibrationError).label;
    }
    throw new Error('accepted');
  };
  it('derives metres per count from the pulley and the encoder, around the default 20 mm pulley and 2000 counts', () => {
    const [lo, hi] = METRES_PER_COUNT_RANGE;
    expect(lo).toBeCloseTo((Math.PI * 0.005) / 40_000, 12);
    expect(hi).toBeCloseTo((Math.PI * 0.05) / 400, 12);
    expect(GEOMETRY.metresPerCount).toBeGreaterThan(lo);
    expect(GEOMETRY.metresPerCount).toBeLessThan(hi);
    expect(FRAME_WIDTH_RANGE_M).toEqual([1, 3]);
  });
  it('accepts the default geometry and refuses each field outside its range, naming it, the range and the value', () => {
    expect(parseCalibration(cal)).toEqual(cal);
    const metres = refusal({ ...cal, geometry: { ...GEOMETRY, metresPerCount: 1e300 } });
    expect(metres.en).toBe(
      'geometry.metresPerCount must be from 3.9e-7 to 3.9e-4 m per count (a 5–50 mm pulley, 400–40000 counts a turn); got 1e+300',
    );
    expect(metres.ja).toMatch(/^geometry\.metresPerCount は.*（値：1e\+300）$/);
    const far = GEOMETRY.anchors.map((h) => h.map((a) => [...a])) as Vec3[][];
    far[1][2] = [1e300, -1, 1];
    expect(refusal({ ...cal, geometry: { ...GEOMETRY, anchors: far } }).en).toBe(
      "geometry.anchors[1][2] must be within ±1.5 m of the frame's centre on each axis (a SPIDAR-H frame is 1–3 m wide); got [1e+300, -1, 1]",
    );
    const small = GEOMETRY.anchors.map((h) => h.map((a) => a.map((c) => c * 0.2))) as Vec3[][];
    expect(
      refusal({
        ...cal,
        geometry: {
          ...GEOMETRY,
          anchors: small,
          home: [
            [0, 0, 0],
            [0, 0, 0],
          ],
        },
      }).en,
    ).toBe("geometry.anchors[0] (the right hand's x extent) must be 1–3 m (the frame's width); got 0.4");
    expect(
      refusal({
        ...cal,
        homeDevice: [
          [0.2, 0.3, 0.1],
          [-0.2, 1e300, 0.1],
        ],
      }).en,
    ).toBe(
      'homeDevice[1] (the left grip) must be inside the frame (x -0.97…0.97, y -0.97…0.97, z -0.97…0.97 m); got [-0.2, 1e+300, 0.1]',
    );
    expect(
      refusal({
        ...cal,
        geometry: {
          ...GEOMETRY,
          home: [
            [0, 0, 2],
            [0, 0, 0],
          ],
        },
      }).en,
    ).toMatch(/^geometry\.home\[0\] \(the right grip\) must be inside the frame .*; got \[0, 0, 2\]$/);
    expect(refusal({ ...cal, geometry: { ...GEOMETRY, gripRadiusM: 5 } }).en).toBe(
      'geometry.gripRadiusM must be from 0 to 0.1 m; got 5',
    );
    // An object handed to rvh.spidar.importCalibration may hold NaN: it is named, not shown as null.
    expect(refusal({ ...cal, scale: Number.NaN }).en).toBe('scale must be from 0.25 to 4; got NaN');
  });
  it('the guided step refuses a home outside the frame', () => {
    const samples = [0, 1].map(() => Array.from({ length: CALIBRATION_SAMPLES }, (): Vec3 => [0, 0, 0.99]));
    expect(() => calibrateHome(cal, samples, new Date())).toThrow(/^homeDevice\[0\] \(the right grip\) must be inside/);
  });
  it('a save the browser refuses throws a CalibrationError that says so', () => {
    const store = new CalibrationStore({
      getItem: () => null,
      setItem: () => {
        throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      },
    });
    expect(() => store.save(cal)).toThrow(
      'it could not be saved in this browser (The quota has been exceeded.), so it was not applied',
    );
  });
  it('a write the page makes for the haptic worker, refused, rejects with the same sentence', async () => {
    const store = new CalibrationStore({
      getItem: () => null,
      setItem: () => Promise.reject(new DOMException('The quota has been exceeded.', 'QuotaExceededError')),
    });
    await expect(store.save(cal)).rejects.toThrow(
      'it could not be saved in this browser (The quota has been exceeded.), so it was not applied',
    );
  });
});

describe('haptic force (paper 2.4)', () => {
  it('is the hand’s contact force plus a tenth of the torso’s, per hand', () => {
    const f = hapticForces(
      [
        { avatarRole: 'right_hand', forceOnAvatarN: [1, 0, 0] },
        { avatarRole: 'right_hand', forceOnAvatarN: [0.5, 0.5, 0] },
        { avatarRole: 'chest', forceOnAvatarN: [10, 0, 0] },
        { avatarRole: 'head', forceOnAvatarN: [0, 0, 5] },
        { avatarRole: 'left_forearm', forceOnAvatarN: [0, 100, 0] },
      ],
      4,
    );
    close(f.right.forceN, [1.5 + 10 * TORSO_FORCE_SHARE, 0.5, 5 * TORSO_FORCE_SHARE]);
    close(f.left.forceN, [10 * TORSO_FORCE_SHARE, 0, 5 * TORSO_FORCE_SHARE]);
    expect(f.right.clamped || f.left.clamped).toBe(false);
  });
  it('is limited to the maximum in size, keeping its direction', () => {
    const f = hapticForces([{ avatarRole: 'left_hand', forceOnAvatarN: [30, 0, -40] }], 4);
    close(f.left.forceN, [2.4, 0, -3.2]);
    expect(f.left.clamped).toBe(true);
  });
  it('is never NaN: non-finite contact forces are left out, and a bad maximum gives zero', () => {
    const f = hapticForces(
      [
        { avatarRole: 'right_hand', forceOnAvatarN: [Number.NaN, 0, 0] },
        { avatarRole: 'right_hand', forceOnAvatarN: [Infinity, 0, 0] },
        { avatarRole: 'right_hand', forceOnAvatarN: [0, 1, 0] },
      ],
      4,
    );
    close(f.right.forceN, [0, 1, 0]);
    expect(limitForce([1e308, 1e308, 0], 4).forceN.every(Number.isFinite)).toBe(true);
    expect(limitForce([1, 0, 0], Number.NaN).forceN).toEqual([0, 0, 0]);
    for (let i = 0; i < 1000; i++) {
      const raw = Array.from({ length: 3 }, () => (Math.random() - 0.5) * 10 ** (Math.random() * 40 - 10)) as Vec3;
      const out = limitForce(raw, 4).forceN;
      expect(out.every(Number.isFinite) && norm(out) <= 4 * (1 + 1e-12)).toBe(true);
    }
  });
});

describe('USB filters', () => {
  it('parse hex vendor[:product] lists and match ports against them', () => {
    const filters = parseUsbFilters(' 0483:5740, 0x2e8a ');
    expect(filters).toEqual([{ usbVendorId: 0x0483, usbProductId: 0x5740 }, { usbVendorId: 0x2e8a }]);
    expect(portMatches({ usbVendorId: 0x0483, usbProductId: 0x5740 }, filters)).toBe(true);
    expect(portMatches({ usbVendorId: 0x2e8a, usbProductId: 1 }, filters)).toBe(true);
    expect(portMatches({ usbVendorId: 0x0483, usbProductId: 1 }, filters)).toBe(false);
    expect(portMatches({}, parseUsbFilters(''))).toBe(true);
    expect(() => parseUsbFilters('stm32')).toThrow(/not a USB filter/);
  });
});

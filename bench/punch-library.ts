// The bench's punch library (issue 8): every shape × peak speed × hand × region of the VH, with seeded
// variations. Plain data, built from the region points the caller supplies, so it needs no simulator.
import type { Side } from '../src/body/roles';
import { shapedPunch, type Punch, type PunchShape, type ShapedPunchSpec } from '../src/input/punch';
import { seededRandom } from '../src/math/random';
import type { Vec3 } from '../src/math/vec';

export const LIBRARY_SHAPES = ['straight', 'hook', 'uppercut', 'feint', 'retarget'] as const;
export type LibraryShape = (typeof LIBRARY_SHAPES)[number];
export const LIBRARY_PEAK_SPEEDS_MPS = [1, 2, 4, 6, 8] as const;

/** One of the VH's four target regions; the side is the VH's own (its left is world +y). */
export interface Region {
  part: 'head' | 'chest';
  side: Side;
}
export const REGIONS: readonly Region[] = (['head', 'chest'] as const).flatMap((part) =>
  (['left', 'right'] as const).map((side) => ({ part, side })),
);
export const regionName = (r: Region): string => `${r.part}-${r.side}`;

/** A feint stops at this share of its path; a retarget switches at this share (issue 8). */
export const FEINT_SHARE = 0.6;
export const RETARGET_SHARE = 0.5;

export interface LibraryPunch {
  /** Unique and stable: shape, speed, hand, region, variation. */
  id: string;
  shape: LibraryShape;
  peakSpeedMps: number;
  hand: Side;
  region: Region;
  /** The region a retargeted punch switches to. */
  retargetRegion?: Region;
  variation: number;
  /** The recipe: rebuild it with another start time or start point via shapedPunch({ ...spec, startS, from }). */
  spec: ShapedPunchSpec;
  punch: Punch;
}

export interface PunchLibraryOptions {
  /** The world point a punch at a region aims at (e.g. attackPoint of bench/mind-bench.ts). */
  regionPoint: (r: Region) => Vec3;
  /** Where each hand starts and returns to (the avatar's guard). */
  guard: Record<Side, Vec3>;
  seed: number;
  /** Variations per cell (shape × speed × hand × region); issue 8 asks for at least 10. */
  variations?: number;
  /** Target jitter per axis, ± m. */
  jitterM?: number;
  startS?: number;
}

const PATH_SHAPE: Record<LibraryShape, PunchShape> = {
  straight: 'straight',
  hook: 'hook',
  uppercut: 'uppercut',
  feint: 'straight',
  retarget: 'straight',
};

/** The whole library, in a fixed order; the same seed gives the same punches. */
export function punchLibrary(opts: PunchLibraryOptions): LibraryPunch[] {
  const random = seededRandom(opts.seed);
  const jitterM = opts.jitterM ?? 0.02;
  const jitter = (p: Vec3): Vec3 => [0, 1, 2].map((i) => p[i] + (random() * 2 - 1) * jitterM) as Vec3;
  const out: LibraryPunch[] = [];
  for (const shape of LIBRARY_SHAPES) {
    for (const peakSpeedMps of LIBRARY_PEAK_SPEEDS_MPS) {
      for (const hand of ['left', 'right'] as const) {
        for (const region of REGIONS) {
          for (let variation = 0; variation < (opts.variations ?? 10); variation++) {
            // Draw every variate for every shape, so one shape's punches do not depend on another's.
            const target = jitter(opts.regionPoint(region));
            const bendShare = 0.35 + 0.3 * random();
            const others = REGIONS.filter((r) => regionName(r) !== regionName(region));
            const retargetRegion = others[Math.floor(random() * others.length)];
            const retargetPoint = jitter(opts.regionPoint(retargetRegion));
            const spec: ShapedPunchSpec = {
              hand,
              from: opts.guard[hand],
              target,
              home: opts.guard[hand],
              startS: opts.startS ?? 0,
              peakSpeedMps,
              shape: PATH_SHAPE[shape],
            };
            if (shape === 'hook' || shape === 'uppercut') spec.bendShare = bendShare;
            if (shape === 'feint') spec.feintShare = FEINT_SHARE;
            if (shape === 'retarget') spec.retarget = { atShare: RETARGET_SHARE, target: retargetPoint };
            const id = `${shape}/${peakSpeedMps}/${hand}/${regionName(region)}/${variation}`;
            const punch = shapedPunch(spec);
            const entry: LibraryPunch = { id, shape, peakSpeedMps, hand, region, variation, spec, punch };
            if (shape === 'retarget') entry.retargetRegion = retargetRegion;
            out.push(entry);
          }
        }
      }
    }
  }
  return out;
}

// Extrapolation error of the paper's WLS fit (appendix B: degree 1, N = 10 samples 6 ms apart) and of the
// reach model (src/mind/reach-model.ts) on every shape of the punch library at 1–8 m/s, 50, 100 and 200 ms
// ahead, from 30 ms after the punch starts until the hand turns. Two hands are measured: the pure kinematic
// punch path (what the hand is told to do) and the avatar's real hand in Sim α (what it does: the PD lags
// the path, and the fist stops on the VH). Figures are printed, never asserted.
// Run alone: npx tsx bench/extrapolation-bench.ts [variations]
import { SimAlpha } from '../src/game/sim-alpha';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { hand as handRole } from '../src/body/roles';
import { punchTarget, shapedPunch, type Punch } from '../src/input/punch';
import { add, dist, scale, type Vec3 } from '../src/math/vec';
import { evalHandFit, fitHand, HandHistory, type Sample } from '../src/mind/extrapolate';
import { evalReachFit, fitReach, type ReachFitOptions } from '../src/mind/reach-model';
import type { Mujoco } from '../src/physics/load-mujoco';
import { attackPoint } from './mind-bench';
import { LIBRARY_PEAK_SPEEDS_MPS, LIBRARY_SHAPES, punchLibrary } from './punch-library';
import type { LibraryPunch, LibraryShape, Region } from './punch-library';

export const AHEAD_MS = [50, 100, 200] as const;
/** The paper's fit (appendix B): degree 1 over the newest 10 samples, 6 ms apart. */
const PAPER = { degree: 1, samples: 10, intervalS: 0.006 };
/** Fits start once this much of the movement has been seen (issue 8's target). */
const SEEN_S = 0.03;
const SETTLE_STEPS = 300;
/** Resting samples recorded before a punch starts, s. */
const REST_S = 0.1;

export type HandSource = 'kinematic' | 'sim-alpha';
export type Predictor = 'paper-wls' | 'reach';

/**
 * Which predictions count: 'outward' only those of where the hand is while the punch is still on its way
 * (the predicted instant before start + duration: what a dodge needs); 'all' also those after it, when the
 * fist has met the VH or turned for home, which no reach model can foresee (bench/mind-bench.ts counts these).
 */
export type Scope = 'outward' | 'all';

export interface ShapeErrorRow {
  source: HandSource;
  scope: Scope;
  predictor: Predictor;
  shape: LibraryShape;
  peakSpeedMps: number;
  aheadMs: number;
  meanErrorM: number;
  maxErrorM: number;
  fits: number;
}

export interface ExtrapolationBenchOptions {
  /** Library variations per cell (shape × speed × hand × region). */
  variations: number;
  seed: number;
  sources: readonly HandSource[];
  /** Interval of the reach model's samples, s (the paper's fit keeps its 6 ms). */
  reachSampleIntervalS: number;
  reach: Partial<ReachFitOptions>;
  /** Standard deviation of the prior that a punch ends at the VH's front, m (0: no prior). */
  vhPriorSigmaM: number;
}

export const DEFAULT_EXTRAPOLATION_BENCH: ExtrapolationBenchOptions = {
  variations: 2,
  seed: 8,
  sources: ['kinematic', 'sim-alpha'],
  reachSampleIntervalS: 0.002,
  reach: {},
  vhPriorSigmaM: 0.15,
};

/** A hand's path at 1 ms: rest, then the punch from its start (index `startIndex`) until it is over. */
interface Track {
  samples: Sample[];
  startIndex: number;
  punch: Punch;
}

function kinematicTrack(p: Punch, dtS: number): Track {
  const restSteps = Math.round(REST_S / dtS);
  const steps = restSteps + Math.round((p.durationS + p.returnS) / dtS);
  const samples = Array.from({ length: steps }, (_, i) => {
    const t = p.startS + (i - restSteps) * dtS;
    return { t, pos: punchTarget(p, t)?.pos ?? (t < p.startS ? p.from : p.home) };
  });
  return { samples, startIndex: restSteps, punch: p };
}

/** The avatar's real hand in Sim α, throwing the library punch as a scripted punch from where the hand is. */
function simTrack(w: SimAlpha, entry: LibraryPunch): Track {
  const role = handRole(entry.hand);
  const samples: Sample[] = [];
  const restSteps = Math.round(REST_S / w.timestep);
  w.run(SETTLE_STEPS - restSteps);
  const record = () => samples.push({ t: w.time, pos: w.bodyPos('avatar', role) });
  for (let i = 0; i < restSteps; i++) {
    record();
    w.tick();
  }
  const p = shapedPunch({ ...entry.spec, from: w.bodyPos('avatar', role), startS: w.time });
  w.throwPunch(p);
  const steps = Math.round((p.durationS + p.returnS) / w.timestep);
  for (let i = 0; i < steps; i++) {
    record();
    w.tick();
  }
  return { samples, startIndex: restSteps, punch: p };
}

/** Errors per scope, predictor and look-ahead (ms). */
type Errors = Record<Scope, Record<Predictor, Record<number, number[]>>>;

/** Both predictors' errors on one track, at each fit time from SEEN_S after the start until the hand turns. */
function trackErrors(track: Track, opts: ExtrapolationBenchOptions, reach: Partial<ReachFitOptions>, into: Errors) {
  const { samples, startIndex, punch } = track;
  const dtS = samples[1].t - samples[0].t;
  const paper = new HandHistory(PAPER.samples, PAPER.intervalS);
  const reachHist = new HandHistory(Math.ceil(1 / opts.reachSampleIntervalS), opts.reachSampleIntervalS);
  const fitEvery = Math.round(PAPER.intervalS / dtS);
  const turnS = punch.startS + punch.durationS;
  for (let i = 0; i < samples.length; i++) {
    const { t, pos } = samples[i];
    paper.offer(t, pos);
    reachHist.offer(t, pos);
    const sinceStart = i - startIndex;
    if (sinceStart * dtS < SEEN_S - 1e-9 || t > turnS || sinceStart % fitEvery) continue;
    const wls = fitHand(paper.newestFirst(), PAPER.degree);
    const rm = fitReach(reachHist.newestFirst(), reach);
    for (const ahead of AHEAD_MS) {
      const actual = samples[i + Math.round(ahead / 1000 / dtS)];
      if (!actual) continue;
      const scopes: Scope[] = actual.t <= turnS ? ['outward', 'all'] : ['all'];
      for (const scope of scopes) {
        into[scope]['paper-wls'][ahead].push(dist(evalHandFit(wls, actual.t).pos, actual.pos));
        into[scope].reach[ahead].push(dist(evalReachFit(rm, actual.t).pos, actual.pos));
      }
    }
  }
}

const byAhead = (): Record<number, number[]> => Object.fromEntries(AHEAD_MS.map((a) => [a, []]));
const emptyErrors = (): Errors => ({
  outward: { 'paper-wls': byAhead(), reach: byAhead() },
  all: { 'paper-wls': byAhead(), reach: byAhead() },
});

/** A recorded hand path of one library punch, from one source. */
export interface LibraryTrack {
  source: HandSource;
  shape: LibraryShape;
  peakSpeedMps: number;
  track: Track;
}

/** The library's punches (variations per cell) as hand paths from each source; Sim α resettles for each. */
export function recordTracks(mj: Mujoco, options: Partial<ExtrapolationBenchOptions> = {}): LibraryTrack[] {
  const opts = { ...DEFAULT_EXTRAPOLATION_BENCH, ...options };
  const probe = new SimAlpha(mj, DEFAULT_SCENE);
  probe.run(SETTLE_STEPS);
  const regionPoint = (r: Region) => attackPoint(probe, { region: r.part, side: r.side, hand: 'left' }, () => 0);
  const guard = probe.guardHands.avatar;
  const library = punchLibrary({ regionPoint, guard, seed: opts.seed, variations: opts.variations });
  const dtS = probe.timestep;
  probe.dispose();
  const out: LibraryTrack[] = [];
  for (const source of opts.sources) {
    for (const entry of library) {
      const { shape, peakSpeedMps } = entry;
      if (source === 'kinematic') {
        out.push({ source, shape, peakSpeedMps, track: kinematicTrack(entry.punch, dtS) });
        continue;
      }
      const w = new SimAlpha(mj, DEFAULT_SCENE);
      out.push({ source, shape, peakSpeedMps, track: simTrack(w, entry) });
      w.dispose();
    }
  }
  return out;
}

/** Where punches at the VH end, roughly: in front of the middle of its head and chest (the reach prior). */
export function vhFront(mj: Mujoco): Vec3 {
  const w = new SimAlpha(mj, DEFAULT_SCENE);
  w.run(SETTLE_STEPS);
  const p = add(scale(add(w.bodyPos('vh', 'head'), w.bodyPos('vh', 'chest')), 0.5), [0.05, 0, 0]);
  w.dispose();
  return p;
}

/** Every source × scope × shape × peak speed × predictor × look-ahead: mean and max error. */
export function scoreTracks(
  tracks: readonly LibraryTrack[],
  opts: ExtrapolationBenchOptions,
  front: Vec3,
): ShapeErrorRow[] {
  const reach: Partial<ReachFitOptions> = { ...opts.reach };
  if (opts.vhPriorSigmaM > 0) reach.endPrior = { point: front, sigmaM: opts.vhPriorSigmaM };
  const rows: ShapeErrorRow[] = [];
  for (const source of opts.sources) {
    for (const shape of LIBRARY_SHAPES) {
      for (const peakSpeedMps of LIBRARY_PEAK_SPEEDS_MPS) {
        const errs = emptyErrors();
        const cell = tracks.filter((x) => x.source === source && x.shape === shape && x.peakSpeedMps === peakSpeedMps);
        for (const x of cell) trackErrors(x.track, opts, reach, errs);
        for (const scope of ['outward', 'all'] as const) {
          for (const predictor of ['paper-wls', 'reach'] as const) {
            for (const aheadMs of AHEAD_MS) {
              const e = errs[scope][predictor][aheadMs];
              const meanErrorM = e.reduce((acc, v) => acc + v, 0) / e.length;
              const maxErrorM = Math.max(...e);
              const fits = e.length;
              rows.push({ source, scope, predictor, shape, peakSpeedMps, aheadMs, meanErrorM, maxErrorM, fits });
            }
          }
        }
      }
    }
  }
  return rows;
}

/** The whole bench: record, then score. */
export function benchShapedExtrapolation(
  mj: Mujoco,
  options: Partial<ExtrapolationBenchOptions> = {},
): ShapeErrorRow[] {
  const opts = { ...DEFAULT_EXTRAPOLATION_BENCH, ...options };
  return scoreTracks(recordTracks(mj, opts), opts, vhFront(mj));
}

/** One table per source: a row per shape and speed, mean / max error in mm per predictor and look-ahead. */
export function formatExtrapolationTables(rows: readonly ShapeErrorRow[]): string {
  const out: string[] = [];
  for (const source of new Set(rows.map((r) => r.source)))
    for (const scope of ['outward', 'all'] as const) {
      const what = scope === 'outward' ? 'predicted instants before the turn' : 'every predicted instant';
      out.push(`\nExtrapolation error, ${source} hand, ${what}`);
      out.push('(mean / max mm; fits every 6 ms from 30 ms after the punch starts until it turns)');
      const head = AHEAD_MS.flatMap((a) => [`WLS ${a} ms`, `reach ${a} ms`]);
      out.push(['shape', 'm/s', ...head].map((h, i) => (i < 2 ? h.padEnd(i ? 4 : 9) : h.padStart(13))).join(' '));
      for (const shape of LIBRARY_SHAPES) {
        for (const speed of LIBRARY_PEAK_SPEEDS_MPS) {
          const cells = AHEAD_MS.flatMap((a) =>
            (['paper-wls', 'reach'] as const).map((pr) => {
              const r = rows.find(
                (x) =>
                  x.source === source &&
                  x.scope === scope &&
                  x.shape === shape &&
                  x.peakSpeedMps === speed &&
                  x.predictor === pr &&
                  x.aheadMs === a,
              );
              const mm = (m: number) => (m * 1000).toFixed(0);
              return (r?.fits ? `${mm(r.meanErrorM)} / ${mm(r.maxErrorM)}` : '–').padStart(13);
            }),
          );
          out.push([shape.padEnd(9), String(speed).padEnd(4), ...cells].join(' '));
        }
      }
    }
  return out.join('\n');
}

async function main(): Promise<void> {
  const { nodeMujoco } = await import('../src/physics/node-mujoco');
  const variations = Number(process.argv[2] ?? DEFAULT_EXTRAPOLATION_BENCH.variations);
  const rows = benchShapedExtrapolation(await nodeMujoco(), { variations });
  console.log(formatExtrapolationTables(rows));
}

if (import.meta.url === `file://${process.argv[1]}`) void main();

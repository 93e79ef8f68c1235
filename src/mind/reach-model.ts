// The user's hand as a reach (Flash & Hogan 1985), beside appendix B's polynomial: the samples since
// movement onset are fitted with x(t) = x0 (1 − s) + xf s + k s (1 − s), s = 10τ³ − 15τ⁴ + 6τ⁵,
// τ = (t − t0)/T, held at x0 before t0 and at xf after t0 + T. k bends the path: it is a quadratic Bézier
// in the minimum-jerk phase (k = 2c − x0 − xf for control point c), so hooks and uppercuts are fitted too.
// For fixed t0 and T the model is linear in x0, xf and k: least squares per axis, with a weak prior pulling
// k to 0 (a straight reach, until the samples show a bend) and, optionally, one pulling xf towards where
// reaches are expected to end. t0 and T are searched on a profile over T and refined by Nelder–Mead. The
// uncertainty is the Gauss–Newton covariance of all eleven parameters, from which plausible paths are drawn.
import { solveLinear } from '../math/linear';
import { add, dist, sub, type Vec3 } from '../math/vec';
import type { Sample } from './extrapolate';

/** A fitted reach as plain data (it crosses postMessage, like HandFit). */
export interface ReachFit {
  /** Movement onset t0, s (absolute time). */
  onsetS: number;
  durationS: number;
  start: Vec3;
  end: Vec3;
  /** The bend coefficient k of x0 (1 − s) + xf s + k s (1 − s), m; zero for a straight reach. */
  bend: Vec3;
  /** Root mean square of the fit's residuals over all axes, m. */
  residualRmsM: number;
  sampleCount: number;
  /** Lower Cholesky factor (row-major, 11 × 11) of the covariance of REACH_PARAMS. */
  covarianceChol: number[];
}

/** The parameter order of ReachFit.covarianceChol. */
export const REACH_PARAMS = ['t0', 'T', 'x0x', 'x0y', 'x0z', 'xfx', 'xfy', 'xfz', 'kx', 'ky', 'kz'] as const;
const P = REACH_PARAMS.length;
/** Points of the duration profile (log-spaced) and how many of the best are refined. */
const PROFILE_POINTS = 17;
const REFINED_STARTS = 2;

export interface ReachFitOptions {
  /** Speed between samples above which the hand counts as moving, m/s. */
  onsetSpeedMps: number;
  /**
   * How far before the speed crossed onsetSpeedMps samples are kept, s: a slow reach starts well before
   * (at 1 m/s it passes 0.15 m/s some 70 ms after its onset), and resting samples pin x0 and t0.
   */
  onsetLookBackS: number;
  minDurationS: number;
  maxDurationS: number;
  /** Prior standard deviation of each bend component, m (0 fits straight reaches only). */
  bendPriorM: number;
  /** Smallest residual standard deviation assumed for the uncertainty, m (exact samples have none). */
  noiseFloorM: number;
  /** Where reaches are expected to end (for the VH's mind: its own body) and how surely; none by default. */
  endPrior?: EndPrior;
}

export interface EndPrior {
  point: Vec3;
  sigmaM: number;
}

export const DEFAULT_REACH_FIT_OPTIONS: ReachFitOptions = {
  onsetSpeedMps: 0.15,
  onsetLookBackS: 0.15,
  minDurationS: 0.04,
  maxDurationS: 1.2,
  bendPriorM: 0.3,
  noiseFloorM: 0.002,
};

/** Minimum-jerk phase s(τ) and ds/dτ, held at the ends. */
function phase(tau: number): { s: number; dsdTau: number } {
  if (tau <= 0) return { s: 0, dsdTau: 0 };
  if (tau >= 1) return { s: 1, dsdTau: 0 };
  return { s: tau * tau * tau * (10 - 15 * tau + 6 * tau * tau), dsdTau: 30 * tau * tau * (1 - tau) * (1 - tau) };
}

/**
 * The samples since movement onset, with the rest before it (up to onsetLookBackS), oldest first; and when the
 * speed crossed. The rest is cut where the hand moved before it: an earlier movement (a mouse jump, the last
 * punch) is not part of this reach.
 */
export function samplesSinceOnset(
  samples: readonly Sample[],
  opts: ReachFitOptions,
): { used: Sample[]; crossS: number } {
  const sorted = [...samples].sort((a, b) => a.t - b.t);
  const slow = (i: number) =>
    dist(sorted[i].pos, sorted[i - 1].pos) < opts.onsetSpeedMps * (sorted[i].t - sorted[i - 1].t);
  let cross = 0;
  for (let i = sorted.length - 1; i > 0; i--) {
    if (slow(i)) {
      cross = i - 1;
      break;
    }
  }
  const crossS = sorted[cross].t;
  let first = cross;
  while (first > 0 && slow(first) && sorted[first - 1].t >= crossS - opts.onsetLookBackS) first--;
  return { used: sorted.slice(first), crossS };
}

interface Linear {
  start: Vec3;
  end: Vec3;
  bend: Vec3;
  /** Sum of squared residuals plus the priors' penalties. */
  cost: number;
}

/** The samples relative to the first one: the model is translation invariant, and small numbers keep the
 *  expanded cost (Σy² − θᵀb) clear of cancellation. */
interface Centred {
  ts: number[];
  ys: Vec3[];
  origin: Vec3;
}

function centre(samples: readonly Sample[]): Centred {
  const origin = samples[0].pos;
  return { ts: samples.map((s) => s.t), ys: samples.map((s) => sub(s.pos, origin)), origin };
}

/**
 * For fixed t0 and T: x0, xf, k per axis by least squares. All axes share the 3 × 3 normal matrix (the
 * basis 1 − s, s, s(1 − s) depends on time only), so it is inverted once. The priors enter as ridges: k
 * towards 0, and xf towards the end prior, both scaled to the noise floor σ as (σ/σprior)².
 */
function solveLinearPart(c: Centred, t0: number, T: number, opts: ReachFitOptions): Linear {
  let [a00, a01, a02, a11, a12, a22, yy] = [0, 0, 0, 0, 0, 0, 0];
  const b = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let j = 0; j < c.ts.length; j++) {
    const s = phase((c.ts[j] - t0) / T).s;
    const [b0, b1, b2] = [1 - s, s, s * (1 - s)];
    a00 += b0 * b0;
    a01 += b0 * b1;
    a02 += b0 * b2;
    a11 += b1 * b1;
    a12 += b1 * b2;
    a22 += b2 * b2;
    const y = c.ys[j];
    for (let axis = 0; axis < 3; axis++) {
      b[3 * axis] += b0 * y[axis];
      b[3 * axis + 1] += b1 * y[axis];
      b[3 * axis + 2] += b2 * y[axis];
      yy += y[axis] * y[axis];
    }
  }
  const bendRidge = opts.bendPriorM > 0 ? (opts.noiseFloorM / opts.bendPriorM) ** 2 : 1e12;
  // A tiny ridge on x0 and xf keeps a still hand (every s = 0 or 1) solvable; it changes nothing measurable.
  a00 += 1e-12;
  a11 += 1e-12 + (opts.endPrior ? (opts.noiseFloorM / opts.endPrior.sigmaM) ** 2 : 0);
  a22 += bendRidge;
  if (opts.endPrior) {
    const endRidge = (opts.noiseFloorM / opts.endPrior.sigmaM) ** 2;
    const p = sub(opts.endPrior.point, c.origin);
    for (let axis = 0; axis < 3; axis++) {
      b[3 * axis + 1] += endRidge * p[axis];
      yy += endRidge * p[axis] * p[axis];
    }
  }
  // The inverse of the symmetric 3 × 3 matrix by cofactors.
  const [c00, c01, c02] = [a11 * a22 - a12 * a12, a02 * a12 - a01 * a22, a01 * a12 - a02 * a11];
  const [c11, c12, c22] = [a00 * a22 - a02 * a02, a01 * a02 - a00 * a12, a00 * a11 - a01 * a01];
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  const theta = [0, 1, 2].map((axis) => {
    const [y0, y1, y2] = [b[3 * axis], b[3 * axis + 1], b[3 * axis + 2]];
    const row0 = c00 * y0 + c01 * y1 + c02 * y2;
    return [row0, c01 * y0 + c11 * y1 + c12 * y2, c02 * y0 + c12 * y1 + c22 * y2].map((v) => v / det);
  });
  // At the least-squares optimum the cost is Σy² − θᵀb.
  const fitted = theta.reduce((acc, th, axis) => acc + th.reduce((sum, v, k) => sum + v * b[3 * axis + k], 0), 0);
  const cost = yy - fitted;
  const pick = (k: number, shift: Vec3): Vec3 => add([theta[0][k], theta[1][k], theta[2][k]], shift);
  return { start: pick(0, c.origin), end: pick(1, c.origin), bend: pick(2, [0, 0, 0]), cost };
}

/** Nelder–Mead on a 2-vector: few dimensions, a cheap cost, and no derivatives needed. */
function nelderMead(f: (x: [number, number]) => number, x0: [number, number], step: [number, number], tol: number) {
  let pts: [number, number][] = [x0, [x0[0] + step[0], x0[1]], [x0[0], x0[1] + step[1]]];
  let vals = pts.map(f);
  for (let it = 0; it < 400; it++) {
    const order = [0, 1, 2].sort((a, b) => vals[a] - vals[b]);
    pts = order.map((i) => pts[i]);
    vals = order.map((i) => vals[i]);
    const size = Math.max(...[1, 2].flatMap((i) => [Math.abs(pts[i][0] - pts[0][0]), Math.abs(pts[i][1] - pts[0][1])]));
    if (size < tol) break;
    const c: [number, number] = [(pts[0][0] + pts[1][0]) / 2, (pts[0][1] + pts[1][1]) / 2];
    const along = (k: number): [number, number] => [c[0] + k * (pts[2][0] - c[0]), c[1] + k * (pts[2][1] - c[1])];
    const r = along(-1);
    const fr = f(r);
    if (fr < vals[0]) {
      const e = along(-2);
      const fe = f(e);
      [pts[2], vals[2]] = fe < fr ? [e, fe] : [r, fr];
    } else if (fr < vals[1]) {
      [pts[2], vals[2]] = [r, fr];
    } else {
      const k = along(fr < vals[2] ? -0.5 : 0.5);
      const fk = f(k);
      if (fk < Math.min(fr, vals[2])) {
        [pts[2], vals[2]] = [k, fk];
      } else {
        for (const i of [1, 2]) {
          pts[i] = [(pts[i][0] + pts[0][0]) / 2, (pts[i][1] + pts[0][1]) / 2];
          vals[i] = f(pts[i]);
        }
      }
    }
  }
  return pts[0];
}

/** Minimum of a unimodal function on [lo, hi] by golden-section search, to within tol. */
function goldenSection(f: (x: number) => number, lo: number, hi: number, tol: number): number {
  const g = (Math.sqrt(5) - 1) / 2;
  let a = lo;
  let b = hi;
  let c = b - g * (b - a);
  let d = a + g * (b - a);
  let fc = f(c);
  let fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      [b, d, fd] = [d, c, fc];
      c = b - g * (b - a);
      fc = f(c);
    } else {
      [a, c, fc] = [c, d, fd];
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return (a + b) / 2;
}

/** θ = [t0, T, x0, xf, k] of a fit, in REACH_PARAMS order. */
function paramsOf(f: Pick<ReachFit, 'onsetS' | 'durationS' | 'start' | 'end' | 'bend'>): number[] {
  return [f.onsetS, f.durationS, ...f.start, ...f.end, ...f.bend];
}

/** Gauss–Newton covariance (Jᵀ J / σ² + prior)⁻¹ of θ at the optimum, as its lower Cholesky factor. */
function covarianceCholesky(samples: readonly Sample[], theta: number[], sigmaM: number, opts: ReachFitOptions) {
  const [t0, T] = theta;
  const H = Array.from({ length: P }, () => new Array<number>(P).fill(0));
  for (const smp of samples) {
    const tau = (smp.t - t0) / T;
    const { s, dsdTau } = phase(tau);
    for (let axis = 0; axis < 3; axis++) {
      const g = theta[5 + axis] - theta[2 + axis] + theta[8 + axis] * (1 - 2 * s);
      const row = new Array<number>(P).fill(0);
      row[0] = (-g * dsdTau) / T;
      row[1] = (-g * dsdTau * tau) / T;
      row[2 + axis] = 1 - s;
      row[5 + axis] = s;
      row[8 + axis] = s * (1 - s);
      for (let p = 0; p < P; p++) for (let q = 0; q < P; q++) H[p][q] += (row[p] * row[q]) / (sigmaM * sigmaM);
    }
  }
  // Weak priors (1 s on the timing, 1 m on the points) keep an uninformative start of the motion finite.
  const endSigmaM = opts.endPrior?.sigmaM ?? 1;
  for (let p = 0; p < P; p++) H[p][p] += 1 / (p >= 8 ? opts.bendPriorM || 1e-6 : p >= 5 ? endSigmaM : 1) ** 2;
  const cov = Array.from({ length: P }, () => new Array<number>(P).fill(0));
  for (let c = 0; c < P; c++) {
    const col = solveLinear(
      H,
      Array.from({ length: P }, (_, i) => (i === c ? 1 : 0)),
    );
    for (let r = 0; r < P; r++) cov[r][c] = col[r];
  }
  return cholesky(cov.map((row, r) => row.map((x, c) => (x + cov[c][r]) / 2)));
}

/** Lower Cholesky factor, row-major; clips tiny negative pivots (rounding) to zero. */
function cholesky(a: number[][]): number[] {
  const n = a.length;
  const L = new Array<number>(n * n).fill(0);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j <= i; j++) {
      let s = a[i][j];
      for (let k = 0; k < j; k++) s -= L[i * n + k] * L[j * n + k];
      if (i === j) L[i * n + i] = Math.sqrt(Math.max(s, 0));
      else L[i * n + j] = L[j * n + j] > 0 ? s / L[j * n + j] : 0;
    }
  }
  return L;
}

interface TimingWindow {
  t0Lo: number;
  t0Hi: number;
  last: number;
}

/**
 * The (t0, log T) of least cost. A profile over T first (the best t0 for each T of a log grid, by golden
 * section), then Nelder–Mead from its best few points and from the given starts: the valley in (t0, T) is
 * narrow and bent, so a plain grid seldom lands in it, while a profile does.
 */
function bestTiming(c: Centred, opts: ReachFitOptions, w: TimingWindow, extra: [number, number][]): [number, number] {
  // T is searched as log T, so that steps are relative.
  const cost = ([t0, logT]: [number, number]) => {
    const T = Math.exp(logT);
    if (t0 < w.t0Lo - 0.05 || t0 > w.last || T < opts.minDurationS || T > opts.maxDurationS) return Infinity;
    return solveLinearPart(c, t0, T, opts).cost;
  };
  const logLo = Math.log(opts.minDurationS);
  const logHi = Math.log(opts.maxDurationS);
  const profile = Array.from({ length: PROFILE_POINTS }, (_, j) => {
    const logT = logLo + ((logHi - logLo) * j) / (PROFILE_POINTS - 1);
    const t0 = goldenSection((t) => cost([t, logT]), w.t0Lo, w.t0Hi, 1e-4);
    return { x: [t0, logT] as [number, number], c: cost([t0, logT]) };
  }).sort((a, b) => a.c - b.c);
  const step: [number, number] = [(w.t0Hi - w.t0Lo) / 20 + 1e-3, 0.05];
  const starts = [...profile.slice(0, REFINED_STARTS).map((p) => p.x), ...extra];
  return starts.map((x) => nelderMead(cost, x, step, 1e-8)).reduce((a, b) => (cost(b) < cost(a) ? b : a));
}

/** Fit a minimum-jerk reach (with a bend) to the hand samples since movement onset; any order of samples. */
export function fitReach(samples: readonly Sample[], options: Partial<ReachFitOptions> = {}): ReachFit {
  const opts = { ...DEFAULT_REACH_FIT_OPTIONS, ...options };
  const { used, crossS } = samplesSinceOnset(samples, opts);
  if (used.length < 2) throw new Error('a reach fit needs at least two samples');
  const last = used[used.length - 1].t;
  // The onset lies between the oldest kept sample (or a little before) and the speed's crossing.
  const t0Lo = used[0].t - 0.02;
  const t0Hi = Math.max(crossS, t0Lo + 1e-3);
  const centred = centre(used);
  const window = { t0Lo, t0Hi, last };
  // The bend makes early samples ambiguous (a shorter reach with a bend fits them almost as well), and the
  // search can settle there; the straight reach's optimum, found without that ambiguity, is one more start.
  const straight = bestTiming(centred, { ...opts, bendPriorM: 0 }, window, []);
  const [t0, logT] = opts.bendPriorM > 0 ? bestTiming(centred, opts, window, [straight]) : straight;
  const lin = solveLinearPart(centred, t0, Math.exp(logT), opts);
  const fit = { onsetS: t0, durationS: Math.exp(logT), start: lin.start, end: lin.end, bend: lin.bend };
  const ssr = used.reduce((acc, smp) => {
    const r = sub(evalReachFit({ ...fit, residualRmsM: 0, sampleCount: 0, covarianceChol: [] }, smp.t).pos, smp.pos);
    return acc + r[0] ** 2 + r[1] ** 2 + r[2] ** 2;
  }, 0);
  const sigmaM = Math.max(Math.sqrt(ssr / Math.max(1, 3 * used.length - P)), opts.noiseFloorM);
  return {
    ...fit,
    residualRmsM: Math.sqrt(ssr / (3 * used.length)),
    sampleCount: used.length,
    covarianceChol: covarianceCholesky(used, paramsOf(fit), sigmaM, opts),
  };
}

/** Position and velocity of the fitted reach at absolute time t. */
export function evalReachFit(fit: ReachFit, t: number): { pos: Vec3; vel: Vec3 } {
  const tau = (t - fit.onsetS) / fit.durationS;
  const { s, dsdTau } = phase(tau);
  const ds = dsdTau / fit.durationS;
  const pos: Vec3 = [0, 0, 0];
  const vel: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    pos[i] = fit.start[i] * (1 - s) + fit.end[i] * s + fit.bend[i] * s * (1 - s);
    vel[i] = (fit.end[i] - fit.start[i] + fit.bend[i] * (1 - 2 * s)) * ds;
  }
  return { pos, vel };
}

/** A standard normal draw from a uniform source (Box–Muller; 1 − u keeps the logarithm finite). */
function normal(random: () => number): number {
  return Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
}

/**
 * K plausible reaches drawn from the fit's parameter covariance (θ = θ̂ + L z, z standard normal), for an
 * ensemble of predictions. Deterministic for a seeded random source. Durations stay at least 1 ms.
 */
export function sampleReachFits(fit: ReachFit, K: number, random: () => number): ReachFit[] {
  const theta = paramsOf(fit);
  const L = fit.covarianceChol;
  return Array.from({ length: K }, () => {
    const z = Array.from({ length: P }, () => normal(random));
    const th = theta.map((x, r) => x + z.reduce((acc, zc, c) => acc + L[r * P + c] * zc, 0));
    const v = (i: number): Vec3 => [th[i], th[i + 1], th[i + 2]];
    return { ...fit, onsetS: th[0], durationS: Math.max(th[1], 0.001), start: v(2), end: v(5), bend: v(8) };
  });
}

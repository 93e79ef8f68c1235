// The user's hand trajectory from its past positions (paper appendix B): a weighted least-squares
// polynomial per axis, S = Σ w_i (y_i − Σ a_k x_i^k)² → min, solved from the normal equations X a = Y with
// X[p,q] = Σ w_k x_k^p x_k^q, Y[p] = Σ w_k x_k^p y_k; (x_0, y_0) the current sample, w_i = 1 − i/N.
import { solveLinear } from '../math/linear';
import type { Vec3 } from '../math/vec';

/** Coefficients a_0..a_n of the weighted least-squares polynomial through (x_i, y_i) with weights w_i. */
export function fitPolynomial(
  xs: readonly number[],
  ys: readonly number[],
  ws: readonly number[],
  degree: number,
): number[] {
  const n = degree + 1;
  const X = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const Y = new Array<number>(n).fill(0);
  for (let k = 0; k < xs.length; k++) {
    const pw = [1];
    for (let p = 1; p < 2 * n; p++) pw.push(pw[p - 1] * xs[k]);
    for (let p = 0; p < n; p++) {
      Y[p] += ws[k] * pw[p] * ys[k];
      for (let q = 0; q < n; q++) X[p][q] += ws[k] * pw[p + q];
    }
  }
  return solveLinear(X, Y);
}

/** Appendix B's weights: w_i = 1 − i/N, i steps back. */
export function recencyWeights(n: number): number[] {
  return Array.from({ length: n }, (_, i) => 1 - i / n);
}

/** A per-axis polynomial in time relative to t0: pos(t) = Σ a_k (t − t0)^k. */
export interface HandFit {
  t0: number;
  coeffs: [number[], number[], number[]];
}

export interface Sample {
  t: number;
  pos: Vec3;
}

/** Fit the newest N samples (newest first). */
export function fitHand(samples: readonly Sample[], degree: number): HandFit {
  const t0 = samples[0].t;
  const xs = samples.map((s) => s.t - t0);
  const ws = recencyWeights(samples.length);
  const axis = (i: number) =>
    fitPolynomial(
      xs,
      samples.map((s) => s.pos[i]),
      ws,
      degree,
    );
  return { t0, coeffs: [axis(0), axis(1), axis(2)] };
}

/** Position and velocity of the fitted trajectory at absolute time t. */
export function evalHandFit(fit: HandFit, t: number): { pos: Vec3; vel: Vec3 } {
  const x = t - fit.t0;
  const pos: Vec3 = [0, 0, 0];
  const vel: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const a = fit.coeffs[i];
    let p = 0;
    let v = 0;
    for (let k = a.length - 1; k >= 0; k--) {
      p = p * x + a[k];
      if (k > 0) v = v * x + k * a[k];
    }
    pos[i] = p;
    vel[i] = v;
  }
  return { pos, vel };
}

/** A ring of hand samples taken every interval; newest first when read. */
export class HandHistory {
  private samples: Sample[] = [];
  private nextT = -Infinity;

  constructor(
    private readonly capacity: number,
    private readonly intervalS: number,
  ) {}

  /** Offer the hand position at time t; kept if an interval has passed since the last kept sample. */
  offer(t: number, pos: Vec3): void {
    if (t + 1e-9 < this.nextT) return;
    this.samples.unshift({ t, pos: [pos[0], pos[1], pos[2]] });
    if (this.samples.length > this.capacity) this.samples.pop();
    this.nextT = t + this.intervalS;
  }

  get full(): boolean {
    return this.samples.length >= this.capacity;
  }

  newestFirst(): readonly Sample[] {
    return this.samples;
  }

  clear(): void {
    this.samples = [];
    this.nextT = -Infinity;
  }
}

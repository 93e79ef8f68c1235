// Mean and percentiles over the last N samples (step times for the HUD and the benchmark), and the one quantile rule
// the benches use too.

/** The q-quantile of ascending `sorted`: its element at ⌊q·n⌋ (the last for q = 1); NaN for none. */
export const quantileOfSorted = (sorted: ArrayLike<number>, q: number): number =>
  sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN;

/** The q-quantile of `xs` (quantileOfSorted of a sorted copy). */
export const quantile = (xs: readonly number[], q: number): number =>
  quantileOfSorted(
    [...xs].sort((a, b) => a - b),
    q,
  );
export class RollingStats {
  private readonly buf: Float64Array;
  private n = 0;
  private at = 0;

  constructor(capacity: number) {
    this.buf = new Float64Array(capacity);
  }

  push(x: number): void {
    this.buf[this.at] = x;
    this.at = (this.at + 1) % this.buf.length;
    this.n = Math.min(this.n + 1, this.buf.length);
  }

  get count(): number {
    return this.n;
  }

  summary(): { mean: number; median: number; p99: number } {
    if (this.n === 0) return { mean: 0, median: 0, p99: 0 };
    const xs = Array.from(this.buf.subarray(0, this.n)).sort((a, b) => a - b);
    const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
    return { mean, median: quantileOfSorted(xs, 0.5), p99: quantileOfSorted(xs, 0.99) };
  }
}

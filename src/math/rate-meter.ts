// Events (frames, FORCE frames) or amounts (simulated seconds) per wall second over a sliding window.
export class RateMeter {
  private samples: { t: number; x: number }[] = [];
  constructor(private readonly windowMs = 1000) {}
  add(nowMs: number, amount: number): void {
    this.samples.push({ t: nowMs, x: amount });
    while (this.samples.length > 2 && nowMs - this.samples[0].t > this.windowMs) this.samples.shift();
  }
  rate(): number {
    if (this.samples.length < 2) return 0;
    const span = this.samples[this.samples.length - 1].t - this.samples[0].t;
    const total = this.samples.slice(1).reduce((s, x) => s + x.x, 0);
    return span > 0 ? (total * 1000) / span : 0;
  }
}

// The emulated device's clock under real time: one 1 ms tick per millisecond of wall time, caught up in whole ticks.

/** At most this many ticks are caught up at once (a hidden tab's or a stalled worker's timers come late). */
export const MAX_CATCH_UP_TICKS = 1000;

export class RealTimeTicks {
  constructor(private lastWallMs = performance.now()) {}

  /** The ticks owed at wall time nowMs (ms); they count as run. */
  due(nowMs: number): number {
    const ticks = Math.min(Math.floor(nowMs - this.lastWallMs), MAX_CATCH_UP_TICKS);
    if (ticks <= 0) return 0;
    this.lastWallMs += ticks;
    if (nowMs - this.lastWallMs > MAX_CATCH_UP_TICKS) this.lastWallMs = nowMs;
    return ticks;
  }
}

// The emulated device's clock under real time: one 1 ms tick per millisecond of wall time, caught up in whole ticks;
// and the bytes the host sent, each handed to the tick of the time it was sent. The emulated device runs in a
// browser worker, which the OS can deschedule for a while, where a real device's MCU would have kept its loop: when
// its worker catches up, each tick gets the bytes sent by then, so the device sees the host's real gaps, not its own.

/** At most this many ticks are caught up at once (a hidden tab's or a stalled worker's timers come late). */
export const MAX_CATCH_UP_TICKS = 1000;

export class RealTimeTicks {
  constructor(private lastWallMs = performance.now()) {}

  /** The wall time of the last tick counted, ms. */
  get wallMs(): number {
    return this.lastWallMs;
  }

  /** The ticks owed at wall time nowMs (ms); they count as run. */
  due(nowMs: number): number {
    const ticks = Math.min(Math.floor(nowMs - this.lastWallMs), MAX_CATCH_UP_TICKS);
    if (ticks <= 0) return 0;
    this.lastWallMs += ticks;
    if (nowMs - this.lastWallMs > MAX_CATCH_UP_TICKS) this.lastWallMs = nowMs;
    return ticks;
  }
}

/** Bytes from the host with the wall time (performance.timeOrigin + now, ms) they were sent. */
export interface CableChunk {
  atMs: number;
  bytes: Uint8Array;
}

/** The host's bytes waiting for the device tick of their time. */
export class CableInbox {
  private readonly queue: CableChunk[] = [];

  push(chunk: CableChunk): void {
    this.queue.push(chunk);
  }

  /** The bytes sent at or before atMs (same clock as CableChunk.atMs), in order; all of them without atMs. */
  due(atMs = Infinity): Uint8Array[] {
    let n = 0;
    while (n < this.queue.length && this.queue[n].atMs <= atMs) n++;
    return this.queue.splice(0, n).map((c) => c.bytes);
  }
}

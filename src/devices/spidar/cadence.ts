// A steady beat for the haptic and device workers. Browser timers are clamped to 4 ms once nested (250 Hz at best,
// about 240 Hz measured), too slow for a 500 Hz FORCE stream or a 1 kHz device loop. A cross-origin-isolated worker
// can sleep precisely with Atomics.wait instead, then yield to its event loop through a MessageChannel (which is
// not clamped) so messages and serial reads run between beats. Elsewhere it falls back to setInterval.

/** Call tick() about every periodMs until the returned stop is called. */
export function startCadence(periodMs: number, tick: () => void): () => void {
  if (!canSleep()) {
    const timer = setInterval(tick, periodMs);
    return () => clearInterval(timer);
  }
  const cell = new Int32Array(new SharedArrayBuffer(4));
  const channel = new MessageChannel();
  let stopped = false;
  let nextMs = performance.now() + periodMs;
  channel.port1.onmessage = () => {
    if (stopped) return;
    const waitMs = nextMs - performance.now();
    if (waitMs > 0) Atomics.wait(cell, 0, 0, waitMs);
    // A late beat (a long tick, a busy core) starts the schedule again from now rather than bunching up.
    nextMs = Math.max(nextMs + periodMs, performance.now());
    tick();
    channel.port2.postMessage(0);
  };
  channel.port2.postMessage(0);
  return () => {
    stopped = true;
    channel.port1.close();
  };
}

/** Atomics.wait is allowed in workers only, and SharedArrayBuffer only when cross-origin isolated. */
function canSleep(): boolean {
  const g = globalThis as { crossOriginIsolated?: boolean; document?: unknown };
  return typeof SharedArrayBuffer !== 'undefined' && g.crossOriginIsolated === true && g.document === undefined;
}

// Sim α's real-time cadence, apart from drawing. A timer ticks every SIM_TICK_MS and the loop steps Sim α for the
// wall time since the last tick, so a page that draws a few frames a second (WebGL on a CPU) still keeps Sim α, and
// the SPIDAR-H force stream that follows its steps, in real time: the draw call itself returns in a few ms, the
// GPU process does the rest.

/** The tick period, ms: 250 Hz, the FORCE rate the device needs, and Chromium's clamp for chained timeouts. */
export const SIM_TICK_MS = 4;

/** Call `tick(nowMs, elapsedS)` every periodMs until the returned stop is called. */
export function startTicker(tick: (nowMs: number, elapsedS: number) => void, periodMs = SIM_TICK_MS): () => void {
  let lastMs = performance.now();
  let timer: ReturnType<typeof setTimeout>;
  const run = (): void => {
    const nowMs = performance.now();
    const elapsedS = (nowMs - lastMs) / 1000;
    lastMs = nowMs;
    tick(nowMs, elapsedS);
    timer = setTimeout(run, periodMs);
  };
  timer = setTimeout(run, periodMs);
  return () => clearTimeout(timer);
}

// Sim α's real-time cadence, apart from drawing. A timer ticks every SIM_TICK_MS and the page steps Sim α for the
// wall time since it last did (it also does before each frame), so a page that draws a few frames a second (WebGL
// on a CPU) keeps Sim α, and the SPIDAR-H force stream that follows its steps, closer to real time.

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

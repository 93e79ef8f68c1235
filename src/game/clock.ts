// The clock policies of the one stepping stack (stepper.ts): when Sim α steps, and how long it waits for a due
// prediction. Real time pays out wall time through an accumulator, capped so a slow frame never spirals (the excess
// is dropped, and reported), and holds Sim α for a late prediction at most a setting's wall time; the manual clock
// steps only when asked (rvh.step, the tests, the study) and waits for every due prediction, so runs are
// deterministic.

export interface ClockPolicy {
  /** Time advances only when asked (rvh.step); wall time pays for nothing. */
  readonly manual: boolean;
  /** How long Sim α waits for a due prediction, ms of wall time: Infinity waits until it arrives, 0 never waits. */
  predictionHoldMs(): number;
  /** Real time: Sim α seconds per wall second (slow motion below 1). */
  timeScale(): number;
  /** Real time: the most wall time paid out at once, ms (the rest is dropped). */
  maxLagPerFrameMs(): number;
  /** A long run of asked-for steps lets the page draw this often, ms of wall time (undefined: never). */
  readonly yieldEveryMs: number | undefined;
}

/** The manual clock's run lets the page draw this often, ms of wall time. */
export const STEP_YIELD_MS = 100;

/** The manual clock: deterministic; `yieldEveryMs` lets a page draw during long runs (undefined in Node). */
export function manualClock(yieldEveryMs?: number): ClockPolicy {
  return {
    manual: true,
    predictionHoldMs: () => Infinity,
    timeScale: () => 1,
    maxLagPerFrameMs: () => 0,
    yieldEveryMs,
  };
}

export interface RealTimeSettings {
  maxPredictionHoldMs: number;
  timeScale: number;
  maxLagPerFrameMs: number;
}

/** Real time, read from live settings (they may change while it runs). */
export function realTimeClock(settings: () => RealTimeSettings): ClockPolicy {
  return {
    manual: false,
    predictionHoldMs: () => settings().maxPredictionHoldMs,
    timeScale: () => settings().timeScale,
    maxLagPerFrameMs: () => settings().maxLagPerFrameMs,
    yieldEveryMs: undefined,
  };
}

export interface ClockAdvance {
  steps: number;
  accumulatorS: number;
  droppedS: number;
}

/** How many fixed steps of dtS to run for elapsedS of wall time, at most maxLagS worth per frame. */
export function advanceAccumulator(accumulatorS: number, elapsedS: number, dtS: number, maxLagS: number): ClockAdvance {
  let acc = accumulatorS + Math.max(elapsedS, 0);
  let droppedS = 0;
  if (acc > maxLagS) {
    droppedS = acc - maxLagS;
    acc = maxLagS;
  }
  const steps = Math.floor(acc / dtS + 1e-9);
  return { steps, accumulatorS: acc - steps * dtS, droppedS };
}

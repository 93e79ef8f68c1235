// Real-time stepping by an accumulator, capped so a slow frame never spirals (the excess is dropped, and
// reported), plus the URL's clock choice.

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

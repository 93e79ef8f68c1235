// The mind's budget (ours, issue 23): a prediction planned within what the machine delivers. What one Sim β step of
// one member costs is measured from every result (its busiest worker's steps against its wall time); a request is
// then planned to arrive within the deadline: a horizon only as long as the predicted time to contact plus a margin,
// and as many ensemble members as fit. A result that arrives after its deadline is late, and counted.
import type { MindParams } from './params';

/**
 * The horizon reaches this far past the trigger's time to contact (the fist's contact, then the decision's), s, and
 * is at least HORIZON_MIN_S; when one member's steps for that miss the deadline, the least margin and floor instead.
 * Under the modelled clock, 4 seeds × 120 s of clicks: at 200 µs a step the full margin landed 1 of 160 (the least
 * always, 10), at 450 µs this rule 38 (the least always 12; the full always 32 of 80 on two seeds).
 */
export const HORIZON_MARGIN_S = 0.15;
export const HORIZON_MIN_S = 0.15;
export const HORIZON_LEAST_MARGIN_S = 0.08;
export const HORIZON_LEAST_MIN_S = 0.1;
/** A worker round trip's cost beyond its steps (posting the state, the reply), ms. */
export const ROUND_TRIP_MS = 2;
/** Until measured, one Sim β step of one member is taken to cost this (Chromium, this 2-core machine), ms. */
export const INITIAL_STEP_MS = 0.3;
/** Weight of the newest measurement in the running cost. */
const COST_SMOOTHING = 0.2;

export interface BudgetLimits {
  /** The longest horizon (the setting), s. */
  horizonS: number;
  /** Sim β's step Δt1, s. */
  timestepS: number;
  /** The most members (the setting K). */
  ensembleSize: number;
  /** Workers that share the members. */
  workers: number;
  /** A result should arrive within this much wall time of its request, ms. */
  deadlineMs: number;
}

export interface PredictionPlan {
  horizonS: number;
  /** Ensemble members (the fitted plan included). */
  members: number;
  /** The wall time the result is expected to take, ms. */
  expectedMs: number;
}

/** The wall time a result of `steps` (its busiest worker's) takes at stepMs a step, the round trip included, ms. */
export const resultCostMs = (steps: number, stepMs: number): number => ROUND_TRIP_MS + steps * stepMs;

/** Sim β steps the busiest worker runs for `members` members over horizonS. */
export const busiestSteps = (horizonS: number, timestepS: number, members: number, workers: number): number =>
  Math.ceil(members / Math.max(1, workers)) * Math.ceil(horizonS / timestepS - 1e-9);

/**
 * The plan for a threat `timeToContactS` away: the horizon the contact needs (within its limits, shorter on a slow
 * machine), then the most members whose expected wall time fits the deadline (at least one: a late prediction beats
 * none).
 */
export function planPrediction(timeToContactS: number, stepMs: number, lim: BudgetLimits): PredictionPlan {
  const ttc = Number.isFinite(timeToContactS) ? Math.max(0, timeToContactS) : lim.horizonS;
  const full = Math.min(lim.horizonS, Math.max(HORIZON_MIN_S, ttc + HORIZON_MARGIN_S));
  const fits = resultCostMs(busiestSteps(full, lim.timestepS, 1, 1), stepMs) <= lim.deadlineMs;
  const horizonS = fits ? full : Math.min(lim.horizonS, Math.max(HORIZON_LEAST_MIN_S, ttc + HORIZON_LEAST_MARGIN_S));
  const expected = (k: number) => resultCostMs(busiestSteps(horizonS, lim.timestepS, k, lim.workers), stepMs);
  let members = Math.max(1, lim.ensembleSize);
  while (members > 1 && expected(members) > lim.deadlineMs) members--;
  return { horizonS, members, expectedMs: expected(members) };
}

/** The mind's settings the budget reads. */
export type BudgetParams = Pick<
  MindParams,
  | 'horizonS'
  | 'simBetaTimestepS'
  | 'ensembleSize'
  | 'predictionDeadlineMs'
  | 'modelledStepCostUs'
  | 'predictionLatencyS'
>;

/**
 * The plan for a request: from the measured step cost in real time (stepMs), from the modelled one under the manual
 * clock (stepMs undefined; the exact mode models a machine that costs nothing, so every member fits).
 */
export function planRequest(p: BudgetParams, timeToContactS: number, stepMs: number | undefined, workers: number) {
  return planPrediction(timeToContactS, stepMs ?? p.modelledStepCostUs / 1000, {
    horizonS: p.horizonS,
    timestepS: p.simBetaTimestepS,
    ensembleSize: p.ensembleSize,
    workers,
    deadlineMs: p.predictionDeadlineMs,
  });
}

/** Under the manual clock, the wall time a result of `steps` (its busiest worker's) is taken to have cost, ms. */
export const modelledCostMs = (p: BudgetParams, steps: number): number =>
  p.modelledStepCostUs > 0 ? resultCostMs(steps, p.modelledStepCostUs / 1000) : p.predictionLatencyS * 1000;

/** The running cost of a step, and the count of results and late ones. */
export class PredictionBudget {
  stepMs = INITIAL_STEP_MS;
  results = 0;
  late = 0;
  /** The last result's wall time from request to arrival, ms. */
  lastRoundTripMs = 0;

  /**
   * A result arrived: its busiest worker ran `steps` steps in `wallMs`; it took `roundTripMs` against `deadlineMs`.
   * Returns whether it was late.
   */
  record(steps: number, wallMs: number, roundTripMs: number, deadlineMs: number): boolean {
    if (steps > 0 && Number.isFinite(wallMs) && wallMs >= 0) {
      const measured = wallMs / steps;
      this.stepMs = this.results ? this.stepMs + COST_SMOOTHING * (measured - this.stepMs) : measured;
    }
    this.results++;
    this.lastRoundTripMs = roundTripMs;
    const late = roundTripMs > deadlineMs;
    if (late) this.late++;
    return late;
  }
}

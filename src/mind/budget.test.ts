import { describe, expect, it } from 'vitest';
import {
  busiestSteps,
  HORIZON_LEAST_MARGIN_S,
  HORIZON_LEAST_MIN_S,
  HORIZON_MARGIN_S,
  HORIZON_MIN_S,
  planPrediction,
  PredictionBudget,
  ROUND_TRIP_MS,
} from './budget';

const limits = { horizonS: 0.5, timestepS: 0.004, ensembleSize: 4, workers: 1, deadlineMs: 20 };

describe('the prediction budget', () => {
  it('plans a horizon of the time to contact plus the margin, within the shortest and the setting', () => {
    expect(planPrediction(0.1, 0, limits).horizonS).toBeCloseTo(0.1 + HORIZON_MARGIN_S, 12);
    expect(planPrediction(0, 0, limits).horizonS).toBe(HORIZON_MIN_S);
    expect(planPrediction(2, 0, limits).horizonS).toBe(0.5);
    expect(planPrediction(Infinity, 0, limits).horizonS).toBe(0.5);
  });

  it('takes the least margin on a machine too slow for the full one within the deadline', () => {
    // ttc 0.05 s: the full horizon 0.2 s, 50 steps of 4 ms; at 0.45 ms a step 2 + 22.5 ms > 20.
    expect(planPrediction(0.05, 0.45, limits).horizonS).toBeCloseTo(0.05 + HORIZON_LEAST_MARGIN_S, 9);
    expect(planPrediction(0, 5, limits).horizonS).toBe(HORIZON_LEAST_MIN_S);
    // At 0.2 ms, 2 + 10 ms fits.
    expect(planPrediction(0.05, 0.2, limits).horizonS).toBeCloseTo(0.05 + HORIZON_MARGIN_S, 9);
  });

  it('takes as many members as fit the deadline, and at least one', () => {
    // A 0.25 s horizon at 4 ms: 63 steps a member; at 0.1 ms a step, 2 + 63 × k × 0.1 ≤ 20 holds for k ≤ 2.
    const ttc = 0.25 - HORIZON_MARGIN_S;
    const plan = planPrediction(ttc, 0.1, limits);
    expect(plan.members).toBe(2);
    expect(plan.expectedMs).toBeCloseTo(ROUND_TRIP_MS + 2 * 63 * 0.1, 9);
    expect(planPrediction(ttc, 10, limits).members).toBe(1);
    expect(planPrediction(ttc, 0, limits).members).toBe(4);
    // Two workers share the members.
    expect(planPrediction(ttc, 0.1, { ...limits, workers: 2 }).members).toBe(4);
  });

  it('counts steps of the busiest worker', () => {
    expect(busiestSteps(0.25, 0.004, 3, 2)).toBe(2 * 63);
    expect(busiestSteps(0.2, 0.004, 1, 1)).toBe(50);
  });

  it('follows the measured cost of a step and counts the late results', () => {
    const b = new PredictionBudget();
    b.record(100, 20, 22, 20);
    expect(b.stepMs).toBeCloseTo(0.2, 12);
    for (let i = 0; i < 40; i++) b.record(100, 10, 12, 20);
    expect(b.stepMs).toBeCloseTo(0.1, 3);
    expect(b).toMatchObject({ results: 41, late: 1, lastRoundTripMs: 12 });
    b.record(0, NaN, 30, 20);
    expect(b.stepMs).toBeCloseTo(0.1, 3);
    expect(b.late).toBe(2);
  });
});

import { describe, expect, it } from 'vitest';
import { ensembleDecision, type PredictedContact } from './decision';
import { shareOut } from './worker-pool';

const contact = (pattern: 1 | 3, t: number): PredictedContact => ({
  vhRole: pattern === 1 ? 'head' : 'left_hand',
  userRole: 'right_hand',
  pattern,
  importance: pattern === 1 ? 'high' : 'medium',
  pos: [0, 0, 1.5],
  vhLocal: [0, 0, 0],
  userLocal: [0, 0, 0],
  realTimeS: 0,
  predictedTimeS: t,
  normalForceN: 10,
});

describe('ensemble decision', () => {
  it('weighs each pattern by importance × probability: a ① in a third of the rollouts beats a ③ in the rest', () => {
    const d = ensembleDecision([
      contact(3, 0.1),
      contact(1, 0.2),
      contact(3, 0.1),
      undefined,
      contact(1, 0.15),
      contact(3, 0.1),
    ]);
    expect(d.decision?.pattern).toBe(1);
    expect(d.probability).toBeCloseTo(2 / 6, 12);
    // The earliest of the rollouts that predicted it: the dodge is paced for the soonest plausible hit.
    expect(d.decision?.predictedTimeS).toBe(0.15);
    expect(d.patternShare[3]).toBeCloseTo(0.5, 12);
  });

  it('keeps the medium pattern when the high one is too unlikely, and is the single decision for one rollout', () => {
    const few = ensembleDecision([contact(1, 0.2), ...Array.from({ length: 9 }, () => contact(3, 0.1))]);
    expect(few.decision?.pattern).toBe(3);
    expect(few.probability).toBeCloseTo(0.9, 12);
    expect(ensembleDecision([contact(1, 0.2)]).decision?.predictedTimeS).toBe(0.2);
    expect(ensembleDecision([undefined, undefined]).decision).toBeUndefined();
  });

  it('shares K members out among the workers, each member once, the first with the request’s own plans', () => {
    const plan = (x: number) => ({ right: { kind: 'hold' as const, pos: [x, 0, 0] as [number, number, number] } });
    const req = {
      id: 1,
      state: new Float64Array(3),
      realTimeS: 0,
      vhReaches: [],
      handPlans: plan(0),
      members: [plan(1), plan(2), plan(3), plan(4)],
      horizonS: 0.1,
      mediumWindowS: 0.1,
    };
    const shares = shareOut(req, 2);
    const xs = shares.map((s) => [s.handPlans, ...(s.members ?? [])].map((p) => (p.right as { pos: number[] }).pos[0]));
    expect(xs).toEqual([
      [0, 1, 2],
      [3, 4],
    ]);
    expect(shareOut(req, 8)).toHaveLength(5);
  });
});

import { beforeAll, describe, expect, it } from 'vitest';
import { SimAlpha } from './sim-alpha';
import { DEFAULT_SCENE } from '../body/mjcf';
import { seededRandom } from '../math/random';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { Mind } from '../mind/mind';
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import { LocalPredictor, type Predictor } from '../mind/predictor';
import type { PredictionRequest } from '../mind/sim-beta';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

/** A Sim β that never answers (a worker gone quiet): it only counts the requests. */
class SilentPredictor implements Predictor {
  readonly workers = 1;
  readonly requests: PredictionRequest[] = [];
  request(req: PredictionRequest): void {
    this.requests.push(req);
  }
  dispose(): void {}
}

describe('the prediction scheduler', () => {
  it('does not let a pending prediction block a new threat from the other hand', () => {
    const w = new SimAlpha(mj, DEFAULT_SCENE);
    const silent = new SilentPredictor();
    const params = { ...DEFAULT_MIND_PARAMS, spontaneousAttacks: false };
    w.mind = new Mind(params, silent, seededRandom(1), false, 1);
    w.run(300);
    w.punch({ hand: 'right', target: w.bodyPos('vh', 'head'), duration: 0.3 });
    w.run(200);
    const right = w.mind.events().filter((e) => e.kind === 'prediction');
    expect(right.map((e) => e.kind === 'prediction' && e.hand)).toEqual(['right']);
    expect(w.mind.snapshot().predicting).toBe(true);
    w.punch({ hand: 'left', target: w.bodyPos('vh', 'chest'), duration: 0.3 });
    w.run(200);
    const hands = w.mind.events().flatMap((e) => (e.kind === 'prediction' ? [e.hand] : []));
    expect(hands).toEqual(['right', 'left']);
    expect(silent.requests).toHaveLength(2);
    w.dispose();
  });

  it('under the modelled manual clock uses a result after its modelled cost, and counts it late past the deadline', () => {
    const run = (modelledStepCostUs: number) => {
      const w = new SimAlpha(mj, DEFAULT_SCENE);
      const params = { ...DEFAULT_MIND_PARAMS, spontaneousAttacks: false, modelledStepCostUs };
      w.mind = new Mind(params, new LocalPredictor(mj, DEFAULT_SCENE), seededRandom(1), true, 1);
      w.run(300);
      w.punch({ hand: 'right', target: w.bodyPos('vh', 'head'), duration: 0.3 });
      w.run(400);
      const events = w.mind.events();
      const request = events.find((e) => e.kind === 'prediction');
      const result = events.find((e) => e.kind === 'result');
      const decision = events.find((e) => e.kind === 'decision');
      const budget = w.mind.snapshot().budget;
      w.dispose();
      if (request?.kind !== 'prediction' || result?.kind !== 'result' || !decision)
        throw new Error(`no prediction: ${JSON.stringify(events.slice(0, 8))}`);
      return { requestS: request.t, result, decisionS: decision.t, budget };
    };
    const exact = run(0);
    expect(exact.decisionS - exact.requestS).toBeCloseTo(DEFAULT_MIND_PARAMS.predictionLatencyS, 9);
    expect(exact.result.late).toBe(false);
    const modelled = run(400);
    // 0.4 ms a step: the busiest worker's steps (the rollout's), plus the round trip; past the 20 ms deadline.
    expect(modelled.result.tookMs).toBeGreaterThan(20);
    expect(modelled.result.late).toBe(true);
    expect(modelled.budget.late).toBeGreaterThan(0);
    expect(modelled.decisionS - modelled.requestS).toBeGreaterThanOrEqual(modelled.result.tookMs / 1000 - 1e-9);
  });
});

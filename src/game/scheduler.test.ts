import { beforeAll, describe, expect, it } from 'vitest';
import { SimAlpha } from './sim-alpha';
import { DEFAULT_SCENE } from '../body/mjcf';
import { seededRandom } from '../math/random';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { Mind } from '../mind/mind';
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import type { Predictor } from '../mind/predictor';
import type { PredictionRequest } from '../mind/sim-beta';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

/** A Sim β that never answers (a worker gone quiet): it only counts the requests. */
class SilentPredictor implements Predictor {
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
});

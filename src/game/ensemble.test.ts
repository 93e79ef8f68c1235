import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import { seededRandom } from '../math/random';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { Mind } from '../mind/mind';
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import { LocalPredictor } from '../mind/predictor';
import { SimAlpha } from './sim-alpha';
import { simBetaScene } from '../mind/sim-beta-scene';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

describe('an ensemble of K rollouts in the mind', () => {
  /** One punch at the VH's head under the manual clock with K = 4; the mind's log. */
  function run(seed: number): string {
    const params = { ...DEFAULT_MIND_PARAMS, ensembleSize: 4, spontaneousAttacks: false };
    const predictor = new LocalPredictor(mj, simBetaScene(DEFAULT_SCENE, params.simBetaTimestepS));
    const w = new SimAlpha(mj, DEFAULT_SCENE);
    w.mind = new Mind(params, predictor, seededRandom(seed), true, seed);
    w.run(300);
    const head = w.bodyPos('vh', 'head');
    w.punch({ hand: 'right', target: [head[0] + 0.05, head[1] - 0.04, head[2]], peakSpeedMps: 4 });
    w.run(300);
    const events = w.mind.events().filter((e) => e.kind !== 'result');
    const snapshot = w.mind.snapshot();
    w.dispose();
    predictor.dispose();
    expect(events.some((e) => e.kind === 'decision')).toBe(true);
    expect(snapshot.fan.length).toBe(4);
    return JSON.stringify(events);
  }

  it('gives the same reactions under the same seed', () => {
    expect(run(5)).toBe(run(5));
  });
});

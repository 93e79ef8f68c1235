// How the mind reaches Sim β: through a Web Worker in the page, or in-process (tests, Node benchmarks).
// Both deliver one PredictionResult per request; a newer request supersedes an older one.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { Mujoco } from '../physics/load-mujoco';
import type { PredictedContact } from './decision';
import { World } from '../world/world';
import { predictionSpeed, runRollout, type PredictionRequest, type PredictionResult } from './sim-beta';

export interface PredictorStats {
  /** Wall time of the last prediction, ms. */
  wallMs: number;
  /** Simulated seconds per wall second of the last prediction. */
  speed: number;
  /** Sim β steps its busiest worker ran for it (the wall time is that worker's). */
  steps: number;
}

export interface PredictionCallbacks {
  /** Once, with the whole result (not at all if superseded). */
  onResult: (r: PredictionResult, stats: PredictorStats) => void;
  onError: (message: string) => void;
  /** Each predicted contact as soon as Sim β finds it. */
  onContact?: (c: PredictedContact) => void;
}

export interface Predictor {
  /** Workers that share an ensemble's members (the budget plans for them). */
  readonly workers: number;
  request(req: PredictionRequest, cb: PredictionCallbacks): void;
  dispose(): void;
}

/** Sim β in this thread: the request runs to the end at once (results are used at their due time by the mind). */
export class LocalPredictor implements Predictor {
  readonly workers = 1;
  private readonly beta: World;

  constructor(mj: Mujoco, scene: SceneOptions, gains?: ControlGains) {
    this.beta = new World(mj, scene, gains);
  }

  request(req: PredictionRequest, cb: PredictionCallbacks): void {
    const t0 = performance.now();
    let result: PredictionResult;
    try {
      result = runRollout(this.beta, req, cb.onContact);
    } catch (e) {
      cb.onError((e as Error).message);
      return;
    }
    const wallMs = performance.now() - t0;
    cb.onResult(result, { wallMs, speed: predictionSpeed(result.lookAheadS, wallMs), steps: result.steps });
  }

  dispose(): void {
    this.beta.dispose();
  }
}

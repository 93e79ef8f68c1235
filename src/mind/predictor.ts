// How the mind reaches Sim β: through a Web Worker in the page, or in-process (tests, Node benchmarks).
// Both deliver one PredictionResult per request; a newer request supersedes an older one.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { Mujoco } from '../physics/load-mujoco';
import { SimBeta, type PredictionRequest, type PredictionResult } from './sim-beta';

export interface PredictorStats {
  /** Wall time of the last prediction, ms. */
  wallMs: number;
  /** Simulated seconds per wall second of the last prediction. */
  speed: number;
}

export interface Predictor {
  /** Ask for a prediction; onResult is called once (not at all if superseded or on failure: onError). */
  request(req: PredictionRequest, onResult: (r: PredictionResult, stats: PredictorStats) => void, onError: (message: string) => void): void;
  dispose(): void;
}

/** Sim β in this thread: the request runs to the end at once (results are used at their due time by the mind). */
export class LocalPredictor implements Predictor {
  private readonly beta: SimBeta;

  constructor(mj: Mujoco, scene: SceneOptions, gains?: ControlGains) {
    this.beta = new SimBeta(mj, scene, gains);
  }

  request(req: PredictionRequest, onResult: (r: PredictionResult, stats: PredictorStats) => void, onError: (message: string) => void): void {
    const t0 = performance.now();
    let result: PredictionResult;
    try {
      result = this.beta.begin(req).finish();
    } catch (e) {
      onError((e as Error).message);
      return;
    }
    const wallMs = performance.now() - t0;
    onResult(result, { wallMs, speed: result.lookAheadS / Math.max(wallMs / 1000, 1e-9) });
  }

  dispose(): void {
    this.beta.dispose();
  }
}

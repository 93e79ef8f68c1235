// A pool of Sim β workers for an ensemble: the K rollouts of a request are shared out among the workers in
// contiguous runs, each runs its share in turn, and the shares' results are combined in member order. N comes
// from navigator.hardwareConcurrency, leaving one core to Sim α (at least one worker), and one more is kept loaded
// as the spare that replaces a dead one. A newer request makes the older stale in every worker.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { PredictionCallbacks, Predictor } from './predictor';
import {
  combineResults,
  memberPlans,
  predictionSpeed,
  type PredictionRequest,
  type PredictionResult,
} from './sim-beta';
import { SpareWorker } from './sim-beta-worker';
import { WorkerPredictor } from './worker-predictor';

/** Workers for a machine with `cores` logical cores: one is left to Sim α and the page. */
export function poolSize(cores: number | undefined): number {
  return Math.max(1, Math.floor(cores ?? 1) - 1);
}

/**
 * The request's members shared out among n workers in contiguous runs (worker 0 gets the first members, the
 * request's own plans among them), so the shares' results, taken in worker order, are in member order.
 */
export function shareOut(req: PredictionRequest, n: number): PredictionRequest[] {
  const plans = memberPlans(req);
  const size = Math.ceil(plans.length / Math.max(1, Math.min(n, plans.length)));
  const shares: PredictionRequest[] = [];
  for (let from = 0; from < plans.length; from += size) {
    const [first, ...rest] = plans.slice(from, from + size);
    const record = from === 0 ? req.record : undefined;
    shares.push({
      ...req,
      state: req.state.slice(),
      handPlans: first,
      members: rest.length ? rest : undefined,
      record,
    });
  }
  return shares;
}

export class WorkerPool implements Predictor {
  private readonly predictors: WorkerPredictor[];
  /** One more worker, loaded, for whichever of the pool's is found dead (sim-beta-worker.ts). */
  private readonly spare: SpareWorker;

  constructor(
    scene: SceneOptions,
    gains: ControlGains,
    wasmUrl: string,
    /** Starts a Sim β worker (workers/spawn.ts). */
    spawn: () => Worker,
    onCrash: (message: string) => void,
    size: number,
    silenceMs?: number,
  ) {
    const spare = new SpareWorker({ type: 'init', scene, gains, wasmUrl }, spawn);
    this.spare = spare;
    this.predictors = Array.from(
      { length: Math.max(1, size) },
      () => new WorkerPredictor(() => spare.take(), onCrash, silenceMs),
    );
    // Started once the pool's own workers are up, so it does not slow their start.
    void this.whenReady().then(
      () => spare.fill(),
      () => spare.fill(),
    );
  }

  get workers(): number {
    return this.predictors.length;
  }

  /** Resolves when every worker has loaded MuJoCo and the model. */
  async whenReady(): Promise<void> {
    await Promise.all(this.predictors.map((w) => w.whenReady()));
  }

  request(req: PredictionRequest, cb: PredictionCallbacks): void {
    const shares = shareOut(req, this.predictors.length);
    const parts = new Array<PredictionResult | undefined>(shares.length);
    let wallMs = 0;
    let steps = 0;
    let failed = false;
    shares.forEach((share, i) => {
      this.predictors[i].request(share, {
        onContact: cb.onContact,
        onError: (message) => {
          if (failed) return;
          failed = true;
          cb.onError(message);
        },
        onResult: (r, stats) => {
          parts[i] = r;
          if (stats.wallMs >= wallMs) {
            wallMs = stats.wallMs;
            steps = stats.steps;
          }
          if (failed || parts.some((p) => !p)) return;
          const result = combineResults(parts as PredictionResult[]);
          cb.onResult(result, { wallMs, speed: predictionSpeed(result.lookAheadS, wallMs), steps });
        },
      });
    });
  }

  dispose(): void {
    this.spare.dispose();
    for (const w of this.predictors) w.dispose();
  }
}

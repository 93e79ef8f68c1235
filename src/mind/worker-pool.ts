// A pool of Sim β workers for an ensemble: the K rollouts of a request are shared out among the workers (member
// k to worker k mod N), each runs its share in turn, and the shares' results are combined in member order. N comes
// from navigator.hardwareConcurrency, leaving one core to Sim α (at least one worker). A newer request makes the
// older stale in every worker.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import { ensembleDecision } from './decision';
import type { PredictionCallbacks, Predictor } from './predictor';
import { combineResults, predictionSpeed, type PredictionRequest, type PredictionResult } from './sim-beta';
import { WorkerPredictor } from './worker-predictor';

/** Workers for a machine with `cores` logical cores: one is left to Sim α and the page. */
export function poolSize(cores: number | undefined): number {
  return Math.max(1, Math.floor(cores ?? 1) - 1);
}

/** Member k of the request (0 = its own hand plans, then each of `members`) as a request of its own. */
function memberPlans(req: PredictionRequest, k: number): PredictionRequest['handPlans'] {
  return k === 0 ? req.handPlans : req.members![k - 1];
}

/** The request's members shared out among n workers: worker i gets members i, i + n, … (as a request each). */
export function shareOut(req: PredictionRequest, n: number): PredictionRequest[] {
  const count = 1 + (req.members?.length ?? 0);
  const shares: PredictionRequest[] = [];
  for (let i = 0; i < Math.min(n, count); i++) {
    const ks = Array.from({ length: Math.ceil((count - i) / n) }, (_, j) => i + j * n);
    const [first, ...rest] = ks.map((k) => memberPlans(req, k));
    const record = i === 0 ? req.record : undefined;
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

/** One result from the shares' results, in member order again (worker i's j-th member is member i + j·n). */
function inMemberOrder(parts: readonly PredictionResult[], n: number): PredictionResult {
  const members = parts
    .flatMap((p, i) => p.memberDecisions.map((d, j) => ({ k: i + j * n, d, path: p.fan[j] ?? p.handPath })))
    .sort((a, b) => a.k - b.k);
  const memberDecisions = members.map((m) => m.d);
  const { decision, probability } = ensembleDecision(memberDecisions);
  return { ...combineResults(parts), memberDecisions, fan: members.map((m) => m.path), decision, probability };
}

export class WorkerPool implements Predictor {
  private readonly workers: WorkerPredictor[];

  constructor(
    scene: SceneOptions,
    gains: ControlGains,
    wasmUrl: string,
    onCrash: (message: string) => void,
    size: number,
  ) {
    this.workers = Array.from({ length: Math.max(1, size) }, () => new WorkerPredictor(scene, gains, wasmUrl, onCrash));
  }

  get size(): number {
    return this.workers.length;
  }

  /** Resolves when every worker has loaded MuJoCo and the model. */
  async whenReady(): Promise<void> {
    await Promise.all(this.workers.map((w) => w.whenReady()));
  }

  request(req: PredictionRequest, cb: PredictionCallbacks): void {
    const shares = shareOut(req, this.workers.length);
    const parts = new Array<PredictionResult | undefined>(shares.length);
    let wallMs = 0;
    let failed = false;
    shares.forEach((share, i) => {
      this.workers[i].request(share, {
        onContact: cb.onContact,
        onError: (message) => {
          if (failed) return;
          failed = true;
          cb.onError(message);
        },
        onResult: (r, stats) => {
          parts[i] = r;
          wallMs = Math.max(wallMs, stats.wallMs);
          if (failed || parts.some((p) => !p)) return;
          const result = inMemberOrder(parts as PredictionResult[], this.workers.length);
          cb.onResult(result, { wallMs, speed: predictionSpeed(result.lookAheadS, wallMs) });
        },
      });
    });
  }

  dispose(): void {
    for (const w of this.workers) w.dispose();
  }
}

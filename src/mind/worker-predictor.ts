// Sim β in a real Web Worker. Results stream back; a request made while another runs makes that one stale.
// A crashed worker, or one that sends an invalid result, is reported and replaced on the next request.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { FromWorker, ToWorker } from './worker-protocol';
import type { PredictionCallbacks, Predictor } from './predictor';
import { resultProblem } from './result-check';
import { predictionSpeed, type PredictionRequest } from './sim-beta';

/** A prediction not answered within this wall time means the worker is dead or hung (generous: a restarted
 * worker first loads MuJoCo), ms. */
export const PREDICTION_TIMEOUT_MS = 15000;

export class WorkerPredictor implements Predictor {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private worker: Worker | undefined;
  private ready: Promise<void> | undefined;
  private pending:
    ({ id: number; req: Pick<PredictionRequest, 'id' | 'realTimeS' | 'horizonS'> } & PredictionCallbacks) | undefined;

  constructor(
    private readonly scene: SceneOptions,
    private readonly gains: ControlGains,
    private readonly wasmUrl: string,
    private readonly onCrash: (message: string) => void,
  ) {
    this.start();
  }

  /** Resolves when the worker has loaded MuJoCo and the model. */
  whenReady(): Promise<void> {
    return this.ready ?? Promise.resolve();
  }

  private start(): void {
    const worker = new Worker(new URL('../workers/sim-beta.worker.ts', import.meta.url), { type: 'module' });
    this.worker = worker;
    this.ready = new Promise<void>((resolve, reject) => {
      worker.onmessage = (ev: MessageEvent<FromWorker>) => {
        const m = ev.data;
        if (m.type === 'ready') resolve();
        else if (m.type === 'contact') {
          if (this.pending?.id === m.id) this.pending.onContact?.(m.contact);
        } else if (m.type === 'result') {
          const p = this.pending;
          if (p && p.id === m.result.id) {
            const problem = resultProblem(p.req, m.result);
            if (problem) {
              // A faulty worker: its result is dropped, and a fresh worker takes the next request.
              this.fail(`Sim β sent an invalid result (${problem}); the worker was restarted`);
              this.worker?.terminate();
              this.worker = undefined;
              return;
            }
            this.pending = undefined;
            clearTimeout(this.timer);
            p.onResult(m.result, { wallMs: m.wallMs, speed: predictionSpeed(m.result.lookAheadS, m.wallMs) });
          }
        } else {
          reject(new Error(m.message));
          this.fail(m.message);
        }
      };
      worker.onerror = (ev) => {
        ev.preventDefault();
        const message = `the Sim β worker crashed: ${ev.message || 'unknown error'}`;
        reject(new Error(message));
        this.fail(message);
        this.worker?.terminate();
        this.worker = undefined;
      };
    });
    this.ready.catch(() => undefined);
    worker.postMessage({
      type: 'init',
      scene: this.scene,
      gains: this.gains,
      wasmUrl: this.wasmUrl,
    } satisfies ToWorker);
  }

  private fail(message: string): void {
    clearTimeout(this.timer);
    const p = this.pending;
    this.pending = undefined;
    p?.onError(message);
    this.onCrash(message);
  }

  request(req: PredictionRequest, cb: PredictionCallbacks): void {
    if (!this.worker) this.start();
    this.pending = { id: req.id, req: { id: req.id, realTimeS: req.realTimeS, horizonS: req.horizonS }, ...cb };
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.worker?.terminate();
      this.worker = undefined;
      this.fail(`Sim β did not answer within ${PREDICTION_TIMEOUT_MS / 1000} s`);
    }, PREDICTION_TIMEOUT_MS);
    this.worker!.postMessage({ type: 'predict', req } satisfies ToWorker, [req.state.buffer]);
  }

  dispose(): void {
    clearTimeout(this.timer);
    this.worker?.terminate();
    this.worker = undefined;
    this.pending = undefined;
  }
}

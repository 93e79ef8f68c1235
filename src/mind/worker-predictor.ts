// Sim β in a real Web Worker. Results stream back; a request made while another runs makes that one stale.
// A crashed worker is reported and replaced on the next request.
import type { SceneOptions } from '../body/mjcf';
import type { FromWorker, ToWorker } from '../workers/protocol';
import type { Predictor, PredictorStats } from './predictor';
import type { PredictionRequest, PredictionResult } from './sim-beta';
import type { PredictedContact } from './decision';

export class WorkerPredictor implements Predictor {
  private worker: Worker | undefined;
  private ready: Promise<void> | undefined;
  private pending: { id: number; onResult: (r: PredictionResult, s: PredictorStats) => void; onError: (m: string) => void } | undefined;
  onContact: (id: number, c: PredictedContact) => void = () => {};

  constructor(
    private readonly scene: SceneOptions,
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
        else if (m.type === 'contact') this.onContact(m.id, m.contact);
        else if (m.type === 'result') {
          const p = this.pending;
          if (p && p.id === m.result.id) {
            this.pending = undefined;
            p.onResult(m.result, { wallMs: m.wallMs, speed: m.result.lookAheadS / Math.max(m.wallMs / 1000, 1e-9) });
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
    worker.postMessage({ type: 'init', scene: this.scene, wasmUrl: this.wasmUrl } satisfies ToWorker);
  }

  private fail(message: string): void {
    const p = this.pending;
    this.pending = undefined;
    p?.onError(message);
    this.onCrash(message);
  }

  request(req: PredictionRequest, onResult: (r: PredictionResult, s: PredictorStats) => void, onError: (message: string) => void): void {
    if (!this.worker) this.start();
    this.pending = { id: req.id, onResult, onError };
    this.worker!.postMessage({ type: 'predict', req } satisfies ToWorker, [req.state.buffer]);
  }

  /** For the crash test path: kill the worker as a crash would. */
  crashForTest(): void {
    this.worker?.terminate();
    this.worker = undefined;
    this.fail('the Sim β worker was terminated');
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = undefined;
    this.pending = undefined;
  }
}

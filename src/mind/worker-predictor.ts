// Sim β in a real Web Worker. Results stream back; a request made while another runs makes that one stale.
// A crashed worker, one that sends an invalid result, and one that goes silent while a prediction is due (it
// reports progress after every chunk of ROLLOUT_CHUNK_STEPS steps) is reported, terminated and replaced at once,
// by the pool's spare (sim-beta-worker.ts) when it has one.
import type { FromWorker } from './worker-protocol';
import type { PredictionCallbacks, Predictor } from './predictor';
import { resultProblem } from './result-check';
import { predictionSpeed, type PredictionRequest } from './sim-beta';
import type { SimBetaWorker } from './sim-beta-worker';

/** A prediction not answered within this wall time means the worker is dead or hung (generous: a worker that is
 * not a loaded spare first loads MuJoCo), ms. */
export const PREDICTION_TIMEOUT_MS = 15000;

/**
 * A ready worker silent this long while a prediction is due is dead (a busy loop, a closed worker, a lost handler),
 * ms of wall time, or SILENCE_CHUNKS of its own last chunk's time if that is longer: a worker is judged against its
 * own pace, so one the CPU starves (a busy page, another program) is slow, not dead. Under the manual clock a false
 * verdict would change a deterministic run, so it waits longer. (250 ms in real time restarted a live worker on a
 * busy 2-core machine: "silent for 408 ms".)
 */
export const WORKER_SILENCE_MS = { realTime: 500, manualClock: 1000 } as const;
export const SILENCE_CHUNKS = 10;
/** How often silence is checked, ms; a check this much later than asked means the page's own thread was busy (the
 * worker's messages may be waiting behind it), so without a shared heartbeat that check gives no verdict. */
const SILENCE_CHECK_MS = 50;
const CHECK_LATE_MS = 100;

export class WorkerPredictor implements Predictor {
  readonly workers = 1;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private silenceCheck: ReturnType<typeof setInterval> | undefined;
  private lastHeardMs = 0;
  private lastCheckMs = 0;
  /** The worker's last chunk's time by its own clock, ms (its messages say it too). */
  private lastChunkMs = 0;
  private isReady = false;
  private worker: SimBetaWorker | undefined;
  private ready: Promise<void> | undefined;
  private pending:
    ({ id: number; req: Pick<PredictionRequest, 'id' | 'realTimeS' | 'horizonS'> } & PredictionCallbacks) | undefined;

  constructor(
    /** A worker on this predictor's model: the pool's spare (loaded already) or a new one. */
    private readonly spawn: () => SimBetaWorker,
    private readonly onCrash: (message: string) => void,
    private readonly silenceMs: number = WORKER_SILENCE_MS.realTime,
  ) {
    this.start();
  }

  /** Resolves when the worker has loaded MuJoCo and the model. */
  whenReady(): Promise<void> {
    return this.ready ?? Promise.resolve();
  }

  private start(): void {
    const worker = this.spawn();
    this.worker = worker;
    this.isReady = false;
    this.lastChunkMs = 0;
    this.ready = new Promise<void>((resolve, reject) => {
      const onMessage = (m: FromWorker) => {
        if (worker !== this.worker) return;
        this.lastHeardMs = performance.now();
        if (m.type === 'ready') {
          this.isReady = true;
          resolve();
        } else if (m.type === 'progress') this.lastChunkMs = m.chunkMs;
        else if (m.type === 'contact') {
          if (this.pending?.id === m.id) this.pending.onContact?.(m.contact);
        } else if (m.type === 'result') {
          const p = this.pending;
          if (p && p.id === m.result.id) {
            const problem = resultProblem(p.req, m.result);
            if (problem) {
              // A faulty worker: its result is dropped, and a fresh worker takes the next request.
              this.replace(`Sim β sent an invalid result (${problem}); the worker was restarted`);
              return;
            }
            this.pending = undefined;
            this.stopTimers();
            p.onResult(m.result, {
              wallMs: m.wallMs,
              speed: predictionSpeed(m.result.lookAheadS, m.wallMs),
              steps: m.result.steps,
            });
          }
        } else {
          reject(new Error(m.message));
          this.fail(m.message);
        }
      };
      const onCrash = (message: string) => {
        reject(new Error(message));
        this.fail(message);
        worker.terminate();
        if (worker === this.worker) this.worker = undefined;
      };
      worker.take(onMessage, onCrash);
    });
    this.ready.catch(() => undefined);
  }

  /** Terminate the worker, fail what it had, and take another at once: the pool's spare, loaded already. */
  private replace(message: string): void {
    this.worker?.terminate();
    this.worker = undefined;
    this.fail(message);
    this.start();
  }

  private stopTimers(): void {
    clearTimeout(this.timer);
    clearInterval(this.silenceCheck);
    this.silenceCheck = undefined;
  }

  /**
   * While a prediction is due: a ready worker that has made no progress for silenceMs is dead. Its shared
   * heartbeat is read from memory, so any check can judge; without one, a late check gives no verdict (the
   * worker's messages may be waiting behind this busy thread), which on a page drawing a few frames a second can
   * put the verdict off by seconds.
   */
  private checkSilence(): void {
    const now = performance.now();
    const late = now - this.lastCheckMs > SILENCE_CHECK_MS + CHECK_LATE_MS;
    this.lastCheckMs = now;
    const beatMs = this.worker?.lastBeatMs();
    if ((late && beatMs === undefined) || !this.isReady || !this.pending) return;
    const heardMs = Math.max(this.lastHeardMs, beatMs ?? -Infinity);
    const chunkMs = Math.max(this.lastChunkMs, this.worker?.lastChunkMs() ?? 0);
    if (now - heardMs > Math.max(this.silenceMs, SILENCE_CHUNKS * chunkMs))
      this.replace(`Sim β was silent for ${Math.round(now - heardMs)} ms; the worker was restarted`);
  }

  private fail(message: string): void {
    this.stopTimers();
    const p = this.pending;
    this.pending = undefined;
    p?.onError(message);
    this.onCrash(message);
  }

  request(req: PredictionRequest, cb: PredictionCallbacks): void {
    if (!this.worker) this.start();
    this.pending = { id: req.id, req: { id: req.id, realTimeS: req.realTimeS, horizonS: req.horizonS }, ...cb };
    this.stopTimers();
    this.timer = setTimeout(
      () => this.replace(`Sim β did not answer within ${PREDICTION_TIMEOUT_MS / 1000} s`),
      PREDICTION_TIMEOUT_MS,
    );
    this.lastHeardMs = this.lastCheckMs = performance.now();
    this.silenceCheck = setInterval(() => this.checkSilence(), SILENCE_CHECK_MS);
    this.worker!.post({ type: 'predict', req }, [req.state.buffer]);
  }

  dispose(): void {
    this.stopTimers();
    this.worker?.terminate();
    this.worker = undefined;
    this.pending = undefined;
  }
}

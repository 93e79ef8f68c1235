// Sim β workers as the predictors get them: each starts loading MuJoCo and its model at once, and keeps what it
// says until a predictor takes it, so one can be started ahead of need. The pool keeps one such spare loaded: a
// worker found dead is replaced by one that can predict at once, not one that must first load MuJoCo (0.5–1 s of
// wall time on a small machine, longer than the whole of issue 11's 1 s from a silent death to predictions back).
import {
  BEAT_AT_MS,
  BEAT_CHUNK_MS,
  HEARTBEAT_SLOTS,
  type FromWorker,
  type Heartbeat,
  type ToWorker,
} from './worker-protocol';

export type WorkerInit = Extract<ToWorker, { type: 'init' }>;

/** One Sim β Web Worker (src/workers/sim-beta.worker.ts), started on its model. */
export class SimBetaWorker {
  private readonly worker: Worker;
  /** Until taken: its messages, and the crash if it crashed. */
  private inbox: FromWorker[] = [];
  private crash: string | undefined;
  private handlers: { message(m: FromWorker): void; crash(message: string): void } | undefined;
  private readonly heartbeat: Heartbeat | undefined;

  /** spawn: starts the worker (workers/spawn.ts in the page). */
  constructor(init: WorkerInit, spawn: () => Worker) {
    const g = globalThis as { crossOriginIsolated?: boolean };
    this.heartbeat =
      typeof SharedArrayBuffer !== 'undefined' && g.crossOriginIsolated === true
        ? {
            lastBeatMs: new Int32Array(new SharedArrayBuffer(4 * HEARTBEAT_SLOTS)),
            pageOriginMs: performance.timeOrigin,
          }
        : undefined;
    this.worker = spawn();
    this.worker.onmessage = (ev: MessageEvent<FromWorker>) => {
      if (this.handlers) this.handlers.message(ev.data);
      else this.inbox.push(ev.data);
    };
    this.worker.onerror = (ev) => {
      ev.preventDefault();
      const message = `the Sim β worker crashed: ${ev.message || 'unknown error'}`;
      if (this.handlers) this.handlers.crash(message);
      else this.crash ??= message;
    };
    this.worker.postMessage({ ...init, heartbeat: this.heartbeat } satisfies ToWorker);
  }

  /**
   * When the worker last made progress (page performance.now() ms; 0 before its first chunk), read from the shared
   * heartbeat; undefined without one.
   */
  lastBeatMs(): number | undefined {
    return this.heartbeat && Atomics.load(this.heartbeat.lastBeatMs, BEAT_AT_MS);
  }

  /** How long the worker's last chunk took it, by its own clock, ms (0 before one); undefined without a heartbeat. */
  lastChunkMs(): number | undefined {
    return this.heartbeat && Atomics.load(this.heartbeat.lastBeatMs, BEAT_CHUNK_MS);
  }

  /** Hand its messages to a predictor, those that came while it waited first. */
  take(message: (m: FromWorker) => void, crash: (message: string) => void): void {
    this.handlers = { message, crash };
    for (const m of this.inbox) message(m);
    this.inbox = [];
    if (this.crash) crash(this.crash);
  }

  post(m: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(m, transfer);
  }

  terminate(): void {
    this.worker.terminate();
  }
}

/**
 * After a spare is taken, the next starts this much later, wall ms: loading MuJoCo takes a core for a while, which
 * the first predictions of the worker that took over need (on a 2-core machine, beside Sim α).
 */
export const SPARE_REFILL_DELAY_MS = 1000;

/** Where a pool's predictors get their workers: the spare if there is one (another is started behind it). */
export class SpareWorker {
  private spare: SimBetaWorker | undefined;
  private refill: ReturnType<typeof setTimeout> | undefined;
  private disposed = false;

  constructor(
    private readonly init: WorkerInit,
    private readonly spawn: () => Worker,
  ) {}

  /** Start the spare, if none is there. */
  fill(): void {
    if (!this.disposed) this.spare ??= new SimBetaWorker(this.init, this.spawn);
  }

  /** A worker for a predictor: the spare, loaded or loading (a new spare follows), else a new one. */
  take(): SimBetaWorker {
    const w = this.spare;
    this.spare = undefined;
    if (!w) return new SimBetaWorker(this.init, this.spawn);
    clearTimeout(this.refill);
    this.refill = setTimeout(() => this.fill(), SPARE_REFILL_DELAY_MS);
    return w;
  }

  dispose(): void {
    this.disposed = true;
    clearTimeout(this.refill);
    this.spare?.terminate();
    this.spare = undefined;
  }
}

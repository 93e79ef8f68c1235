// The Sim β worker's liveness on the page's side, with a stand-in Worker, a manual clock and manual timers: a
// silent worker is found by its shared heartbeat even when the page's checks come late, and is replaced by the
// pool's loaded spare, which takes the next prediction at once; a new spare follows.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { PredictionRequest } from './sim-beta';
import { SPARE_REFILL_DELAY_MS, SpareWorker, type WorkerInit } from './sim-beta-worker';
import { SILENCE_CHUNKS, WorkerPredictor, WORKER_SILENCE_MS } from './worker-predictor';
import { BEAT_AT_MS, BEAT_CHUNK_MS, type FromWorker, type Heartbeat, type ToWorker } from './worker-protocol';

/** A Web Worker that only records: what it was sent, whether it was terminated; the test speaks for it. */
class StandInWorker {
  static made: StandInWorker[] = [];
  onmessage: ((ev: { data: FromWorker }) => void) | null = null;
  onerror: ((ev: { message: string; preventDefault(): void }) => void) | null = null;
  readonly sent: ToWorker[] = [];
  terminated = false;

  constructor() {
    StandInWorker.made.push(this);
  }
  postMessage(m: ToWorker): void {
    this.sent.push(m);
  }
  terminate(): void {
    this.terminated = true;
  }
  say(m: FromWorker): void {
    this.onmessage?.({ data: m });
  }
  /** What a worker writes after each chunk of a rollout, at page time ms, a chunk that took it chunkMs. */
  beat(ms: number, chunkMs = 5): void {
    const init = this.sent.find((m) => m.type === 'init') as { heartbeat?: Heartbeat };
    Atomics.store(init.heartbeat!.lastBeatMs, BEAT_CHUNK_MS, chunkMs);
    Atomics.store(init.heartbeat!.lastBeatMs, BEAT_AT_MS, ms);
  }
  predictions(): number {
    return this.sent.filter((m) => m.type === 'predict').length;
  }
}

const INIT = { type: 'init', scene: {}, gains: {}, wasmUrl: 'mujoco.wasm' } as unknown as WorkerInit;
/** Only what the predictor reads of a request. */
const request = (id: number) =>
  ({ id, realTimeS: 0, horizonS: 0.5, state: new Float64Array(4) }) as unknown as PredictionRequest;

let nowMs = 0;
/** Page time passes in steps of the silence check's interval, the timers firing on time. */
const pass = (ms: number) => {
  for (let t = 0; t < ms; t += 10) {
    nowMs += 10;
    vi.advanceTimersByTime(10);
  }
};

beforeEach(() => {
  StandInWorker.made = [];
  nowMs = 1000;
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'setInterval', 'clearInterval'] });
  vi.spyOn(performance, 'now').mockImplementation(() => nowMs);
  vi.stubGlobal('crossOriginIsolated', true);
});

afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

/** A predictor whose first worker is ready, with the spare started (as the pool does once its workers are up). */
function predictorWithSpare() {
  const spare = new SpareWorker(INIT, () => new StandInWorker() as unknown as Worker);
  const errors: string[] = [];
  const predictor = new WorkerPredictor(
    () => spare.take(),
    () => undefined,
    WORKER_SILENCE_MS.realTime,
  );
  const [first] = StandInWorker.made;
  first.say({ type: 'ready' });
  spare.fill();
  const cb = { onResult: () => undefined, onError: (m: string) => errors.push(m) };
  return { predictor, first, errors, cb };
}

describe('a silent Sim β worker', () => {
  it('is replaced by the loaded spare, which takes the next prediction at once; a new spare follows', () => {
    const { predictor, first, errors, cb } = predictorWithSpare();
    const spare = StandInWorker.made[1];
    // The spare loads while it waits; what it says then reaches the predictor that takes it.
    spare.say({ type: 'ready' });
    predictor.request(request(1), cb);
    first.say({ type: 'progress', id: 1, chunkMs: 5 });
    pass(WORKER_SILENCE_MS.realTime);
    expect(errors).toEqual([]);
    pass(100);
    expect(errors).toEqual([`Sim β was silent for ${WORKER_SILENCE_MS.realTime + 50} ms; the worker was restarted`]);
    expect(first.terminated).toBe(true);
    predictor.request(request(2), cb);
    expect(spare.predictions()).toBe(1);
    // Ready already: silent from here on, it too is found.
    pass(WORKER_SILENCE_MS.realTime + 100);
    expect(errors).toHaveLength(2);
    // No third worker yet: the next spare starts SPARE_REFILL_DELAY_MS after one was taken (a new one was made at
    // once for the second replacement, the spare having gone).
    expect(StandInWorker.made).toHaveLength(3);
    pass(SPARE_REFILL_DELAY_MS);
    expect(StandInWorker.made).toHaveLength(4);
    predictor.dispose();
  });

  it('is judged by its heartbeat when the page’s check comes late: found at once if dead, kept if it progressed', () => {
    const { predictor, first, errors, cb } = predictorWithSpare();
    const busyMs = WORKER_SILENCE_MS.realTime + 150;
    predictor.request(request(1), cb);
    pass(100);
    first.beat(nowMs);
    // The page's thread is busy: the next check comes late. The worker progressed meanwhile (its messages wait
    // behind the page), so it is alive.
    nowMs += busyMs - 10;
    first.beat(nowMs);
    nowMs += 10;
    vi.advanceTimersByTime(50);
    expect(errors).toEqual([]);
    // Busy again, and this time the worker made no progress: the late check finds it.
    nowMs += busyMs;
    vi.advanceTimersByTime(50);
    expect(errors).toEqual([`Sim β was silent for ${busyMs + 10} ms; the worker was restarted`]);
    predictor.dispose();
  });

  it('is judged against its own pace: a worker whose chunks take long (starved of the CPU) is given longer', () => {
    const { predictor, first, errors, cb } = predictorWithSpare();
    const chunkMs = 100;
    predictor.request(request(1), cb);
    first.beat(nowMs, chunkMs);
    pass(SILENCE_CHUNKS * chunkMs - 20);
    expect(errors).toEqual([]);
    pass(100);
    expect(errors).toEqual([`Sim β was silent for ${SILENCE_CHUNKS * chunkMs + 50} ms; the worker was restarted`]);
    predictor.dispose();
  });

  it('without a heartbeat (not cross-origin isolated) a late check gives no verdict', () => {
    vi.stubGlobal('crossOriginIsolated', false);
    const { predictor, errors, cb } = predictorWithSpare();
    predictor.request(request(1), cb);
    nowMs += WORKER_SILENCE_MS.realTime + 150;
    vi.advanceTimersByTime(50);
    expect(errors).toEqual([]);
    pass(60);
    expect(errors).toHaveLength(1);
    predictor.dispose();
  });
});

// The Sim β Web Worker: its own MuJoCo and World of the same model. A rollout yields after each chunk of steps;
// the worker then lets queued messages in, so a newer request (which makes the older one stale) takes over at once.
import { fetchWithProgress, loadMujocoFromBytes } from '../physics/load-mujoco';
import { ensembleRollout, type PredictionRequest } from '../mind/sim-beta';
import { World } from '../world/world';
import { BEAT_AT_MS, BEAT_CHUNK_MS, type FromWorker, type Heartbeat, type ToWorker } from '../mind/worker-protocol';

let beta: World | undefined;
let latest: PredictionRequest | undefined;
let running = false;
let heartbeat: Heartbeat | undefined;

const post = (m: FromWorker) => (self as unknown as Worker).postMessage(m);

/** Alive and progressing at this pace, said both ways: in the shared heartbeat (when there is one) and as a message. */
function progress(id: number, chunkMs: number): void {
  if (heartbeat) {
    const at = Math.round(performance.timeOrigin + performance.now() - heartbeat.pageOriginMs);
    Atomics.store(heartbeat.lastBeatMs, BEAT_CHUNK_MS, Math.ceil(chunkMs));
    Atomics.store(heartbeat.lastBeatMs, BEAT_AT_MS, at);
  }
  post({ type: 'progress', id, chunkMs });
}

/** Yield to the event loop without setTimeout's clamping, so queued messages are handled. */
const channel = new MessageChannel();
const yieldToMessages = () =>
  new Promise<void>((resolve) => {
    channel.port1.onmessage = () => resolve();
    channel.port2.postMessage(null);
  });

async function run(): Promise<void> {
  if (running || !beta) return;
  running = true;
  try {
    while (latest) {
      const req = latest;
      latest = undefined;
      const t0 = performance.now();
      let chunkStartMs = t0;
      const chunks = ensembleRollout(beta, req);
      for (;;) {
        const next = chunks.next();
        if (next.done) {
          post({ type: 'result', result: next.value, wallMs: performance.now() - t0 });
          break;
        }
        for (const contact of next.value) post({ type: 'contact', id: req.id, contact });
        const nowMs = performance.now();
        progress(req.id, nowMs - chunkStartMs);
        await yieldToMessages();
        chunkStartMs = performance.now();
        if (latest) break;
      }
    }
  } catch (e) {
    post({ type: 'error', message: `Sim β failed: ${(e as Error).message}` });
  } finally {
    running = false;
  }
}

self.onmessage = async (ev: MessageEvent<ToWorker>) => {
  const m = ev.data;
  try {
    if (m.type === 'init') {
      heartbeat = m.heartbeat;
      beta?.dispose();
      beta = undefined;
      const mj = await loadMujocoFromBytes(await fetchWithProgress(m.wasmUrl));
      beta = new World(mj, m.scene, m.gains);
      post({ type: 'ready' });
      void run();
    } else {
      latest = m.req;
      void run();
    }
  } catch (e) {
    post({
      type: 'error',
      id: m.type === 'predict' ? m.req.id : undefined,
      message: `Sim β worker: ${(e as Error).message}`,
    });
  }
};

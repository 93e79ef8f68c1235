// The Sim β Web Worker: its own MuJoCo and World of the same model. A rollout yields after each chunk of steps;
// the worker then lets queued messages in, so a newer request (which makes the older one stale) takes over at once.
import { fetchWithProgress, loadMujocoFromBytes } from '../physics/load-mujoco';
import { ensembleRollout, type PredictionRequest } from '../mind/sim-beta';
import { World } from '../world/world';
import type { FromWorker, Heartbeat, ToWorker } from '../mind/worker-protocol';

let beta: World | undefined;
let latest: PredictionRequest | undefined;
let running = false;
let heartbeat: Heartbeat | undefined;

const post = (m: FromWorker) => (self as unknown as Worker).postMessage(m);

/** Alive and progressing, said both ways: in the shared heartbeat (when there is one) and as a message. */
function progress(id: number): void {
  if (heartbeat)
    Atomics.store(
      heartbeat.lastBeatMs,
      0,
      Math.round(performance.timeOrigin + performance.now() - heartbeat.pageOriginMs),
    );
  post({ type: 'progress', id });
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
      const chunks = ensembleRollout(beta, req);
      for (;;) {
        const next = chunks.next();
        if (next.done) {
          post({ type: 'result', result: next.value, wallMs: performance.now() - t0 });
          break;
        }
        for (const contact of next.value) post({ type: 'contact', id: req.id, contact });
        progress(req.id);
        await yieldToMessages();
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

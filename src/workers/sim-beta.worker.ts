// The Sim β Web Worker: its own MuJoCo instance of the same model. Predictions run in chunks, yielding
// between them so a newer request (which makes the older one stale) is seen and takes over at once.
import { fetchWithProgress, loadMujocoFromBytes } from '../physics/load-mujoco';
import { SimBeta, type PredictionRequest } from '../mind/sim-beta';
import type { FromWorker, ToWorker } from '../mind/worker-protocol';

const STEPS_PER_CHUNK = 25;

let beta: SimBeta | undefined;
let latest: PredictionRequest | undefined;
let running = false;

const post = (m: FromWorker) => (self as unknown as Worker).postMessage(m);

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
      const p = beta.begin(req);
      let stale = false;
      while (!p.done) {
        for (const contact of p.advance(STEPS_PER_CHUNK)) post({ type: 'contact', id: req.id, contact });
        await yieldToMessages();
        if (latest) {
          stale = true;
          break;
        }
      }
      if (!stale) post({ type: 'result', result: p.result(), wallMs: performance.now() - t0 });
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
      beta?.dispose();
      beta = undefined;
      const mj = await loadMujocoFromBytes(await fetchWithProgress(m.wasmUrl));
      beta = new SimBeta(mj, m.scene, m.gains);
      post({ type: 'ready' });
      void run();
    } else {
      latest = m.req;
      void run();
    }
  } catch (e) {
    post({ type: 'error', id: m.type === 'predict' ? m.req.id : undefined, message: `Sim β worker: ${(e as Error).message}` });
  }
};

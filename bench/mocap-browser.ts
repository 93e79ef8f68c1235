// The live half of `npm run bench -- mocap`: bench/mocap-bench.ts opens this page and hands it the takes' text
// (the data stays outside the served tree); each punch runs at real time with Sim β in the worker pool.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { SimAlpha } from '../src/game/sim-alpha';
import { fetchWithProgress, loadMujocoFromBytes } from '../src/physics/load-mujoco';
import { runMocapEpisode, takePunches, TARGET_PARTS, type MocapOutcome, type TakeText } from './mocap-episode';
import { benchWorkerPool } from './bench-pool';
import { eventLoopYielder } from './yield';

declare global {
  interface Window {
    mocapLive: (takes: TakeText[]) => Promise<MocapOutcome[]>;
  }
}

window.mocapLive = async (takes) => {
  const out = document.getElementById('out') as HTMLElement;
  const mj = await loadMujocoFromBytes(await fetchWithProgress(wasmUrl));
  const predictor = await benchWorkerPool();
  const w = new SimAlpha(mj, DEFAULT_SCENE);
  const punches = takePunches(takes, w);
  w.dispose();
  const yieldNow = eventLoopYielder();
  const outcomes: MocapOutcome[] = [];
  for (const tp of punches)
    for (const part of TARGET_PARTS)
      for (const reactive of [true, false]) {
        outcomes.push(
          await runMocapEpisode(mj, predictor, tp, { path: 'direct', clock: 'live', reactive, part, yieldNow }),
        );
        out.textContent = `${outcomes.length} of ${punches.length * TARGET_PARTS.length * 2}`;
      }
  predictor.dispose();
  return outcomes;
};
(document.getElementById('out') as HTMLElement).textContent = 'ready';

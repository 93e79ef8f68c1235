// The Chromium half of `npm run bench`: bench/run.ts opens this page and reads window.benchResult.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { fetchWithProgress, loadMujocoFromBytes } from '../src/physics/load-mujoco';
import { runAll, type StepFigures } from './step-bench';

declare global {
  interface Window {
    benchResult: Promise<StepFigures[]>;
  }
}

const steps = Number(new URLSearchParams(location.search).get('steps') ?? 5000);
window.benchResult = (async () => {
  const mj = await loadMujocoFromBytes(await fetchWithProgress(wasmUrl));
  const figures = runAll(mj, 'Chromium', steps);
  (document.getElementById('out') as HTMLElement).textContent = JSON.stringify(figures, null, 2);
  return figures;
})();

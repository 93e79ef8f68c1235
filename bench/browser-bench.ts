// The Chromium half of `npm run bench`: bench/run.ts opens this page and reads window.benchResult.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { fetchWithProgress, loadMujocoFromBytes } from '../src/physics/load-mujoco';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { DEFAULT_CONTROL_GAINS } from '../src/control/gains';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import { WorkerPredictor } from '../src/mind/worker-predictor';
import { benchLive, benchSimBeta, type BetaFigure, type LiveFigure } from './mind-bench';
import { runAll, type StepFigures } from './step-bench';

export interface BrowserBench {
  simAlpha: StepFigures[];
  simBeta: BetaFigure[];
  live: LiveFigure;
}

declare global {
  interface Window {
    benchResult: Promise<BrowserBench>;
  }
}

const steps = Number(new URLSearchParams(location.search).get('steps') ?? 5000);
window.benchResult = (async () => {
  const mj = await loadMujocoFromBytes(await fetchWithProgress(wasmUrl));
  const simAlpha = runAll(mj, 'Chromium', steps);
  const simBeta = benchSimBeta(mj, [1, 2, 4]);
  const predictor = new WorkerPredictor(
    { ...DEFAULT_SCENE, timestepS: DEFAULT_MIND_PARAMS.simBetaTimestepS },
    DEFAULT_CONTROL_GAINS,
    wasmUrl,
    (m) => console.error(m),
  );
  await predictor.whenReady();
  const live = await benchLive(mj, predictor, 4);
  predictor.dispose();
  const result = { simAlpha, simBeta, live };
  (document.getElementById('out') as HTMLElement).textContent = JSON.stringify(result, null, 2);
  return result;
})();

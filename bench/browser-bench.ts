// The Chromium half of `npm run bench`: bench/run.ts opens this page and reads window.benchResult.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { fetchWithProgress, loadMujocoFromBytes } from '../src/physics/load-mujoco';
import { benchLive, benchSimBeta, type BetaFigure, type LiveFigure } from './mind-bench';
import { runAll, type StepFigures } from './step-bench';
import { defaultLibrary, runLibraryEpisodeLive, type LibraryOutcome } from './landing-bench';
import type { WorkerPool } from '../src/mind/worker-pool';
import { benchWorkerPool } from './bench-pool';
import { eventLoopYielder } from './yield';
import type { Mujoco } from '../src/physics/load-mujoco';

export interface BrowserBench {
  simAlpha: StepFigures[];
  simBeta: BetaFigure[];
  live: LiveFigure;
  /** The punch library in real time (`variations` per cell), with and without reaction. */
  library: LibraryOutcome[];
}

declare global {
  interface Window {
    benchResult: Promise<BrowserBench>;
  }
}

const query = new URLSearchParams(location.search);
const steps = Number(query.get('steps') ?? 5000);
const libraryVariations = Number(query.get('libraryVariations') ?? 1);
/** Optional subsets of the live library: shapes and peak speeds, comma separated (e.g. hook,uppercut and 1,2). */
const libraryShapes = query.get('libraryShapes')?.split(',');
const librarySpeeds = query.get('librarySpeeds')?.split(',').map(Number);

/** Every punch of the library, live, with and without reaction. */
async function liveLibrary(mj: Mujoco, predictor: WorkerPool): Promise<LibraryOutcome[]> {
  const yieldNow = eventLoopYielder();
  const out: LibraryOutcome[] = [];
  const chosen = defaultLibrary(mj, libraryVariations).filter(
    (e) =>
      (!libraryShapes || libraryShapes.includes(e.shape)) && (!librarySpeeds || librarySpeeds.includes(e.peakSpeedMps)),
  );
  for (const entry of chosen) {
    for (const reactive of [true, false])
      out.push(await runLibraryEpisodeLive(mj, predictor, entry, reactive, yieldNow));
  }
  return out;
}
window.benchResult = (async () => {
  const mj = await loadMujocoFromBytes(await fetchWithProgress(wasmUrl));
  const simAlpha = runAll(mj, 'Chromium', steps);
  const simBeta = benchSimBeta(mj, [1, 2, 4]);
  const predictor = await benchWorkerPool();
  const live = await benchLive(mj, predictor, 4);
  const library = await liveLibrary(mj, predictor);
  predictor.dispose();
  const result = { simAlpha, simBeta, live, library };
  (document.getElementById('out') as HTMLElement).textContent = JSON.stringify(result, null, 2);
  return result;
})();

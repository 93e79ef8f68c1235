// The browser benches' Sim β worker pool: the default scene at the default Δt1, sized as the page sizes it, loaded.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { DEFAULT_CONTROL_GAINS } from '../src/control/gains';
import { poolSize, WorkerPool } from '../src/mind/worker-pool';
import { spawnSimBeta } from '../src/workers/spawn';
import { simBetaScene } from '../src/mind/sim-beta-scene';

export async function benchWorkerPool(): Promise<WorkerPool> {
  const predictor = new WorkerPool(
    simBetaScene(DEFAULT_SCENE),
    DEFAULT_CONTROL_GAINS,
    wasmUrl,
    spawnSimBeta,
    (m) => console.error(m),
    poolSize(navigator.hardwareConcurrency),
  );
  await predictor.whenReady();
  return predictor;
}

// The browser benches' Sim β worker pool: the default scene at the default Δt1, sized as the page sizes it, loaded.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { DEFAULT_CONTROL_GAINS } from '../src/control/gains';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import { poolSize, WorkerPool } from '../src/mind/worker-pool';
import { spawnSimBeta } from '../src/workers/spawn';

export async function benchWorkerPool(): Promise<WorkerPool> {
  const predictor = new WorkerPool(
    { ...DEFAULT_SCENE, timestepS: DEFAULT_MIND_PARAMS.simBetaTimestepS },
    DEFAULT_CONTROL_GAINS,
    wasmUrl,
    spawnSimBeta,
    (m) => console.error(m),
    poolSize(navigator.hardwareConcurrency),
  );
  await predictor.whenReady();
  return predictor;
}

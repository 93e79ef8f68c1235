// The MuJoCo engine for a page, with the loading screen's progress: the app and the study load it the same way.
import { fetchWithProgress, loadMujocoFromBytes, type Mujoco } from '../physics/load-mujoco';
import { loadingProgress } from './messages';

export async function loadEngineWithProgress(wasmUrl: string): Promise<Mujoco> {
  loadingProgress('Loading the MuJoCo physics engine…', 0);
  const bytes = await fetchWithProgress(wasmUrl, (loaded, total) =>
    loadingProgress(
      `Loading the MuJoCo physics engine… ${(loaded / 1e6).toFixed(1)}${total ? ` / ${(total / 1e6).toFixed(1)}` : ''} MB`,
      total ? loaded / total : undefined,
    ),
  );
  loadingProgress('Compiling the physics engine…');
  return loadMujocoFromBytes(bytes);
}

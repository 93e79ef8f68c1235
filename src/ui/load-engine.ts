// The MuJoCo engine for a page, with the loading screen's progress: the app and the study load it the same way.
import { fill } from '../i18n/catalog';
import { fetchWithProgress, loadMujocoFromBytes, type Mujoco } from '../physics/load-mujoco';
import { loadingProgress } from './messages';
import { PAGE_TEXT } from './page-text';

export async function loadEngineWithProgress(wasmUrl: string): Promise<Mujoco> {
  loadingProgress(PAGE_TEXT['loading.engine'], 0);
  const bytes = await fetchWithProgress(wasmUrl, (loaded, total) =>
    loadingProgress(
      fill(PAGE_TEXT['loading.engineMb'], {
        loaded: (loaded / 1e6).toFixed(1),
        total: total ? ` / ${(total / 1e6).toFixed(1)}` : '',
      }),
      total ? loaded / total : undefined,
    ),
  );
  loadingProgress(PAGE_TEXT['loading.compiling']);
  return loadMujocoFromBytes(bytes);
}

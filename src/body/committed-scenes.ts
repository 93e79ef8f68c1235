// The scenes committed under models/, by file name; a unit test proves each is what the generator produces.
import { DEFAULT_SCENE, type SceneOptions } from './mjcf';

export const COMMITTED_SCENES: Record<string, SceneOptions> = {
  'boxing-full.xml': DEFAULT_SCENE,
  'boxing-upper.xml': { ...DEFAULT_SCENE, upperBody: true },
};

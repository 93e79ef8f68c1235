// MuJoCo for Node (unit tests, benchmarks): the same module as the page, read from node_modules.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadMujocoFromBytes, type Mujoco } from './load-mujoco';

let cached: Promise<Mujoco> | undefined;

export function nodeMujoco(): Promise<Mujoco> {
  cached ??= loadMujocoFromBytes(readFileSync(createRequire(import.meta.url).resolve('@mujoco/mujoco/mujoco.wasm')));
  return cached;
}

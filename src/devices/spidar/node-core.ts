// The SPIDAR-H core for Node (unit tests, benchmarks): the same committed module the page fetches.
import { readFileSync } from 'node:fs';
import { compileSpidarCore } from './core';

/** public/wasm/spidar_core.wasm, read from disk. */
export const CORE_PATH = new URL('../../../public/wasm/spidar_core.wasm', import.meta.url);

let cached: Promise<WebAssembly.Module> | undefined;

export function nodeSpidarModule(): Promise<WebAssembly.Module> {
  cached ??= compileSpidarCore(readFileSync(CORE_PATH));
  return cached;
}

// Loads the MuJoCo WebAssembly module (single-threaded build), reporting download progress.
import loadMujoco, { type MainModule } from '@mujoco/mujoco';

export type Mujoco = MainModule;

export type Progress = (loadedBytes: number, totalBytes: number) => void;

/** Fetch a URL into memory, calling back as bytes arrive (totalBytes is 0 when the server does not say). */
export async function fetchWithProgress(url: string, onProgress?: Progress): Promise<Uint8Array> {
  const res = await fetch(url);
  if (!res.ok || !res.body) throw new Error(`could not fetch ${url}: HTTP ${res.status}`);
  const total = Number(res.headers.get('content-length') ?? 0);
  const reader = res.body.getReader();
  const chunks: Uint8Array[] = [];
  let loaded = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    loaded += value.length;
    onProgress?.(loaded, total);
  }
  const out = new Uint8Array(loaded);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/** Instantiate MuJoCo from the module's bytes (browser: fetched with progress; Node: read from disk). */
export async function loadMujocoFromBytes(wasmBinary: Uint8Array): Promise<Mujoco> {
  return loadMujoco({
    wasmBinary: wasmBinary.buffer.slice(wasmBinary.byteOffset, wasmBinary.byteOffset + wasmBinary.byteLength),
  });
}

// The page's Web Workers, started here, where their entry points live: the layers below (mind/, devices/) are
// handed these, so they never reach up to workers/. Each is written out as `new Worker(new URL(…))`, the form
// Vite's build recognises and bundles as a worker.

/** A Sim β worker (sim-beta.worker.ts). */
export const spawnSimBeta = (): Worker =>
  new Worker(new URL('./sim-beta.worker.ts', import.meta.url), { type: 'module' });
/** The SPIDAR-H haptic worker (spidar-host.worker.ts: host, serial I/O and FORCE in real time). */
export const spawnSpidarHost = (): Worker =>
  new Worker(new URL('./spidar-host.worker.ts', import.meta.url), { type: 'module' });
/** The emulated SPIDAR-H in real time (spidar-device.worker.ts). */
export const spawnSpidarDevice = (): Worker =>
  new Worker(new URL('./spidar-device.worker.ts', import.meta.url), { type: 'module' });

// The page's Web Workers, started here, where their entry points live: the layers below (mind/, devices/) are
// handed these, so they never reach up to workers/.
const moduleWorker = (url: URL) => (): Worker => new Worker(url, { type: 'module' });

/** A Sim β worker (sim-beta.worker.ts). */
export const spawnSimBeta = moduleWorker(new URL('./sim-beta.worker.ts', import.meta.url));
/** The SPIDAR-H haptic worker (spidar-host.worker.ts: host, serial I/O and FORCE in real time). */
export const spawnSpidarHost = moduleWorker(new URL('./spidar-host.worker.ts', import.meta.url));
/** The emulated SPIDAR-H in real time (spidar-device.worker.ts). */
export const spawnSpidarDevice = moduleWorker(new URL('./spidar-device.worker.ts', import.meta.url));

// The Chromium half of the SPIDAR-H core timings: bench/spidar-bench.ts opens this page and reads
// window.spidarMicro.
import { fetchSpidarCore, SpidarCore } from '../src/devices/spidar/core';
import { runMicro, type MicroFigures } from './spidar-micro';

declare global {
  interface Window {
    spidarMicro: Promise<MicroFigures>;
  }
}

window.spidarMicro = (async () => {
  const figures = runMicro(await SpidarCore.instantiate(await fetchSpidarCore()), 'Chromium');
  (document.getElementById('out') as HTMLElement).textContent = JSON.stringify(figures, null, 2);
  return figures;
})();

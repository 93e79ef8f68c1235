// URL parameters: clock=manual (only rvh.step advances time), seed=N (all randomness seeded), predict=off,
// device=emulated (an emulated SPIDAR-H behind a fake navigator.serial).
export interface UrlOptions {
  manualClock: boolean;
  seed: number;
  /** predict=off: the VH does not react (the paper's "no reaction" condition). */
  predict: boolean;
  /** Where "Connect SPIDAR-H" looks: the browser's Web Serial, or the emulated device. */
  device: 'serial' | 'emulated';
  errors: string[];
}

export function parseUrlOptions(search: string): UrlOptions {
  const q = new URLSearchParams(search);
  const errors: string[] = [];
  const clock = q.get('clock') ?? 'realtime';
  if (clock !== 'manual' && clock !== 'realtime')
    errors.push(`clock=${clock} is not "manual" or "realtime"; using realtime`);
  const seedText = q.get('seed');
  let seed = Date.now() >>> 0;
  if (seedText !== null) {
    if (/^\d+$/.test(seedText)) seed = Number(seedText) >>> 0;
    else errors.push(`seed=${seedText} is not a whole number; using ${seed}`);
  }
  const predict = q.get('predict') ?? 'on';
  if (predict !== 'on' && predict !== 'off') errors.push(`predict=${predict} is not "on" or "off"; using on`);
  const device = q.get('device') ?? 'serial';
  if (device !== 'serial' && device !== 'emulated')
    errors.push(`device=${device} is not "serial" or "emulated"; using serial`);
  return {
    manualClock: clock === 'manual',
    seed,
    predict: predict !== 'off',
    device: device === 'emulated' ? 'emulated' : 'serial',
    errors,
  };
}

// URL parameters: clock=manual (only rvh.step advances time), seed=N (all randomness seeded), predict=off.
export interface UrlOptions {
  manualClock: boolean;
  seed: number;
  /** predict=off: the VH does not react (the paper's "no reaction" condition). */
  predict: boolean;
  errors: string[];
}

export function parseUrlOptions(search: string): UrlOptions {
  const q = new URLSearchParams(search);
  const errors: string[] = [];
  const clock = q.get('clock') ?? 'realtime';
  if (clock !== 'manual' && clock !== 'realtime') errors.push(`clock=${clock} is not "manual" or "realtime"; using realtime`);
  const seedText = q.get('seed');
  let seed = Date.now() >>> 0;
  if (seedText !== null) {
    if (/^\d+$/.test(seedText)) seed = Number(seedText) >>> 0;
    else errors.push(`seed=${seedText} is not a whole number; using ${seed}`);
  }
  const predict = q.get('predict') ?? 'on';
  if (predict !== 'on' && predict !== 'off') errors.push(`predict=${predict} is not "on" or "off"; using on`);
  return { manualClock: clock === 'manual', seed, predict: predict !== 'off', errors };
}

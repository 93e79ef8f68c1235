// URL parameters: clock=manual (only rvh.step advances time), seed=N (all randomness seeded).
export interface UrlOptions {
  manualClock: boolean;
  seed: number;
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
  return { manualClock: clock === 'manual', seed, errors };
}

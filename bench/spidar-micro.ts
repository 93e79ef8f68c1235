// Timings of the SPIDAR-H core through its WebAssembly ABI, the same cases as the native
// wasm/bench/spidar_bench.c: tension QP, position solve, frame encode and stream decode of STATE-sized
// frames, and an armed device tick. Runs in Node (bench/spidar-bench.ts) and in Chromium (spidar-browser.ts).
import { encodeMessage } from '../src/devices/spidar/codec';
import type { SpidarCore } from '../src/devices/spidar/core';
import { MSG, PAYLOAD_BYTES } from '../src/devices/spidar/protocol';

export interface MicroFigures {
  runtime: string;
  tensionUsPerSolve: number;
  positionUsPerSolve: number;
  encodeMBps: number;
  decodeMBps: number;
  deviceUsPerTick: number;
}

/** The default geometry's right-hand anchors (§4.1). */
const ANCHORS: [number, number, number][] = [
  [1, 1, 1],
  [1, -1, -1],
  [-1, 1, -1],
  [-1, -1, 1],
];
const CASES = 1024;
const SOLVES = 100_000;
const TICKS = 100_000;

/** The C bench's generator (an LCG), so both time the same cases. */
function lcg(seed: number) {
  let s = seed >>> 0;
  return (lo: number, hi: number) => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return lo + ((hi - lo) * (s >>> 8)) / 16777216;
  };
}

export function runMicro(core: SpidarCore, runtime: string): MicroFigures {
  const rand = lcg(12345);
  const pos: [number, number, number][] = [];
  const force: [number, number, number][] = [];
  for (let i = 0; i < CASES; i++) {
    pos.push([rand(-0.5, 0.5), rand(-0.5, 0.5), rand(-0.5, 0.5)]);
    force.push([rand(-10, 10), rand(-10, 10), rand(-10, 10)]);
  }
  const lengths = pos.map((p) => ANCHORS.map((a) => Math.hypot(p[0] - a[0], p[1] - a[1], p[2] - a[2])));
  let sink = 0;

  let t = [0.5, 0.5, 0.5, 0.5];
  let t0 = performance.now();
  for (let n = 0; n < SOLVES; n++) {
    t = core.solveTension(ANCHORS, pos[n % CASES], force[n % CASES], t, 0.5, 20).tensionsN;
    sink += t[0];
  }
  const tensionUsPerSolve = ((performance.now() - t0) * 1000) / SOLVES;

  t0 = performance.now();
  for (let n = 0; n < SOLVES; n++) sink += core.solvePosition(ANCHORS, lengths[n % CASES], 0.03).pos[0];
  const positionUsPerSolve = ((performance.now() - t0) * 1000) / SOLVES;

  const payload = Uint8Array.from({ length: PAYLOAD_BYTES.STATE }, (_, i) => ((i * 37) % 7 ? i : 0));
  const frames: Uint8Array[] = [];
  let wire = 0;
  t0 = performance.now();
  for (let n = 0; n < 20_000; n++) {
    const f = core.encode(MSG.STATE, n, payload);
    wire += f.length;
    if (frames.length < 4000) frames.push(f);
  }
  const encodeMBps = wire / 1e6 / ((performance.now() - t0) / 1000);
  const stream = Uint8Array.from(frames.flatMap((f) => [...f]));
  core.resetHost();
  t0 = performance.now();
  let decoded = 0;
  for (let r = 0; r < 5; r++) decoded += core.feed(stream).length;
  const decodeMBps = (5 * stream.length) / 1e6 / ((performance.now() - t0) / 1000);
  sink += decoded;

  core.initDevice(1);
  core.resetHost();
  let seq = 0;
  const setup = [
    encodeMessage(core, 'HELLO', seq++, { version: 1 }),
    encodeMessage(core, 'CONFIG', seq++, { t_min: 0.5, t_max: 20, watchdog_ms: 100, stream_hz: 500 }),
    encodeMessage(core, 'ARM', seq++, {}),
  ];
  let now = 0;
  for (const f of setup) core.stepDevice((now += 1000), f);
  // As the C bench: a FORCE every other tick (framed beforehand), both QPs every tick, STATE at 500 Hz.
  const forceFrames = force.map((f, i) => encodeMessage(core, 'FORCE', seq + i, { force: [f, [0, 0, 2]] }));
  const none = new Uint8Array(0);
  t0 = performance.now();
  for (let n = 0; n < TICKS; n++) sink += core.stepDevice((now += 1000), n % 2 ? forceFrames[n % CASES] : none).length;
  const deviceUsPerTick = ((performance.now() - t0) * 1000) / TICKS;
  if (!Number.isFinite(sink)) throw new Error('benchmark checksum is not finite');
  return { runtime, tensionUsPerSolve, positionUsPerSolve, encodeMBps, decodeMBps, deviceUsPerTick };
}

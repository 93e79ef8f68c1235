// SPIDAR-H benchmark (`npx tsx bench/spidar-bench.ts`; bench/run.ts calls runSpidarBench): the C core's
// tension QP, position solve and codec throughput through its WebAssembly ABI in Node and Chromium and,
// if built (bash .ci/test-c.sh), natively; then, with the emulated device in headless Chromium, the latency
// from a grip move to the avatar's hand target and from a contact to a FORCE frame at the device, in real
// time (wall ms) and in lockstep under the manual clock (simulated ms). Prints tables and writes
// bench/results/spidar.json. Never run in CI (timings depend on the machine).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { Page } from '@playwright/test';
import { withChromium } from './chromium';
import type { RvhApi } from '../src/app/automation';
import { SpidarCore } from '../src/devices/spidar/core';
import { nodeSpidarModule } from '../src/devices/spidar/node-core';
import { runMicro, type MicroFigures } from './spidar-micro';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const NATIVE_BENCH = join(ROOT, 'build/native/spidar_bench');
const TRIALS = Number(process.env.RVH_SPIDAR_TRIALS ?? 30);
/** Lockstep latencies are whole simulated milliseconds that vary only with the schedules' phase: fewer trials do. */
const LOCKSTEP_TRIALS = 6;
const BENCH_PORT = 5191;

export interface Spread {
  n: number;
  medianMs: number;
  p95Ms: number;
  maxMs: number;
}

export interface SpidarBenchResult {
  date: string;
  micro: MicroFigures[];
  latency: Record<string, Spread>;
}

function spread(xs: number[]): Spread {
  const s = [...xs].sort((a, b) => a - b);
  const at = (q: number) => s[Math.min(s.length - 1, Math.floor(q * s.length))];
  return { n: s.length, medianMs: at(0.5), p95Ms: at(0.95), maxMs: s[s.length - 1] };
}

/** wasm/bench/spidar_bench.c's figures, if it has been built. */
function native(): MicroFigures | undefined {
  if (!existsSync(NATIVE_BENCH)) return undefined;
  const out = execFileSync(NATIVE_BENCH, { encoding: 'utf8' });
  const pick = (re: RegExp) => Number(re.exec(out)?.[1] ?? NaN);
  return {
    runtime: 'native C (build/native)',
    tensionUsPerSolve: pick(/tension QP:.*: ([\d.]+) us\/solve/),
    positionUsPerSolve: pick(/position solve:.*: ([\d.]+) us\/solve/),
    encodeMBps: pick(/frame encode:\s+([\d.]+) MB\/s/),
    decodeMBps: pick(/stream decode:\s+([\d.]+) MB\/s/),
    deviceUsPerTick: pick(/device tick:.*: ([\d.]+) us\/tick/),
  };
}

/** Press Connect and wait (wall clock, real time; stepping under the manual clock) until armed. */
async function connect(page: Page, manual: boolean): Promise<void> {
  await page.click('#spidar-connect');
  for (let i = 0; i < 200; i++) {
    if (manual) await page.evaluate(() => window.rvh.step(5));
    else await page.waitForTimeout(20);
    if ((await page.evaluate(() => window.rvh.spidar.status().link)) === 'armed') return;
  }
  throw new Error('the emulated SPIDAR-H did not arm');
}

/** Real time: wall ms from moving the emulated grip until its STATE arrives, and until Sim α uses it. */
// (The page functions define no named helpers: tsx would wrap them in a __name() the page does not have.)
function gripLatencyRealtime(page: Page, trials: number) {
  return page.evaluate(async (n) => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const home = emu.home('right');
    const out: { toState: number; toTarget: number }[] = [];
    for (let i = 0; i < n; i++) {
      await new Promise((r) => setTimeout(r, 20 + ((i * 7) % 13)));
      const p: [number, number, number] = [home[0] + (i % 2 ? 0.05 : -0.05), home[1], home[2]];
      const t0 = performance.now();
      emu.moveGrip('right', p);
      while (performance.now() - t0 < 5000) {
        const h = rvh.spidar.status().hands!.right;
        if (h.posDevice && Math.abs(h.posDevice[0] - p[0]) < 1e-4 && h.firstUseWallMs !== undefined) {
          out.push({ toState: h.receivedWallMs! - t0, toTarget: h.firstUseWallMs - t0 });
          break;
        }
        await new Promise((r) => setTimeout(r, 1));
      }
    }
    return out;
  }, trials);
}

/** Real time: the page's frame interval, which bounds every real-time latency on the main thread. */
function frameInterval(page: Page) {
  return page.evaluate(async () => {
    const stamps: number[] = [];
    const t0 = performance.now();
    while (performance.now() - t0 < 2000) stamps.push(await new Promise<number>((r) => requestAnimationFrame(r)));
    return stamps.slice(1).map((t, i) => t - stamps[i]);
  });
}

/** Real time: wall ms from the first Sim α step with a hand contact until the device receives a FORCE carrying it. */
function contactLatencyRealtime(page: Page, trials: number) {
  return page.evaluate(async (n) => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      rvh.reset();
      await new Promise((r) => setTimeout(r, 300 + ((i * 37) % 50)));
      const before = rvh.spidar.status().contactOnsetWallMs;
      const seen = emu.forces().length;
      rvh.punch({ hand: 'right', target: rvh.state().vh.head.pos, duration: 0.2 });
      const t0 = performance.now();
      while (performance.now() - t0 < 5000) {
        await new Promise((r) => setTimeout(r, 5));
        const onset = rvh.spidar.status().contactOnsetWallMs;
        if (onset === undefined || onset === before) continue;
        const f = emu
          .forces()
          .slice(seen)
          .find((x) => x.wallMs >= onset && Math.hypot(...x.right) > 0);
        if (f) {
          out.push(f.wallMs - onset);
          break;
        }
      }
    }
    return out;
  }, trials);
}

/** Lockstep (manual clock): simulated ms from a grip move until the hand target moves. */
function gripLatencyLockstep(page: Page, trials: number) {
  return page.evaluate(async (n) => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const home = emu.home('right');
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      await rvh.step(3 + (i % 5));
      const before = rvh.spidar.status().targets!.right![1];
      emu.moveGrip('right', [home[0] + (i % 2 ? 0.05 : -0.05), home[1], home[2]]);
      for (let ms = 1; ms < 100; ms++) {
        await rvh.step(1);
        if (Math.abs(rvh.spidar.status().targets!.right![1] - before) > 0.01) {
          out.push(ms);
          break;
        }
      }
    }
    return out;
  }, trials);
}

/** Lockstep: simulated ms from the step in which the fist first touches the VH until the device handles a FORCE with it. */
function contactLatencyLockstep(page: Page, trials: number) {
  return page.evaluate(async (n) => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      // Both humans back in guard, then a few steps at a varying phase of the STATE and FORCE schedules.
      rvh.reset();
      await rvh.step(50 + (i % 3));
      const startDeviceMs = emu.deviceTimeMs;
      const seen = emu.forces().length;
      rvh.punch({ hand: 'right', target: rvh.state().vh.head.pos, duration: 0.2 });
      let contactMs: number | undefined;
      for (let ms = 1; ms < 400; ms++) {
        const pairs = await rvh.step(1);
        if (contactMs === undefined && pairs.some((p) => p.avatar === 'right_hand')) contactMs = ms;
        if (contactMs === undefined) continue;
        const f = emu
          .forces()
          .slice(seen)
          .find((x) => Math.hypot(...x.right) > 0);
        if (f) {
          out.push(f.deviceUs / 1000 - startDeviceMs - contactMs);
          break;
        }
      }
    }
    return out;
  }, trials);
}

/** Progress on stderr, so the tables on stdout stay clean. */
const progress = (what: string) => process.stderr.write(`spidar-bench: ${what}\n`);

async function inChromium(trials: number): Promise<{ micro: MicroFigures; latency: Record<string, Spread> }> {
  return withChromium(BENCH_PORT, async (browser, url) => {
    const page = await browser.newPage();
    await page.goto(`${url}bench/spidar-bench.html`);
    progress('core timings in Chromium');
    const micro = await page.evaluate(() => window.spidarMicro);
    const latency: Record<string, Spread> = {};

    await page.goto(`${url}?device=emulated&seed=1&predict=off`);
    await page.evaluate(() => window.rvh.ready);
    await connect(page, false);
    latency['frame interval (real time, wall ms)'] = spread(await frameInterval(page));
    progress('grip moves in real time');
    const grip = await gripLatencyRealtime(page, trials);
    latency['grip move → STATE at the page (real time, wall ms)'] = spread(grip.map((g) => g.toState));
    latency['grip move → avatar hand target (real time, wall ms)'] = spread(grip.map((g) => g.toTarget));
    progress('punches in real time');
    latency['contact → FORCE at the device (real time, wall ms)'] = spread(
      await contactLatencyRealtime(page, Math.ceil(trials / 2)),
    );

    await page.goto(`${url}?device=emulated&seed=1&predict=off&clock=manual`);
    await page.evaluate(() => window.rvh.ready);
    await connect(page, true);
    progress('grip moves in lockstep');
    latency['grip move → avatar hand target (lockstep, simulated ms)'] = spread(
      await gripLatencyLockstep(page, Math.min(trials, LOCKSTEP_TRIALS)),
    );
    progress('punches in lockstep');
    latency['contact → FORCE at the device (lockstep, simulated ms)'] = spread(
      await contactLatencyLockstep(page, Math.min(trials, LOCKSTEP_TRIALS)),
    );
    return { micro, latency };
  });
}

function table(head: string[], rows: string[][]): string {
  const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (cells: string[]) => cells.map((c, i) => (i ? c.padStart(widths[i]) : c.padEnd(widths[i]))).join('  ');
  return [line(head), line(widths.map((w) => '-'.repeat(w))), ...rows.map(line)].join('\n');
}

export async function runSpidarBench(trials = TRIALS): Promise<SpidarBenchResult> {
  const micro = [
    runMicro(await SpidarCore.instantiate(await nodeSpidarModule()), `Node ${process.versions.node} (WASM)`),
  ];
  const browser = await inChromium(trials);
  micro.push({ ...browser.micro, runtime: 'Chromium (WASM)' });
  const nat = native();
  if (nat) micro.push(nat);
  const figures: [string, keyof MicroFigures, number][] = [
    ['tension QP, µs per solve', 'tensionUsPerSolve', 2],
    ['position solve, µs per solve', 'positionUsPerSolve', 2],
    ['frame encode (STATE frames), MB/s', 'encodeMBps', 1],
    ['stream decode (STATE frames), MB/s', 'decodeMBps', 1],
    ['armed device tick, µs', 'deviceUsPerTick', 2],
  ];
  console.log('SPIDAR-H core (WASM timings go through the ABI from JavaScript)\n');
  console.log(
    table(
      ['', ...micro.map((m) => m.runtime)],
      figures.map(([label, key, digits]) => [label, ...micro.map((m) => (m[key] as number).toFixed(digits))]),
    ),
  );
  if (!nat) console.log('\n(native figures: build them first with bash .ci/test-c.sh)');
  console.log(
    `\nEmulated SPIDAR-H in headless Chromium (real time: ${trials} grip moves, ${Math.ceil(trials / 2)} punches; lockstep: ${Math.min(trials, LOCKSTEP_TRIALS)} of each)\n`,
  );
  console.log(
    table(
      ['latency', 'n', 'median', 'p95', 'max'],
      Object.entries(browser.latency).map(([k, s]) => [
        k,
        String(s.n),
        s.medianMs.toFixed(1),
        s.p95Ms.toFixed(1),
        s.maxMs.toFixed(1),
      ]),
    ),
  );
  const result: SpidarBenchResult = { date: new Date().toISOString(), micro, latency: browser.latency };
  const dir = join(ROOT, 'bench/results');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'spidar.json'), JSON.stringify(result, null, 2));
  console.log('\nwrote bench/results/spidar.json');
  return result;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) await runSpidarBench();

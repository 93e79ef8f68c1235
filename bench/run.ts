// `npm run bench`: Sim α step time in Node, in headless Chromium and in native MuJoCo of the same version,
// printed as a table and written to bench/results/. Never run in CI (timings depend on the machine).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { generateSceneMjcf } from '../src/body/mjcf';
import { nodeMujoco } from '../src/physics/node-mujoco';
import { runAll, SCENES, type StepFigures } from './step-bench';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const STEPS = Number(process.env.RVH_BENCH_STEPS ?? 5000);
const CHROMIUM = [process.env.RVH_CHROMIUM, '/usr/bin/chromium'].find((p) => p && existsSync(p));

async function inChromium(): Promise<StepFigures[]> {
  const server = await createServer({ root: ROOT, logLevel: 'error', server: { port: 5190, strictPort: false } });
  await server.listen();
  const url = server.resolvedUrls?.local[0] ?? 'http://localhost:5190/';
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const page = await browser.newPage();
    await page.goto(`${url}bench/bench.html?steps=${STEPS}`);
    return await page.evaluate(() => window.benchResult, undefined);
  } finally {
    await browser.close();
    await server.close();
  }
}

function mujocoVersion(): string {
  return JSON.parse(readFileSync(join(ROOT, 'node_modules/@mujoco/mujoco/package.json'), 'utf8')).version;
}

/** Native MuJoCo from PyPI in a local virtual environment, installed on first use. */
function native(): StepFigures[] {
  const venv = join(ROOT, 'bench/.venv');
  const py = join(venv, 'bin/python');
  const version = mujocoVersion();
  if (!existsSync(py)) execFileSync('python3', ['-m', 'venv', venv], { stdio: 'inherit' });
  execFileSync(py, ['-m', 'pip', 'install', '-q', `mujoco==${version}`], { stdio: 'inherit' });
  return Object.entries(SCENES).map(([scene, opts]) => {
    const file = join(tmpdir(), `rvh-bench-${scene}.xml`);
    writeFileSync(file, generateSceneMjcf(opts));
    const out = JSON.parse(execFileSync(py, [join(ROOT, 'bench/native_step.py'), file, String(STEPS)], { encoding: 'utf8' }));
    return { case: `mj_step only, ${scene} body`, runtime: `native ${out.mujoco}`, steps: STEPS, meanUs: out.meanUs, medianUs: out.medianUs, p99Us: out.p99Us };
  });
}

function table(rows: StepFigures[]): string {
  const head = ['case', 'runtime', 'steps', 'mean µs', 'median µs', 'p99 µs'];
  const body = rows.map((r) => [r.case, r.runtime, String(r.steps), r.meanUs.toFixed(1), r.medianUs.toFixed(1), r.p99Us.toFixed(1)]);
  const widths = head.map((h, i) => Math.max(h.length, ...body.map((b) => b[i].length)));
  const line = (cells: string[]) => cells.map((c, i) => c.padEnd(widths[i])).join('  ');
  return [line(head), line(widths.map((w) => '-'.repeat(w))), ...body.map(line)].join('\n');
}

async function main(): Promise<void> {
  console.log(`Sim α benchmark: ${STEPS} timed steps per case (RVH_BENCH_STEPS to change)\n`);
  const rows: StepFigures[] = [];
  rows.push(...runAll(await nodeMujoco(), `Node ${process.versions.node}`, STEPS));
  rows.push(...(await inChromium()));
  rows.push(...native());
  console.log(table(rows));
  const ratios = Object.keys(SCENES).map((scene) => {
    const pick = (rt: string) => rows.find((r) => r.case === `mj_step only, ${scene} body` && r.runtime.startsWith(rt));
    const nat = pick('native');
    return { scene, nodeOverNative: (pick('Node')?.medianUs ?? NaN) / (nat?.medianUs ?? NaN), chromiumOverNative: (pick('Chromium')?.medianUs ?? NaN) / (nat?.medianUs ?? NaN) };
  });
  console.log('\nWASM / native (median mj_step):');
  for (const r of ratios) console.log(`  ${r.scene} body: Node ${r.nodeOverNative.toFixed(2)}×, Chromium ${r.chromiumOverNative.toFixed(2)}×`);
  const full = rows.find((r) => r.case === 'Sim α step, full body' && r.runtime === 'Chromium');
  console.log(`\nTarget: full-body Sim α step ≤ 200 µs median in Chromium: ${full?.medianUs.toFixed(1)} µs (paper: 1,340 µs for two upper bodies on a Pentium 4)`);
  const dir = join(ROOT, 'bench/results');
  mkdirSync(dir, { recursive: true });
  const result = { date: new Date().toISOString(), steps: STEPS, rows, ratios };
  writeFileSync(join(dir, 'sim-alpha.json'), JSON.stringify(result, null, 2));
  console.log(`\nwrote bench/results/sim-alpha.json`);
}

await main();

// `npm run bench`: Sim α step time in Node, in headless Chromium and in native MuJoCo of the same version, the
// predictive action model, legibility, drawing, the SPIDAR-H, issue 11's soak, haptic rate, chaos run and Sim β
// worker liveness, and issue 12's torque control vs the pelvis hold, printed as tables and written to bench/results/.
// `npm run bench -- soak` (any names of BENCHES) runs only those. Never run
// in CI (timings depend on the machine).
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { generateSceneMjcf, VH_CONTROLS, type VhControl } from '../src/body/mjcf';
import { nodeMujoco } from '../src/physics/node-mujoco';
import { benchSimAlpha, runAll, SCENES, type StepFigures } from './step-bench';
import type { BrowserBench } from './browser-bench';
import { benchExtrapolation, benchLanding, benchLive, benchSimBeta } from './mind-bench';
import { LocalPredictor } from '../src/mind/predictor';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import type { Mujoco } from '../src/physics/load-mujoco';
import { runSpidarBench } from './spidar-bench';
import { benchShapedExtrapolation, formatExtrapolationTables } from './extrapolation-bench';
import { landingTables, type LibraryOutcome } from './landing-bench';
import { mouseClickPunches } from './mouse-bench';
import { benchLegibility, legibilityTables } from './legibility-bench';
import { benchRender } from './render-bench';
import { withChromium } from './chromium';
import { benchSoak, SOAK_METRICS } from './soak-bench';
import { benchHaptic, TARGET_FORCE_HZ, TARGET_MAX_FPS, type PerSecond, type Spread } from './haptic-bench';
import { benchChaos } from './chaos-bench';
import { benchHarness } from './harness-bench';
import { benchVisitor, formatVisitor } from './visitor-bench';
import { PRESET_IDS, type PresetId } from '../src/settings/presets';
import { benchModelledVisitor, type ModelledVisitorRun } from './visitor-model-bench';
import {
  benchLiveness,
  PUNCH_STEPS,
  TARGET_BACK_MS,
  TARGET_STEP_MS,
  type Spread as LivenessSpread,
} from './liveness-bench';
import { benchLibraryLanding } from './landing-shard';
import { benchMocap } from './mocap-bench';
import { TARGET_PARTS, type MocapOutcome } from './mocap-episode';
import { largestRecovered, PUSH_DIRECTIONS, sceneOf } from './torque-bench';
import { attackTrials, type AttackOutcome } from '../src/study/attack-trial';
import { ATTACKS, attackKey } from '../src/study/regions';
import { simBetaScene } from '../src/mind/sim-beta-scene';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const STEPS = Number(process.env.RVH_BENCH_STEPS ?? 5000);

async function inChromium(): Promise<BrowserBench> {
  return withChromium(5190, async (browser, url) => {
    const page = await browser.newPage();
    await page.goto(`${url}bench/bench.html?steps=${STEPS}`);
    return await page.evaluate(() => window.benchResult, undefined);
  });
}

/** The fields of bench/native_step.py's JSON line that this file reads. */
interface NativeStepResult {
  mujoco: string;
  meanUs: number;
  medianUs: number;
  p99Us: number;
}

function mujocoVersion(): string {
  const pkg = JSON.parse(readFileSync(join(ROOT, 'node_modules/@mujoco/mujoco/package.json'), 'utf8')) as {
    version: string;
  };
  return pkg.version;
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
    const out = JSON.parse(
      execFileSync(py, [join(ROOT, 'bench/native_step.py'), file, String(STEPS)], { encoding: 'utf8' }),
    ) as NativeStepResult;
    return {
      case: `mj_step only, ${scene} body`,
      runtime: `native ${out.mujoco}`,
      steps: STEPS,
      meanUs: out.meanUs,
      medianUs: out.medianUs,
      p99Us: out.p99Us,
    };
  });
}

function stepTable(rows: StepFigures[]): string {
  return table(
    ['case', 'runtime', 'steps', 'mean µs', 'median µs', 'p99 µs'],
    rows.map((r) => [
      r.case,
      r.runtime,
      String(r.steps),
      r.meanUs.toFixed(1),
      r.medianUs.toFixed(1),
      r.p99Us.toFixed(1),
    ]),
  );
}

/** The native C core and its bench executable (build/native/spidar_bench), for the native SPIDAR-H figures. */
function buildNativeCore(): void {
  execFileSync('cmake', ['-S', join(ROOT, 'wasm'), '-B', join(ROOT, 'build/native'), '-DCMAKE_BUILD_TYPE=Release'], {
    stdio: 'ignore',
  });
  execFileSync('cmake', ['--build', join(ROOT, 'build/native'), '-j2', '--target', 'spidar_bench'], {
    stdio: 'ignore',
  });
}

function table(head: string[], body: string[][]): string {
  const widths = head.map((h, i) => Math.max(h.length, ...body.map((b) => b[i].length)));
  const line = (cells: string[]) => cells.map((c, i) => c.padEnd(widths[i])).join('  ');
  return [line(head), line(widths.map((w) => '-'.repeat(w))), ...body.map(line)].join('\n');
}

const RESULTS = join(ROOT, 'bench/results');

function writeResult(file: string, figures: object): void {
  mkdirSync(RESULTS, { recursive: true });
  writeFileSync(join(RESULTS, file), JSON.stringify({ date: new Date().toISOString(), ...figures }, null, 2));
  console.log(`\nwrote bench/results/${file}`);
}

/** Sim α step times (Node, Chromium, native) and the predictive action model, which shares the Chromium run. */
async function stepBench(): Promise<void> {
  console.log(`Sim α benchmark: ${STEPS} timed steps per case (RVH_BENCH_STEPS to change)\n`);
  const rows: StepFigures[] = [];
  const mj = await nodeMujoco();
  rows.push(...runAll(mj, `Node ${process.versions.node}`, STEPS));
  const browser = await inChromium();
  rows.push(...browser.simAlpha);
  rows.push(...native());
  console.log(stepTable(rows));
  const ratios = Object.keys(SCENES).map((scene) => {
    const pick = (rt: string) => rows.find((r) => r.case === `mj_step only, ${scene} body` && r.runtime.startsWith(rt));
    const nat = pick('native');
    return {
      scene,
      nodeOverNative: (pick('Node')?.medianUs ?? NaN) / (nat?.medianUs ?? NaN),
      chromiumOverNative: (pick('Chromium')?.medianUs ?? NaN) / (nat?.medianUs ?? NaN),
    };
  });
  console.log('\nWASM / native (median mj_step):');
  for (const r of ratios)
    console.log(
      `  ${r.scene} body: Node ${r.nodeOverNative.toFixed(2)}×, Chromium ${r.chromiumOverNative.toFixed(2)}×`,
    );
  const full = rows.find((r) => r.case === 'Sim α step, full body' && r.runtime === 'Chromium');
  console.log(
    `\nTarget: full-body Sim α step ≤ 200 µs median in Chromium: ${full?.medianUs.toFixed(1)} µs (paper: 1,340 µs for two upper bodies on a Pentium 4)`,
  );
  writeResult('sim-alpha.json', { steps: STEPS, rows, ratios });
  writeResult('mind.json', await mindFigures(mj, browser));
}

async function legibilityBench(): Promise<void> {
  const legibilityVariations = Number(process.env.RVH_BENCH_LEGIBILITY_VARIATIONS ?? 10);
  console.log(
    `\n== Legibility (paper 4.3): the automated observer, 8 attacks × ${legibilityVariations} variations, leave-one-out ==`,
  );
  const legibility = benchLegibility(await nodeMujoco(), legibilityVariations);
  console.log(legibilityTables(legibility));
  writeResult('legibility.json', legibility);
}

async function renderBench(): Promise<void> {
  console.log('\n== Drawing against Sim α: headless Chromium (SwiftShader), real time ==');
  const render = await benchRender();
  console.log(
    table(
      ['viewport', 'adaptive quality', 'real-time factor', 'fps'],
      render.map((r) => [
        `${r.width}×${r.height}`,
        r.adaptive ? 'on' : 'off',
        r.realTimeFactor.toFixed(2),
        r.fps.toFixed(1),
      ]),
    ),
  );
  writeResult('render.json', { render });
}

async function spidarBench(): Promise<void> {
  console.log('\n== SPIDAR-H ==\n');
  buildNativeCore();
  await runSpidarBench();
}

const fixed = (x: number, digits: number) => (Number.isFinite(x) ? x.toFixed(digits) : '—');

async function soakBench(): Promise<void> {
  console.log('\n== Soak (issue 11): punches every 1.5 s; heap after GC, WASM memory, DOM, listeners, errors ==');
  const soak = await benchSoak();
  for (const run of soak.runs) {
    const unit = run.clock === 'realtime' ? 'wall min' : 'simulated min';
    console.log(
      `\n${run.clock === 'realtime' ? 'Real time' : 'Manual clock'}: ${fixed(run.minutes, 1)} ${unit}, ${run.punches} punches (${run.punchesRefused} refused), ${fixed(run.wallMinutes, 1)} wall min, ${run.samples.length} samples`,
    );
    console.log(
      table(
        ['figure', 'start', 'end', `slope per ${unit}`],
        SOAK_METRICS.map((m) => [
          m,
          fixed(run.trends[m].start, 2),
          fixed(run.trends[m].end, 2),
          fixed(run.trends[m].slopePerMin, 4),
        ]),
      ),
    );
    for (const e of run.consoleErrors) console.log(`  console error: ${e}`);
  }
  console.log(
    '\n(jsHeapMB: Runtime.getHeapUsage after HeapProfiler.collectGarbage; wasmMB: MuJoCo’s memory in the page (Sim α; the Sim β workers’ are not reached); domNodes: Memory.getDOMCounters, detached nodes included)',
  );
  writeResult('soak.json', soak);
}

async function hapticBench(): Promise<void> {
  console.log('\n== Haptic loop at ≤ 5 fps (issue 11): the emulated SPIDAR-H in real time, punches at the VH ==');
  const h = await benchHaptic();
  const rate = (p: PerSecond) =>
    `${fixed(p.mean, 0)} mean, ${p.min} min, ${p.p50} median (${p.belowTarget} of ${p.seconds} s below ${TARGET_FORCE_HZ})`;
  const gap = (s: Spread) => `${fixed(s.p50, 1)} / ${fixed(s.p99, 1)} / ${fixed(s.max, 1)}`;
  console.log(
    table(
      ['figure', 'value'],
      [
        ['viewport', `${h.viewport.width}×${h.viewport.height}, adaptive quality off`],
        ['fps (requestAnimationFrame)', `${fixed(h.fps, 1)} (target condition ≤ ${TARGET_MAX_FPS})`],
        ['Sim α real-time factor', fixed(h.realTimeFactor, 2)],
        ['armed after Connect', h.armedAfterMs === null ? 'never' : `${h.armedAfterMs} ms`],
        ['punches', String(h.punches)],
        ['FORCE frames (non-zero, NaN)', `${h.forceFrames} (${h.forceFramesNonZero}, ${h.forceFramesNaN})`],
        ['FORCE per device second', rate(h.perDeviceSecond)],
        ['FORCE per wall second', rate(h.perWallSecond)],
        ['FORCE gap, device ms (p50 / p99 / max)', gap(h.gapDeviceMs)],
        ['FORCE gap, wall ms (p50 / p99 / max)', gap(h.gapWallMs)],
        ['device log overflowed between reads', h.logOverflowed ? 'yes (counts short)' : 'no'],
        ['watchdog trips', String(h.watchdogTrips)],
        [
          'link state at status polls (≈ 1 s apart)',
          Object.entries(h.linkPolls)
            .map(([k, v]) => `${k} ${v}`)
            .join(', '),
        ],
        ['link at the end', h.linkAtEnd],
        ['driver forceRateHz at the end', fixed(h.driverForceRateHz, 0)],
        ['max |FORCE| / clamp', `${fixed(h.maxForceN, 4)} / ${h.clampN} N`],
      ],
    ),
  );
  console.log(
    `\nTarget: FORCE ≥ ${TARGET_FORCE_HZ} Hz and 0 watchdog trips in ${h.minutes} min at ≤ ${TARGET_MAX_FPS} fps`,
  );
  writeResult('haptic.json', h);
}

async function chaosBench(): Promise<void> {
  console.log('\n== Chaos (issue 11): seeded faults between punches, manual clock, emulated SPIDAR-H ==');
  const c = await benchChaos();
  console.log(
    table(
      ['fault', 'injected', 'recovered', 'messages shown'],
      [
        ...c.perFault.map((f) => [f.fault, String(f.injected), String(f.recovered), String(f.messages)]),
        ['total', String(c.totals.injected), String(c.totals.recovered), String(c.totals.messages)],
      ],
    ),
  );
  console.log(
    `\n${c.rounds} rounds in ${fixed(c.wallS / 60, 1)} wall min, seed ${c.seed}: ${c.totals.failed} failed, page reopened ${c.reopened} times, ${c.consoleErrors} console errors, link at the end ${c.linkAtEnd}`,
  );
  for (const f of c.failures) console.log(`  round ${f.round} (${f.fault}): ${f.error}`);
  console.log('\nMessages shown (count):');
  for (const [m, n] of Object.entries(c.messageCounts)) console.log(`  ${n} × ${m}`);
  writeResult('chaos.json', c);
}

/** Issue 12: the VH on its motors vs the pelvis hold, full bodies, side by side (bench/torque-bench.ts). */
async function torqueBench(): Promise<void> {
  const variations = Number(process.env.RVH_TORQUE_VARIATIONS ?? 1);
  const mj = await nodeMujoco();
  const controls = [...VH_CONTROLS];
  console.log(`\n== Torque control vs the pelvis hold (issue 12), full bodies, Node ${process.versions.node} ==`);
  const step = controls.map((c) => ({ control: c, ...benchSimAlpha(mj, 'full', 'Node', STEPS, sceneOf(c)) }));
  console.log(`\nSim α step (World.step, controllers and contacts, no mind), ${STEPS} timed steps:`);
  console.log(
    table(
      ['VH control', 'mean µs', 'median µs', 'p99 µs'],
      step.map((r) => [r.control, r.meanUs.toFixed(1), r.medianUs.toFixed(1), r.p99Us.toFixed(1)]),
    ),
  );
  const beta = controls.flatMap((c) => benchSimBeta(mj, [1, 2, 4], 0.5, sceneOf(c)).map((b) => ({ control: c, ...b })));
  console.log('\nSim β, a 0.5 s rollout from a punching state; accuracy against Sim α at Δt0 = 1 ms:');
  console.log(
    table(
      ['Δt1 ms', 'VH control', 'wall ms', 'sim s / wall s', 'max position error mm', 'contact time error ms'],
      [...beta]
        .sort((a, b) => a.dt1Ms - b.dt1Ms)
        .map((b) => [
          String(b.dt1Ms),
          b.control,
          b.wallMs.toFixed(1),
          b.speed.toFixed(1),
          (b.trajectoryErrorM * 1000).toFixed(2),
          b.contactTimeErrorMs.toFixed(1),
        ]),
    ),
  );
  const landing = controls.map((c) => ({
    control: c,
    outcomes: benchLibraryLanding(mj, variations, { scene: sceneOf(c), reactions: [true] }),
  }));
  for (const { control, outcomes } of landing) {
    const landed = outcomes.filter((o) => o.landed).length;
    console.log(
      `\nThe punch library with reaction, manual clock, ${control} (${variations} per cell; share landing, punches in brackets; ${landed}/${outcomes.length} landed):`,
    );
    console.log(landingTables(outcomes));
  }
  // One seed's 8 attacks mislead (the torque VH's outcomes change with small changes): the table is the first seed's,
  // the totals are over all four.
  const attackSeeds = [17, 23, 31, 41];
  const attacks: { control: VhControl; figures: AttackOutcome[] }[] = [];
  for (const c of controls) attacks.push({ control: c, figures: await attackTrials(mj, sceneOf(c), attackSeeds[0]) });
  console.log(
    `\nThe study’s 8 attacks with reaction (click-punch speed, seed ${attackSeeds[0]}, manual clock); fell = waist below 0.7 of its standing height within 2.5 s (lowest share); the horizontal impulse the avatar’s contacts gave the VH, N·s; the most its pelvis turned from its heading, °:`,
  );
  const yes = (b: boolean) => (b ? 'yes' : 'no');
  console.log(
    table(
      ['attack', ...controls.flatMap((c) => [`${c}: landed`, 'fell', 'N·s', 'turned °'])],
      ATTACKS.map((a, i) => [
        attackKey(a),
        ...attacks.flatMap(({ figures: f }) => [
          yes(f[i].landed),
          `${yes(f[i].fell)} (${f[i].lowestShare.toFixed(2)})`,
          Math.hypot(f[i].impulseNs[0], f[i].impulseNs[1]).toFixed(1),
          f[i].turnedDeg.toFixed(0),
        ]),
      ]),
    ),
  );
  const attackTotals: { control: string; fell: number; landed: number; of: number }[] = [];
  for (const { control, figures } of attacks) {
    const all = [...figures];
    for (const seed of attackSeeds.slice(1)) all.push(...(await attackTrials(mj, sceneOf(control), seed)));
    attackTotals.push({
      control,
      fell: all.filter((f) => f.fell).length,
      landed: all.filter((f) => f.landed).length,
      of: all.length,
    });
  }
  console.log(`\nThe study’s attacks over seeds ${attackSeeds.join(', ')}:`);
  console.log(
    table(
      ['VH control', 'fell', 'landed', 'attacks'],
      attackTotals.map((t) => [t.control, `${t.fell}`, `${t.landed}`, `${t.of}`]),
    ),
  );
  const capNs = 100;
  const push = Object.entries(PUSH_DIRECTIONS).map(([direction, dir]) => ({
    direction,
    recovered: controls.map((c) => ({ control: c, ...largestRecovered(mj, sceneOf(c), dir, capNs) })),
  }));
  console.log(
    `\nPush recovery: the largest 10 ms push to the chest recovered, N·s (bisected to 0.5, cap ${capNs}; waist above 0.7 of its height for 6 s, then back within 2 cm of where it stood, or at rest where its steps took it):`,
  );
  console.log(
    table(
      ['direction', ...controls],
      push.map((p) => [
        p.direction,
        ...p.recovered.map((r) => (r.atCap ? `≥ ${r.impulseNs}` : r.impulseNs.toFixed(1))),
      ]),
    ),
  );
  writeResult('torque.json', {
    steps: STEPS,
    variations,
    step,
    beta,
    landing,
    attacks,
    attackTotals,
    push,
  });
}

async function livenessBench(): Promise<void> {
  console.log(
    '\n== Sim β liveness (issue 11): a worker that dies silently, in real time and under the manual clock ==',
  );
  const l = await benchLiveness();
  const ms = (x: number) => fixed(x, 0);
  console.log('\nReal time: wall ms from the punch that finds the dead worker (punching every 100 ms until an answer)');
  console.log(
    table(
      ['seed', 'fault', 'verdict', 'prediction back', 'verdict → back'],
      l.realTime.map((t) => [
        String(t.seed),
        t.fault,
        ms(t.foundMs),
        `${ms(t.backMs)}${t.timedOut ? ' (gave up)' : ''}`,
        ms(t.afterVerdictMs),
      ]),
    ),
  );
  const spread = (s: LivenessSpread) => `${ms(s.median)} median, ${ms(s.max)} max`;
  console.log(`verdict: ${spread(l.foundMs)}; back: ${spread(l.backMs)}; verdict → back: ${spread(l.afterVerdictMs)}`);
  console.log(
    `\nManual clock: wall ms of rvh.step(${PUNCH_STEPS}) over a punch with Sim β hung (verdict and first result after it, into the step), and healthy on a fresh page`,
  );
  console.log(
    table(
      ['seed', 'hung', 'verdict', 'prediction back', 'healthy', 'hung − healthy', 'errors', 'results'],
      l.manual.map((t) => [
        String(t.seed),
        ms(t.stepMs),
        t.verdictMs === null ? '—' : ms(t.verdictMs),
        t.backMs === null ? '—' : ms(t.backMs),
        ms(t.healthyStepMs),
        ms(t.stepMs - t.healthyStepMs),
        String(t.errors),
        String(t.results),
      ]),
    ),
  );
  console.log(`hung: ${spread(l.stepMs)}; hung − healthy: ${spread(l.stepExcessMs)}`);
  console.log(
    `\nTargets: predictions back within ${TARGET_BACK_MS} ms of wall time after a silent death (max ${ms(l.backMs.max)}); rvh.step over a punch with a hung worker within ${TARGET_STEP_MS} ms (max ${ms(l.stepMs.max)})`,
  );
  writeResult('liveness.json', l);
}

async function harnessBench(): Promise<void> {
  console.log('\n== The test harness (issue 22): rvh.step under the manual clock, headless Chromium ==');
  const h = await benchHarness();
  const call = (c: { median: number; mean: number }) => `${fixed(c.median, 2)} median, ${fixed(c.mean, 2)} mean`;
  console.log(
    table(
      ['figure', 'wall ms'],
      [
        ['rvh.step(1), one call', call(h.stepCall)],
        ['rvh.step(1), one call, device=emulated (not connected)', call(h.stepCallEmulated)],
        ['per simulated ms, emulated SPIDAR-H armed (rvh.step(100))', fixed(h.connectedMsPerSimMs, 2)],
      ],
    ),
  );
  console.log('Targets: ≤ 2 ms a call with or without the emulator; ≤ 2 ms of wall time per simulated ms connected');
  writeResult('harness.json', h);
}

/** Issue 23's live bench: a visitor's clicks at real time, idle and with a CPU hog (RVH_LIVE_S each, default 600). */
async function visitorBench(): Promise<void> {
  const seconds = Number(process.env.RVH_LIVE_S ?? 600);
  console.log(
    `Live bench: real time, default settings, a mouse click every 3 s at head or chest, ${seconds} s a run\n`,
  );
  const runs = [];
  for (const hog of [false, true]) {
    const f = await benchVisitor(seconds, hog);
    console.log(formatVisitor(f));
    runs.push(f);
  }
  console.log(
    'Targets: 0 falls; latency p95 ≤ 30 ms, held ≤ 20 ms per attack; ≤ 10 % of clicks land; VH landings ≤ attacks; 0 errors and restarts; real-time factor ≥ 0.9 idle',
  );
  writeResult('visitor.json', { seconds, runs });
}

/**
 * Issue 23's visitor in Node: the live bench's clicks under the modelled manual clock, over seeds (RVH_MODEL_S a
 * seed, default 120; RVH_MODEL_COST_US a Sim β step, default 200; RVH_MODEL_SEEDS, comma-separated;
 * RVH_MODEL_PRESET an opponent preset, default master).
 */
async function visitorModelBench(): Promise<void> {
  const seconds = Number(process.env.RVH_MODEL_S ?? 120);
  const costUs = Number(process.env.RVH_MODEL_COST_US ?? 200);
  const seeds = (process.env.RVH_MODEL_SEEDS ?? '7,11,13,17,19,23,29,31').split(',').map(Number);
  const preset = (process.env.RVH_MODEL_PRESET ?? 'master') as PresetId;
  if (!PRESET_IDS.includes(preset))
    throw new Error(`RVH_MODEL_PRESET: no preset "${preset}" (${PRESET_IDS.join(', ')})`);
  console.log(
    `\n== The visitor under the modelled manual clock (issue 23): a click every 3 s, ${seconds} s a seed, a step modelled at ${costUs} µs, the ${preset} preset ==`,
  );
  const mj = await nodeMujoco();
  const runs: ModelledVisitorRun[] = [];
  for (const seed of seeds) runs.push(benchModelledVisitor(mj, seed, seconds, costUs, preset));
  const row = (name: string, rs: readonly ModelledVisitorRun[]) => {
    const sum = (f: (r: ModelledVisitorRun) => number) => rs.reduce((a, r) => a + f(r), 0);
    const clicks = sum((r) => r.clicks);
    const landed = sum((r) => r.score.landed);
    return [
      name,
      String(sum((r) => r.falls)),
      `${landed} of ${clicks} (${fixed((100 * landed) / clicks, 1)} %)`,
      `${sum((r) => r.score.blocked)} / ${sum((r) => r.score.dodged)}`,
      `${sum((r) => r.score.vhAttacks)} / ${sum((r) => r.score.landedOnYou)}`,
    ];
  };
  console.log(
    table(
      ['seed', 'falls', 'clicks landed', 'blocked / dodged', 'VH attacks / landed on you'],
      [...runs.map((r) => row(String(r.seed), [r])), row('all', runs)],
    ),
  );
  console.log('Targets (issue 23, live): 0 falls; ≤ 10 % of clicks land; VH landings ≤ VH attacks');
  writeResult('visitor-model.json', { seconds, costUs, preset, runs });
}

/** Median of the defined values, s → ms; '—' for none. */
function medianMs(xs: readonly (number | undefined)[]): string {
  const v = xs.flatMap((x) => (x === undefined ? [] : [x * 1000])).sort((a, b) => a - b);
  return v.length ? fixed(v[Math.floor(v.length / 2)], 0) : '—';
}

/** Issue 23's real punches: the takes' 10 punches at head and chest, with and without reaction, per input path. */
async function mocapBench(): Promise<void> {
  console.log(
    '\n== Real punches (issue 23): motion capture, retargeted onto the avatar, at the VH’s head and chest ==',
  );
  const mj = await nodeMujoco();
  const m = await benchMocap(mj);
  if (!m) return;
  const o = m.outcomes;
  const count = (xs: readonly MocapOutcome[], part?: string) => {
    const mine = part ? xs.filter((x) => x.part === part) : xs;
    return `${mine.filter((x) => x.landed).length}/${mine.length}`;
  };
  const groups = [
    ['manual', 'direct', 'manual clock, SimAlpha.input = mocap source'],
    ['manual', 'spidar', 'manual clock, emulated SPIDAR-H grips → host source'],
    ['live', 'direct', 'live (real time, Chromium, worker pool), mocap source'],
  ] as const;
  const rows = groups.flatMap(([clock, path, name]) =>
    [false, true].flatMap((reactive) => {
      const xs = o.filter((x) => x.clock === clock && x.path === path && x.reactive === reactive);
      if (!xs.length) return [];
      const reacted = xs.filter((x) => x.reactionS !== undefined);
      const early = reacted.filter((x) => x.contactS === undefined || x.reactionS! < x.contactS);
      return [
        [
          name,
          reactive ? 'yes' : 'no (predict=off)',
          count(xs),
          count(xs, 'head'),
          count(xs, 'chest'),
          `${reacted.length} (${early.length} before contact)`,
          medianMs(xs.map((x) => x.predictionS)),
          medianMs(xs.map((x) => x.reactionS)),
          medianMs(xs.map((x) => x.contactS)),
        ],
      ];
    }),
  );
  console.log(
    `\nData: ${m.dir}. Landed: the fist touched the VH’s head or chest. Times are ms after the punch’s start (medians).`,
  );
  console.log(
    table(
      ['input path', 'reaction', 'landed', 'head', 'chest', 'reacted', 'prediction ms', 'reaction ms', 'contact ms'],
      rows,
    ),
  );
  const direct = o.filter((x) => x.clock === 'manual' && x.path === 'direct');
  const at = (x: MocapOutcome | undefined) =>
    x
      ? `${x.landed ? 'landed' : 'no'}${x.reactionS === undefined ? '' : ` (reacted ${fixed(x.reactionS * 1000, 0)})`}`
      : '—';
  const punchRows = direct
    .filter((x) => x.reactive && x.part === 'head')
    .map((x) => {
      const pick = (part: string, reactive: boolean) =>
        direct.find((y) => y.take === x.take && y.index === x.index && y.part === part && y.reactive === reactive);
      return [
        `${x.take.replace(/\.bvh$/, '')} #${x.index}`,
        x.hand,
        fixed(x.peakSpeedMps, 1),
        `${fixed(x.peakAtS * 1000, 0)} / ${fixed(x.arriveS * 1000, 0)}`,
        ...TARGET_PARTS.flatMap((part) => [at(pick(part, false)), at(pick(part, true))]),
      ];
    });
  console.log(
    '\nPer punch, manual clock, direct (peak: outward peak speed; reacted: the first reaction, ms after the start):',
  );
  console.log(
    table(
      [
        'punch',
        'hand',
        'peak m/s',
        'peak / arrival ms',
        'head, no reaction',
        'head, reaction',
        'chest, no reaction',
        'chest, reaction',
      ],
      punchRows,
    ),
  );
  console.log('Targets (issue 23): with reaction ≤ 10 % land; without reaction ≥ 90 % reach the VH');
  writeResult('mocap.json', m);
}

/** Every bench by the name `npm run bench -- <name>` runs; `npm run bench` alone runs them all in this order. */
const BENCHES: Record<string, () => Promise<void>> = {
  step: stepBench,
  legibility: legibilityBench,
  render: renderBench,
  spidar: spidarBench,
  soak: soakBench,
  haptic: hapticBench,
  chaos: chaosBench,
  torque: torqueBench,
  liveness: livenessBench,
  harness: harnessBench,
  visitor: visitorBench,
  'visitor-model': visitorModelBench,
  mocap: mocapBench,
};

/** The benches the arguments name (all of them for none); throws naming the known ones for an unknown name. */
function pickBenches(args: readonly string[], known: readonly string[]): string[] {
  const unknown = args.filter((a) => !known.includes(a));
  if (unknown.length) throw new Error(`no bench named ${unknown.join(', ')}; the benches: ${known.join(', ')}`);
  return args.length ? known.filter((k) => args.includes(k)) : [...known];
}

async function main(): Promise<void> {
  for (const name of pickBenches(process.argv.slice(2), Object.keys(BENCHES))) await BENCHES[name]();
}

/** The predictive action model: Sim β, extrapolation, whole-system step, latency, landing share. */
async function mindFigures(mj: Mujoco, browser: BrowserBench) {
  const variations = Number(process.env.RVH_BENCH_VARIATIONS ?? 10);
  console.log('\n== Predictive action model ==');
  const betaNode = benchSimBeta(mj, [1, 2, 4]);
  const betaRows = [
    ...betaNode.map((b) => ({ ...b, runtime: 'Node' })),
    ...browser.simBeta.map((b) => ({ ...b, runtime: 'Chromium' })),
  ];
  console.log(
    '\nSim β, two full bodies, a 0.5 s horizon (target ≤ 16.7 ms wall, ≥ 30× real time); accuracy against Sim α at Δt0 = 1 ms:',
  );
  console.log(
    table(
      ['runtime', 'Δt1 ms', 'wall ms', 'sim s / wall s', 'max position error mm', 'contact time error ms'],
      betaRows.map((b) => [
        b.runtime,
        String(b.dt1Ms),
        b.wallMs.toFixed(1),
        b.speed.toFixed(1),
        (b.trajectoryErrorM * 1000).toFixed(2),
        b.contactTimeErrorMs.toFixed(1),
      ]),
    ),
  );
  const extra = benchExtrapolation(mj);
  console.log(
    '\nHand extrapolation (appendix B, degree 1, N = 10, 6 ms samples) vs Sim α, minimum-jerk punches of the 8 attacks:',
  );
  console.log(
    table(
      ['peak speed m/s', 'ahead ms', 'mean error mm', 'max error mm', 'fits'],
      extra.map((e) => [
        String(e.peakSpeedMps),
        String(e.aheadMs),
        (e.meanErrorM * 1000).toFixed(0),
        (e.maxErrorM * 1000).toFixed(0),
        String(e.samples),
      ]),
    ),
  );
  const localPredictor = new LocalPredictor(mj, simBetaScene(DEFAULT_SCENE));
  const liveNode = await benchLive(mj, localPredictor, 4);
  localPredictor.dispose();
  console.log(
    '\nWhole system in real time, 8 attacks at 4 m/s, the page’s loop (paper, Pentium 4, upper bodies: Sim α 1.34 ms, step during prediction 4.60 ms, whole system 1.55 ms):',
  );
  console.log(
    table(
      [
        'arrangement',
        'step ms (mean / p99)',
        'decision latency wall ms (mean / p95 / max)',
        'decision latency Sim α ms (mean / max)',
        'held ms per attack',
        'landed',
      ],
      (
        [
          ['Node, Sim β in the same thread', liveNode],
          ['Chromium, Sim β in a Web Worker', browser.live],
        ] as const
      ).map(([name, l]) => [
        name,
        `${l.meanStepMs.toFixed(3)} / ${l.p99StepMs.toFixed(3)}`,
        `${l.meanDecisionLatencyMs.toFixed(1)} / ${l.p95DecisionLatencyMs.toFixed(1)} / ${l.maxDecisionLatencyMs.toFixed(1)}`,
        `${l.meanDecisionLatencySimMs.toFixed(1)} / ${l.maxDecisionLatencySimMs.toFixed(1)}`,
        l.meanHeldMs.toFixed(0),
        `${l.landed}/${l.attacks}`,
      ]),
    ),
  );
  const landing = benchLanding(mj, variations);
  console.log(
    `\nPunches that land on head or chest: 8 attacks × ${variations} seeded variations × 3 peak speeds (manual clock, ${DEFAULT_MIND_PARAMS.predictionLatencyS * 1000} ms prediction latency):`,
  );
  console.log(
    table(
      ['peak speed m/s', 'reactive motion', 'landed', 'share', '① predicted', 'mean step ms', 'decision latency ms'],
      landing.map((l) => [
        String(l.peakSpeedMps),
        l.reactive ? 'yes' : 'no (predict=off)',
        `${l.landed}/${l.punches}`,
        (l.landed / l.punches).toFixed(2),
        String(l.predictedHigh),
        l.meanStepMs.toFixed(3),
        Number.isNaN(l.meanDecisionLatencyMs) ? '—' : l.meanDecisionLatencyMs.toFixed(1),
      ]),
    ),
  );
  const library = await libraryFigures(mj, browser);
  return { betaRows, extrapolation: extra, live: { node: liveNode, chromium: browser.live }, landing, ...library };
}

/** Node shards of the landing bench, one per core, side by side; their outcomes. */
function landingShards(variations: number): Promise<LibraryOutcome[]> {
  const shards = 2;
  const one = (k: number) =>
    new Promise<LibraryOutcome[]>((resolve, reject) => {
      const child = spawn('npx', ['tsx', join(ROOT, 'bench/landing-shard.ts'), String(variations), `${k}/${shards}`], {
        env: { ...process.env, RVH_LANDING_JSON: '1' },
        stdio: ['ignore', 'pipe', 'inherit'],
      });
      let out = '';
      child.stdout.on('data', (d: Buffer) => (out += d.toString()));
      child.on('error', reject);
      child.on('close', (code) =>
        code === 0 ? resolve(JSON.parse(out) as LibraryOutcome[]) : reject(new Error(`shard ${k}: ${code}`)),
      );
    });
  return Promise.all(Array.from({ length: shards }, (_, k) => one(k))).then((parts) => parts.flat());
}

/** Issue 8's figures: the reach model vs the paper's fit, the punch library's landing shares, mouse click-punches. */
async function libraryFigures(mj: Mujoco, browser: BrowserBench) {
  const extrapolationVariations = Number(process.env.RVH_BENCH_EXTRAPOLATION_VARIATIONS ?? 1);
  console.log(
    `\nHand extrapolation, the paper's fit vs the reach model (${extrapolationVariations} per cell), mean / max mm:`,
  );
  const shaped = benchShapedExtrapolation(mj, { variations: extrapolationVariations });
  console.log(formatExtrapolationTables(shaped));
  const variations = Number(process.env.RVH_BENCH_LIBRARY_VARIATIONS ?? 10);
  console.log(
    `\nThe punch library under the manual clock (${variations} per cell; share landing, punches in brackets):`,
  );
  const manual = await landingShards(variations);
  console.log(landingTables(manual));
  console.log('\nThe punch library live in Chromium at real time (Sim β in the worker pool):');
  console.log(landingTables(browser.library));
  const mouse = await mouseClickPunches();
  console.log('\nMouse click-punches at the default settings, through the page:');
  console.log(
    table(
      ['clock', 'reaction', 'landed', 'share', 'head / chest'],
      mouse.map((m) => [
        m.clock === 'manual' ? 'manual' : 'live (real time, drawing)',
        m.reactive ? 'yes' : 'no (predict=off)',
        `${m.landed}/${m.clicks}`,
        (m.landed / m.clicks).toFixed(2),
        `${m.landedOn.head} / ${m.landedOn.chest}`,
      ]),
    ),
  );
  return { shapedExtrapolation: shaped, libraryManual: manual, libraryLive: browser.library, mouse };
}

await main();

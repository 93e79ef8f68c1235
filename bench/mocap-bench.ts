// Issue 23's motion-capture bench (`npm run bench -- mocap`): the 10 real punches of the two takes (README in the
// data folder) × the VH's head and chest, with reaction and without, under the manual clock through both input
// paths (the mocap source directly; the emulated SPIDAR-H's grips) and live in headless Chromium (the direct path,
// Sim β in the worker pool). The data is licensed CC BY-NC and stays outside the repository: RVH_MOCAP_DIR, else
// ../shared/mocap beside the project; without it the bench says so and skips. RVH_MOCAP_LIVE=0 skips the live run.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { nodeSpidarModule } from '../src/devices/spidar/node-core';
import { SimAlpha } from '../src/game/sim-alpha';
import { LocalPredictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import { withChromium } from './chromium';
import {
  MOCAP_TAKES,
  runMocapEpisode,
  takePunches,
  TARGET_PARTS,
  type InputPath,
  type MocapOutcome,
  type TakeText,
} from './mocap-episode';
import { simBetaScene } from '../src/mind/sim-beta-scene';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const BENCH_PORT = 5193;
/** The page's wait for MuJoCo and the worker pool, and for the whole live run, ms. */
const PAGE_READY_MS = 60_000;
const LIVE_RUN_MS = 30 * 60_000;

export function mocapDir(): string {
  return process.env.RVH_MOCAP_DIR ?? join(ROOT, '../shared/mocap');
}

/** The takes' text, or undefined (and why) when the data is not there. */
export function readTakes(dir = mocapDir()): { takes?: TakeText[]; missing?: string } {
  const files = MOCAP_TAKES.map((name) => join(dir, name));
  const missing = files.filter((f) => !existsSync(f));
  if (missing.length) return { missing: missing.join(', ') };
  return { takes: MOCAP_TAKES.map((name, i) => ({ name, text: readFileSync(files[i], 'utf8') })) };
}

/** Every punch × part × reaction through both input paths under the manual clock. */
async function manualRuns(mj: Mujoco, takes: readonly TakeText[]): Promise<MocapOutcome[]> {
  const w = new SimAlpha(mj, DEFAULT_SCENE);
  const punches = takePunches(takes, w);
  w.dispose();
  const predictor = new LocalPredictor(mj, simBetaScene(DEFAULT_SCENE));
  const spidarModule = await nodeSpidarModule();
  const out: MocapOutcome[] = [];
  const paths: InputPath[] = ['direct', 'spidar'];
  const total = punches.length * TARGET_PARTS.length * 2 * paths.length;
  for (const path of paths)
    for (const tp of punches)
      for (const part of TARGET_PARTS)
        for (const reactive of [true, false]) {
          out.push(await runMocapEpisode(mj, predictor, tp, { path, clock: 'manual', reactive, part, spidarModule }));
          if (out.length % 10 === 0) process.stderr.write(`  manual clock: ${out.length} of ${total}\n`);
        }
  predictor.dispose();
  return out;
}

/** The direct path at real time in headless Chromium. */
function liveRuns(takes: TakeText[]): Promise<MocapOutcome[]> {
  return withChromium(BENCH_PORT, async (browser, url) => {
    const page = await browser.newPage();
    page.on('console', (m) => m.type() === 'error' && console.error(`  page: ${m.text()}`));
    await page.goto(`${url}bench/mocap.html`);
    await page.waitForFunction(() => document.getElementById('out')?.textContent === 'ready', undefined, {
      timeout: PAGE_READY_MS,
    });
    page.setDefaultTimeout(LIVE_RUN_MS);
    return page.evaluate((t) => window.mocapLive(t), takes);
  });
}

export interface MocapBench {
  dir: string;
  outcomes: MocapOutcome[];
}

/** The bench's outcomes, or undefined when the data is absent (said on the console). */
export async function benchMocap(mj: Mujoco): Promise<MocapBench | undefined> {
  const dir = mocapDir();
  const { takes, missing } = readTakes(dir);
  if (!takes) {
    console.log(
      `mocap bench skipped: no motion-capture data (${missing}); set RVH_MOCAP_DIR to the folder of the takes`,
    );
    return undefined;
  }
  const outcomes = await manualRuns(mj, takes);
  if (process.env.RVH_MOCAP_LIVE !== '0') outcomes.push(...(await liveRuns(takes)));
  return { dir, outcomes };
}

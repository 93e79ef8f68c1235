// One shard of the landing bench in Node, under the manual clock: `npx tsx bench/landing-shard.ts [variations]
// [shard/shards]` prints the tables, or with RVH_LANDING_JSON=1 writes the outcomes as JSON (bench/run.ts runs two
// shards side by side, one per core).
import { fileURLToPath } from 'node:url';
import { DEFAULT_SCENE, type SceneOptions } from '../src/body/mjcf';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import { LocalPredictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import { nodeMujoco } from '../src/physics/node-mujoco';
import { defaultLibrary, landingTables, runLibraryEpisode, type LibraryOutcome } from './landing-bench';
import { simBetaScene } from '../src/mind/sim-beta-scene';

export interface LibraryLandingOptions {
  /** Every `shards`-th punch from `shard`. */
  shard?: number;
  shards?: number;
  scene?: SceneOptions;
  /** With reaction, without, or both (the default). */
  reactions?: readonly boolean[];
}

/** The library's punches (every `shards`-th from `shard`) in a scene, each with and without reaction. */
export function benchLibraryLanding(
  mj: Mujoco,
  variations: number,
  opts: LibraryLandingOptions = {},
): LibraryOutcome[] {
  const { shard = 0, shards = 1, scene = DEFAULT_SCENE, reactions = [true, false] } = opts;
  const predictor = new LocalPredictor(mj, simBetaScene(scene));
  const lib = defaultLibrary(mj, variations, undefined, scene).filter((_, i) => i % shards === shard);
  const out: LibraryOutcome[] = [];
  lib.forEach((entry, i) => {
    for (const reactive of reactions)
      out.push(runLibraryEpisode(mj, predictor, entry, reactive, DEFAULT_MIND_PARAMS, scene));
    if (i % 50 === 0) process.stderr.write(`  landing bench: ${i + 1}/${lib.length} punches\n`);
  });
  predictor.dispose();
  return out;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const variations = Number(process.argv[2] ?? 10);
  const [shard, shards] = (process.argv[3] ?? '0/1').split('/').map(Number);
  const mj = await nodeMujoco();
  const outcomes = benchLibraryLanding(mj, variations, { shard, shards });
  if (process.env.RVH_LANDING_JSON) process.stdout.write(JSON.stringify(outcomes));
  else console.log(landingTables(outcomes));
}

// One shard of the landing bench in Node, under the manual clock: `npx tsx bench/landing-shard.ts [variations]
// [shard/shards]` prints the tables, or with RVH_LANDING_JSON=1 writes the outcomes as JSON (bench/run.ts runs two
// shards side by side, one per core).
import { fileURLToPath } from 'node:url';
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { DEFAULT_MIND_PARAMS } from '../src/mind/params';
import { LocalPredictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import { nodeMujoco } from '../src/physics/node-mujoco';
import { defaultLibrary, landingTables, runLibraryEpisode, type LibraryOutcome } from './landing-bench';

/** The library's punches (every `shards`-th from `shard`), each with and without reaction. */
export function benchLibraryLanding(mj: Mujoco, variations: number, shard = 0, shards = 1): LibraryOutcome[] {
  const predictor = new LocalPredictor(mj, { ...DEFAULT_SCENE, timestepS: DEFAULT_MIND_PARAMS.simBetaTimestepS });
  const lib = defaultLibrary(mj, variations).filter((_, i) => i % shards === shard);
  const out: LibraryOutcome[] = [];
  lib.forEach((entry, i) => {
    for (const reactive of [true, false]) out.push(runLibraryEpisode(mj, predictor, entry, reactive));
    if (i % 50 === 0) process.stderr.write(`  landing bench: ${i + 1}/${lib.length} punches\n`);
  });
  predictor.dispose();
  return out;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const variations = Number(process.argv[2] ?? 10);
  const [shard, shards] = (process.argv[3] ?? '0/1').split('/').map(Number);
  const mj = await nodeMujoco();
  const outcomes = benchLibraryLanding(mj, variations, shard, shards);
  if (process.env.RVH_LANDING_JSON) process.stdout.write(JSON.stringify(outcomes));
  else console.log(landingTables(outcomes));
}

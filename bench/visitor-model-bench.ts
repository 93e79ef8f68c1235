// The visitor's clicks in Node under the modelled manual clock (issue 23): the live bench's click pattern (one
// punch every 3 s, head and chest in turn, scattered ±4 cm), the default settings with spontaneous attacks, and
// each prediction's result due after its rollout's modelled cost. Deterministic for a seed, two minutes of Sim α
// in about two minutes of wall time, so a change to the balance or the reactions can be judged on falls and
// landings over many seeds before the 20 minutes of the live bench. Figures are printed, never asserted.
import type { Score } from '../src/game/score';
import { SimAlpha } from '../src/game/sim-alpha';
import { seededRandom } from '../src/math/random';
import { Mind } from '../src/mind/mind';
import { LocalPredictor } from '../src/mind/predictor';
import { simBetaScene } from '../src/mind/sim-beta-scene';
import type { Mujoco } from '../src/physics/load-mujoco';
import { controlGainsOf, DEFAULT_SETTINGS, mindParamsOf, sceneOptionsOf } from '../src/settings/settings';
import { PRESETS, type PresetId } from '../src/settings/presets';
import { CLICK_EVERY_MS, SCATTER_M } from './visitor-bench';

/** A click's punch aims this far in front of the region's centre, towards the user (about its surface), m. */
const SURFACE_M = 0.05;

export interface ModelledVisitorRun {
  seed: number;
  clicks: number;
  falls: number;
  score: Score;
}

/**
 * One seed's run: `seconds` of Sim α, a Sim β step modelled to cost `stepCostUs` (the due time of each result), at
 * the default settings or an opponent preset's.
 */
export function benchModelledVisitor(
  mj: Mujoco,
  seed: number,
  seconds: number,
  stepCostUs: number,
  preset: PresetId = 'master',
): ModelledVisitorRun {
  const s = { ...DEFAULT_SETTINGS, ...PRESETS[preset] };
  const scene = sceneOptionsOf(s);
  const world = new SimAlpha(mj, scene, controlGainsOf(s));
  const predictor = new LocalPredictor(mj, simBetaScene(scene, s.simBetaTimestepS), controlGainsOf(s));
  world.mind = new Mind(
    { ...mindParamsOf(s), modelledStepCostUs: stepCostUs },
    predictor,
    seededRandom(seed),
    true,
    seed,
  );
  let falls = 0;
  world.onFallen = () => falls++;
  const random = seededRandom(23 + seed);
  const everySteps = Math.round(CLICK_EVERY_MS / 1000 / world.timestep);
  // Half a period in, so the first click meets a VH that has stood a while (an odd period would never match ½).
  const firstStep = Math.floor(everySteps / 2);
  const steps = Math.round(seconds / world.timestep);
  let clicks = 0;
  for (let i = 0; i < steps; i++) {
    if (i % everySteps === firstStep) {
      const c = world.bodyPos('vh', clicks % 2 ? 'chest' : 'head');
      const scatter = () => (2 * random() - 1) * SCATTER_M;
      world.punch({
        hand: 'right',
        target: [c[0] + SURFACE_M, c[1] + scatter(), c[2] + scatter()],
        peakSpeedMps: s.punchPeakSpeedMps,
      });
      clicks++;
    }
    world.tick();
  }
  const run = { seed, clicks, falls, score: { ...world.score } };
  world.dispose();
  predictor.dispose();
  return run;
}

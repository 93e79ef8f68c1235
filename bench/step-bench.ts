// Timing loops shared by the Node and Chromium benchmarks (wall clock; figures are reported, never asserted).
import { SimAlpha } from '../src/game/sim-alpha';
import { RollingStats } from '../src/math/rolling-stats';
import { DEFAULT_SCENE, generateSceneMjcf, type SceneOptions } from '../src/body/mjcf';
import type { Mujoco } from '../src/physics/load-mujoco';
import { Sim } from '../src/physics/sim';

export interface StepFigures {
  case: string;
  runtime: string;
  steps: number;
  meanUs: number;
  medianUs: number;
  p99Us: number;
}

export const SCENES: Record<string, SceneOptions> = {
  full: DEFAULT_SCENE,
  upper: { ...DEFAULT_SCENE, upperBody: true },
};

const WARMUP_STEPS = 500;

function time(steps: number, fn: () => void): { meanUs: number; medianUs: number; p99Us: number } {
  const stats = new RollingStats(steps);
  for (let i = 0; i < steps; i++) {
    const t0 = performance.now();
    fn();
    stats.push((performance.now() - t0) * 1000);
  }
  const s = stats.summary();
  return { meanUs: s.mean, medianUs: s.median, p99Us: s.p99 };
}

/** The whole Sim α step: both controllers, one MuJoCo step, contacts; the humans standing in guard, no mind. */
export function benchSimAlpha(
  mj: Mujoco,
  scene: string,
  runtime: string,
  steps: number,
  opts: SceneOptions = SCENES[scene],
): StepFigures {
  const world = new SimAlpha(mj, opts);
  world.run(WARMUP_STEPS);
  const f = time(steps, () => world.tick());
  world.dispose();
  return { case: `Sim α step, ${scene} body`, runtime, steps, ...f };
}

/**
 * MuJoCo alone (the same scene from the guard keyframe, keyframe ctrl, no wrenches: the humans slump and
 * fall), exactly what bench/native_step.py runs natively, for the WASM/native ratio.
 */
export function benchBarePhysics(mj: Mujoco, scene: string, runtime: string, steps: number): StepFigures {
  const sim = new Sim(mj, generateSceneMjcf(SCENES[scene]));
  const f = time(steps, () => sim.step());
  sim.dispose();
  return { case: `mj_step only, ${scene} body`, runtime, steps, ...f };
}

export function runAll(mj: Mujoco, runtime: string, steps: number): StepFigures[] {
  const out: StepFigures[] = [];
  for (const scene of Object.keys(SCENES)) {
    out.push(benchSimAlpha(mj, scene, runtime, steps));
    out.push(benchBarePhysics(mj, scene, runtime, steps));
  }
  return out;
}

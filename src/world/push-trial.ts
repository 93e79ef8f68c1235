// A push to the VH's chest while it stands in guard (issue 12): how far it went, whether it fell, where it ended.
// Shared by the torque controller's tests and the torque bench, so both push alike.
import { vhOnTorques, type SceneOptions } from '../body/mjcf';
import { stepStatus } from '../control/torque-step';
import { dist, scale, type Vec3 } from '../math/vec';
import type { Mujoco } from '../physics/load-mujoco';
import { NO_COMMANDS, World } from './world';

/** Fallen: the waist below this share of its standing height. */
export const FALL_SHARE = 0.7;
/** Recovered: back to within this of where the centre of mass stood, m. */
export const RETURN_WITHIN_M = 0.02;

export interface PushOutcome {
  /** The lowest waist height over its standing height. */
  lowestShare: number;
  /** The furthest the centre of mass went from where it stood, and where it ended, m. */
  furthestM: number;
  endM: number;
  /** Balance steps the VH took (torque control), steps back into guard, whether it ended in guard, and the centre
   * of mass's speed at the end, m/s. */
  steps: number;
  returns: number;
  endsInGuard: boolean;
  endSpeedMps: number;
}

/** Settled 0.5 s in guard, then `impulseNs` to the chest in 10 ms along `dir`, then watched `watchS`. */
export function pushChest(mj: Mujoco, scene: SceneOptions, dir: Vec3, impulseNs: number, watchS = 4): PushOutcome {
  const world = new World(mj, scene);
  try {
    for (let i = 0; i < Math.round(0.5 / world.timestep); i++) world.step(() => NO_COMMANDS);
    const z0 = world.bodyPos('vh', 'waist')[2];
    const com0 = world.centreOfMass('vh');
    const pushSteps = Math.round(0.01 / world.timestep);
    const forceN = scale(dir, impulseNs / (pushSteps * world.timestep));
    let lowest = z0;
    let furthestM = 0;
    let steps = 0;
    let returns = 0;
    let swinging = false;
    const torque = vhOnTorques(scene);
    for (let i = 0; i < Math.round(watchS / world.timestep); i++) {
      world.step(() => NO_COMMANDS, i < pushSteps ? { human: 'vh', role: 'chest', forceN } : undefined);
      lowest = Math.min(lowest, world.bodyPos('vh', 'waist')[2]);
      furthestM = Math.max(furthestM, dist(world.centreOfMass('vh'), com0));
      const status = torque ? stepStatus(world.sim) : undefined;
      const swing = status?.phase === 'swing';
      if (swing && !swinging) {
        if (status?.returning) returns++;
        else steps++;
      }
      swinging = swing;
    }
    const end = world.centreOfMass('vh');
    const v = world.sim.centreOfMassVel('vh', new Float64Array(3));
    const endSpeedMps = Math.hypot(v[0], v[1], v[2]);
    const endsInGuard = !torque || stepStatus(world.sim).phase === 'guard';
    return { lowestShare: lowest / z0, furthestM, endM: dist(end, com0), steps, returns, endsInGuard, endSpeedMps };
  } finally {
    world.dispose();
  }
}

export const recovered = (o: PushOutcome): boolean => o.lowestShare > FALL_SHARE && o.endM < RETURN_WITHIN_M;

/** At rest: the centre of mass slower than this at the end of the watch, m/s. */
export const AT_REST_MPS = 0.05;
/** Recovered by stepping: it stepped, did not fall, and stands at rest where its steps took it. */
export const recoveredByStepping = (o: PushOutcome): boolean =>
  o.steps > 0 && o.lowestShare > FALL_SHARE && o.endSpeedMps < AT_REST_MPS;

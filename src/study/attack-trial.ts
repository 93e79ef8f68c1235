// The study's 8 attacks (paper 4.3) thrown at a VH in Sim α under the manual clock, as a study clip throws them: what
// each did to the VH (landed, threw it, the impulse it took, how far it turned). The torque VH's tests and bench share it.
import type { SceneOptions } from '../body/mjcf';
import { SimAlpha } from '../game/sim-alpha';
import { rollPitchYaw, wrapAngle, type Vec3 } from '../math/vec';
import { seededRandom } from '../math/random';
import { LocalPredictor } from '../mind/predictor';
import { ContactLog } from '../physics/contact-log';
import type { Mujoco } from '../physics/load-mujoco';
import { FALL_SHARE } from '../world/push-trial';
import { manualClock } from '../game/clock';
import { Stepper } from '../game/stepper';
import { studyMind, throwAttack } from './record';
import { ATTACKS, attackKey } from './regions';
import { simBetaScene } from '../mind/sim-beta-scene';

export interface AttackOutcome {
  attack: string;
  landed: boolean;
  fell: boolean;
  /** Lowest waist height over the standing height, after the punch. */
  lowestShare: number;
  /**
   * The impulse the avatar's contacts gave the VH over the watch, N·s: to set against the largest push recovered (a
   * block that holds takes what the avatar's hand gives it).
   */
  impulseNs: Vec3;
  /** The most the VH's pelvis turned from the heading it stood with (about the vertical), degrees. */
  turnedDeg: number;
}

/** Settled like a study clip (0.6 s), each attack thrown as the study throws it (seeded), then WATCH_S watched. */
export async function attackTrials(mj: Mujoco, scene: SceneOptions, seed: number): Promise<AttackOutcome[]> {
  const predictor = new LocalPredictor(mj, simBetaScene(scene));
  const out: AttackOutcome[] = [];
  try {
    for (const [i, attack] of ATTACKS.entries()) {
      const w = new SimAlpha(mj, scene);
      try {
        w.mind = studyMind(predictor, seed + i, true);
        const stepper = new Stepper({ world: () => w, clock: manualClock() });
        await stepper.step(Math.round(SETTLE_S / w.timestep));
        const z0 = w.bodyPos('vh', 'waist')[2];
        throwAttack(w, attack, seededRandom(seed + i));
        const log = new ContactLog();
        let lowest = z0;
        const impulseNs: Vec3 = [0, 0, 0];
        const waist = w.sim.bodyId('vh', 'waist');
        const q = new Float64Array(4);
        const heading0 = rollPitchYaw(w.sim.quat(waist, q))[2];
        let turnedRad = 0;
        for (let s = 0; s < Math.round(WATCH_S / w.timestep); s++) {
          const t = w.time;
          await stepper.step(1);
          log.record(t, w.contacts);
          lowest = Math.min(lowest, w.bodyPos('vh', 'waist')[2]);
          for (const c of w.contacts) for (let k = 0; k < 3; k++) impulseNs[k] -= c.forceOnAvatarN[k] * w.timestep;
          const turn = rollPitchYaw(w.sim.quat(waist, q))[2] - heading0;
          turnedRad = Math.max(turnedRad, Math.abs(wrapAngle(turn)));
        }
        const fist = `${attack.arm}_hand`;
        out.push({
          attack: attackKey(attack),
          landed: log.touched().some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === fist),
          fell: lowest < FALL_SHARE * z0,
          lowestShare: lowest / z0,
          impulseNs,
          turnedDeg: (turnedRad * 180) / Math.PI,
        });
      } finally {
        w.dispose();
      }
    }
  } finally {
    predictor.dispose();
  }
  return out;
}

/** A study clip's settling time before the punch, s, and how long each attack is watched after it, s. */
const SETTLE_S = 0.6;
const WATCH_S = 2.5;

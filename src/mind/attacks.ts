// The VH's spontaneous attacks (docs/design-notes.md §4.4; original: p = 0.004 per 6 ms step, 200 ms between
// choosing the target and striking, a 0.5 s reach at the user's head or chest, stop on contact above 30 N).
import { hand, type Side } from '../body/roles';
import type { Vec3 } from '../math/vec';
import type { LogEvent } from './events';
import type { MindParams } from './params';
import type { Reactions } from './reactions';
import { attackTarget } from './targets';
import type { MindWorld } from './world-view';

/** The 2005 system's step, the unit of its attack probability, s. */
const ORIGINAL_STEP_S = 0.006;
/**
 * Balance first (ours, issue 23): the VH attacks only from its stance, its chest within this of where the guard has
 * it (horizontally), m, and its waist slower than this (horizontally), m/s. From a stance a step back has left behind, the
 * reach at the user pulled the torque VH forward into a step it fell over.
 */
export const ATTACK_STANCE_M = 0.06;
export const ATTACK_MAX_WAIST_SPEED_MPS = 0.15;

/** Whether the VH stands where it can attack without losing its balance. */
export function attackBalanced(w: MindWorld): boolean {
  const chest = w.bodyPos('vh', 'chest');
  const guard = w.vhTargets.chest.pos;
  const v = w.bodyVel('vh', 'waist');
  return (
    Math.hypot(chest[0] - guard[0], chest[1] - guard[1]) <= ATTACK_STANCE_M &&
    Math.hypot(v[0], v[1]) <= ATTACK_MAX_WAIST_SPEED_MPS
  );
}

export class SpontaneousAttacks {
  private strike: { arm: Side; atS: number; target: Vec3; durationS: number } | undefined;

  constructor(
    private readonly params: MindParams,
    private readonly random: () => number,
    private readonly log: LogEvent,
  ) {}

  reset(): void {
    this.strike = undefined;
  }

  /** Strike a wound-up attack when its time comes, or (nothing else going on) maybe start one. */
  update(w: MindWorld, reactions: Reactions, predicting: boolean): void {
    const t = w.time;
    const p = this.params;
    const state = reactions.state;
    // An attack whose arm went back to wait (it was called off) strikes no more.
    if (this.strike && state[this.strike.arm] === 'wait') this.strike = undefined;
    const strike = this.strike;
    if (strike && t >= strike.atS) {
      this.strike = undefined;
      if (state[strike.arm] === 'attack') {
        const from = w.bodyPos('vh', hand(strike.arm));
        reactions.start(
          strike.arm,
          [{ role: hand(strike.arm), from, to: strike.target, t0: t, tf: t + strike.durationS }],
          t + strike.durationS + p.reachHoldS,
        );
      }
      return;
    }
    if (strike || predicting || state.body !== 'wait' || state.left === 'attack' || state.right === 'attack') return;
    if (!attackBalanced(w)) return;
    const perStep = 1 - Math.pow(1 - p.attackProbabilityPer6ms, w.timestep / ORIGINAL_STEP_S);
    if (this.random() >= perStep) return;
    const arm: Side = this.random() < 0.5 ? 'left' : 'right';
    if (state[arm] !== 'wait') return;
    reactions.fire({ kind: 'attack', arm });
    const target = attackTarget(
      w.bodyPos('vh', hand(arm)),
      w.bodyPos('avatar', 'head'),
      w.bodyPos('avatar', 'chest'),
      p.attackSwitchProbability,
      p.attackTargetJitterM,
      this.random,
    );
    const durationS = p.attackDurationS + (2 * this.random() - 1) * p.attackDurationJitterS;
    this.strike = { arm, atS: t + p.attackWindupS, target: target.pos, durationS };
    reactions.start(arm, [], Infinity);
    this.log({ t, kind: 'attack', arm, region: target.region, strikeS: t + p.attackWindupS });
  }
}

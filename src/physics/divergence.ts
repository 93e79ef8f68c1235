// Telling that MuJoCo reset a diverging state during a step, which it does silently: it resets the data to t = 0
// when positions, velocities (in mj_step1) or accelerations (in mj_step2) blow up, and then integrates once, to Δt.
import type { MjData, MjWarningStatVec } from '@mujoco/mujoco';
import type { Mujoco } from './load-mujoco';

/** MuJoCo reset a diverging state (bad accelerations, positions or velocities) at Sim time timeS. */
export class DivergenceError extends Error {
  constructor(readonly timeS: number) {
    super(`the simulation diverged at t=${timeS.toFixed(3)} s; MuJoCo reset it`);
  }
}

/**
 * A step from t > 0 that was reset ends where it started or earlier, which costs nothing to check. A step from
 * t = 0 ends at Δt either way: there the warning counters (cleared before it; each read costs microseconds, too
 * much for every step) tell.
 */
export class DivergenceWatch {
  /** mjData's warning counters, live (writes reach MuJoCo); an element read from it is a copy to delete. */
  private readonly warnings: MjWarningStatVec;
  /** The counters MuJoCo bumps when it resets a diverging state: bad positions, velocities, accelerations. */
  private readonly resetWarnings: number[];
  /** The time before this step's mj_step1: a reset there (bad positions or velocities) also takes time back. */
  private stepStartS = 0;

  constructor(
    private readonly mj: Mujoco,
    data: MjData,
  ) {
    // Taken once and never deleted: the handle is mjData's own vector, which delete() would free.
    this.warnings = data.warning;
    const w = mj.mjtWarning;
    this.resetWarnings = [w.mjWARN_BADQPOS.value, w.mjWARN_BADQVEL.value, w.mjWARN_BADQACC.value];
  }

  /** Before mj_step1, at the step's start time. */
  begin(timeS: number): void {
    this.stepStartS = timeS;
    if (timeS === 0) this.clearResetWarnings();
  }

  /** After mj_step2, at the step's end time: throws DivergenceError if MuJoCo reset the state. */
  check(timeS: number): void {
    const before = this.stepStartS;
    if (timeS <= before || (before === 0 && this.resetWarningCount() > 0)) throw new DivergenceError(before);
  }

  private clearResetWarnings(): void {
    const zero = new this.mj.MjWarningStat();
    for (const k of this.resetWarnings) this.warnings.set(k, zero);
    zero.delete();
  }

  private resetWarningCount(): number {
    let n = 0;
    for (const k of this.resetWarnings) {
      const stat = this.warnings.get(k);
      n += stat?.number ?? 0;
      stat?.delete();
    }
    return n;
  }
}

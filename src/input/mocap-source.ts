// Motion capture as an input source: each hand replays a real punch, retargeted onto the avatar
// (bvh-punch.ts), at Sim α's rate through the cubic between the take's frames; otherwise it holds its guard.
import type { Side } from '../body/roles';
import { retargetedAt, type RetargetedPunch } from './bvh-punch';
import type { HandTarget, InputSource } from './source';

interface Run {
  punch: RetargetedPunch;
  startS: number;
}

export class MocapSource implements InputSource {
  readonly name = 'motion capture';
  private runs: Partial<Record<Side, Run>> = {};

  /** Replay a punch with its hand from simulation time startS (replacing one that hand is replaying). */
  throwPunch(punch: RetargetedPunch, startS: number): void {
    this.runs[punch.hand] = { punch, startS };
  }

  /** Both hands back to guard. */
  clear(): void {
    this.runs = {};
  }

  /** Before its start and after its end (or when time went back, a reset) a hand holds its guard. */
  handTarget(hand: Side, t: number): HandTarget | undefined {
    const r = this.runs[hand];
    if (!r || t < r.startS || t > r.startS + r.punch.durationS) return undefined;
    return retargetedAt(r.punch, t - r.startS);
  }
}

// Where the VH stands (ours, issue 23): its head and chest in the guard stance, carried along with the body as it
// drifts or steps away, but not by a dodge. The chest's horizontal offset from where it first stood is followed
// slowly (an exponential average over STANCE_FOLLOW_S): a dodge of 0.2–0.3 s moves the stance a little and comes back,
// a step that moves the body for good is followed within a second. Judged against where the VH first stood, a VH that
// had stepped 0.3 m away was never predicted to be hit: the reach model aimed every punch at empty air.
import { add, type Vec3 } from '../math/vec';
import type { ThreatTarget } from '../mind/trigger';

export type StanceTargets = Record<'head' | 'chest', ThreatTarget>;

/** The time constant of the stance's following of the chest, s. */
export const STANCE_FOLLOW_S = 1;

export class Stance {
  /** The chest's followed horizontal offset from its guard position, m. */
  private offset: Vec3 = [0, 0, 0];
  private current: StanceTargets;

  constructor(private readonly guard: StanceTargets) {
    this.current = guard;
  }

  /** The head and chest targets where the VH stands now. */
  get targets(): StanceTargets {
    return this.current;
  }

  /** After a step of dtS: follow the chest (world position) a step further. */
  follow(chest: Vec3, dtS: number): void {
    const k = Math.min(1, dtS / STANCE_FOLLOW_S);
    const g = this.guard.chest.pos;
    for (const i of [0, 1]) this.offset[i] += k * (chest[i] - g[i] - this.offset[i]);
    this.current = {
      head: { ...this.guard.head, pos: add(this.guard.head.pos, this.offset) },
      chest: { ...this.guard.chest, pos: add(this.guard.chest.pos, this.offset) },
    };
  }

  /** The chest in the guard stance it was reset to. */
  get guardChest(): Vec3 {
    return this.guard.chest.pos;
  }

  reset(): void {
    this.offset = [0, 0, 0];
    this.current = this.guard;
  }
}

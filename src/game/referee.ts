// The referee of a round: it keeps the score (score.ts's rules), names each touch as it begins, and says which
// user punches the VH stopped (a fist that meets it at PUNCH_STOP_CONTACT_N or more). Each VH attack counts once as
// it begins, and once more if it lands, however many times its fist touches you.
import { SIDES, type Role, type Side } from '../body/roles';
import { PUNCH_STOP_CONTACT_N, type Punch } from '../input/punch';
import type { HumanContact } from '../physics/sim';
import { EMPTY_SCORE, punchOutcome, touchOf, userFistOf, vhFistOf, type Score, type Touch } from './score';

export class Referee {
  /** The round's score (rvh.score()); a reset of the humans keeps it. */
  score: Score = { ...EMPTY_SCORE };
  /** Each touch that has just begun (the page flashes and plays it). */
  onTouch: (t: Touch) => void = () => {};
  /** The VH bodies each running user punch's fist has touched. */
  private readonly punchTouches = new Map<Punch, Set<Role>>();
  /** The body pairs touching after the last step (a touch begins when its pair was not). */
  private touching = new Set<string>();
  /** Each VH arm's running attack, and whether it has landed yet. */
  private readonly vhAttack: Record<Side, { landed: boolean } | undefined> = { left: undefined, right: undefined };

  /** A user punch starts: it will count once, when it ends. */
  started(p: Punch): void {
    this.punchTouches.set(p, new Set());
  }

  /** A running punch goes on as another (stopped by the VH): the touches so far carry over. */
  replaced(p: Punch, by: Punch): void {
    this.punchTouches.set(by, this.punchTouches.get(p) ?? new Set());
    this.punchTouches.delete(p);
  }

  /** A punch that ends (or is replaced by a new one of its hand) counts as landed, blocked or dodged. */
  ended(p: Punch): void {
    const touched = this.punchTouches.get(p);
    if (!touched) return;
    this.punchTouches.delete(p);
    this.score[punchOutcome(touched)]++;
  }

  /** The VH's arms that attack this step (its mind's state): an attack counts once, as it begins. */
  vhAttacking(attacking: (arm: Side) => boolean): void {
    for (const arm of SIDES) {
      if (!attacking(arm)) this.vhAttack[arm] = undefined;
      else if (!this.vhAttack[arm]) {
        this.vhAttack[arm] = { landed: false };
        this.score.vhAttacks++;
      }
    }
  }

  /** One step's contacts: touches that begin, the VH bodies each running punch's fist met; the punches stopped. */
  contacts(contacts: readonly HumanContact[], running: readonly Punch[]): Set<Punch> {
    const now = new Set<string>();
    const stopped = new Set<Punch>();
    for (const c of contacts) {
      const key = `${c.vhRole}|${c.avatarRole}`;
      now.add(key);
      const side = userFistOf(c);
      const punch = side && running.find((p) => p.hand === side);
      if (punch) {
        this.punchTouches.get(punch)?.add(c.vhRole);
        if (c.normalForceN >= PUNCH_STOP_CONTACT_N) stopped.add(punch);
      }
      const touch = this.touching.has(key) ? undefined : touchOf(c, (arm) => this.vhAttack[arm] !== undefined);
      if (!touch) continue;
      const fist = touch.kind === 'on you' ? vhFistOf(c) : undefined;
      const attack = fist && this.vhAttack[fist];
      if (attack && !attack.landed) {
        attack.landed = true;
        this.score.landedOnYou++;
      }
      this.score.feedback++;
      this.onTouch(touch);
    }
    this.touching = now;
    return stopped;
  }

  /** The humans were reset: running punches are forgotten (uncounted), and every pair is apart. */
  humansReset(): void {
    this.punchTouches.clear();
    this.touching.clear();
    this.vhAttack.left = this.vhAttack.right = undefined;
  }

  resetScore(): void {
    this.score = { ...EMPTY_SCORE };
  }
}

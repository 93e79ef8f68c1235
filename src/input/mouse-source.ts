// The mouse input source (the built-in default): the active hand follows the pointer in a plane in front
// of the avatar, the wheel moves that plane nearer or farther, a key or button switches hands, and a click
// throws a fast punch at the point under the cursor (the punch itself is run by Sim α).
import type { Side } from '../body/roles';
import { durationForPeakSpeed, minimumJerk } from '../math/min-jerk';
import { add, dist, scale, sub, type Vec3 } from '../math/vec';
import type { HandTarget, InputSource } from './source';

/**
 * The hand goes to a new pointer point as an arm would: a minimum-jerk move at this peak speed, m/s. A pointer
 * jumps; a hand does not, and the mind fits the hand's path (a jump looked like a punch's start).
 */
export const MOUSE_HAND_PEAK_SPEED_MPS = 2.5;
/** The shortest such move, s. */
export const MOUSE_HAND_MIN_MOVE_S = 0.05;

interface HandMove {
  from: Vec3;
  to: Vec3;
  t0: number;
  tf: number;
}

export interface MouseGeometry {
  /** Avatar pelvis x (it faces −x), m. */
  avatarX: number;
  /** Avatar shoulders, world, for the reach limit. */
  shoulders: Record<Side, Vec3>;
  /** Farthest a hand centre can be from its shoulder, m. */
  reachM: number;
  /** The avatar's guard hands, world: where a hand's first move starts. */
  guardHands: Record<Side, Vec3>;
}

export class MouseSource implements InputSource {
  readonly name = 'mouse';
  private targets: Partial<Record<Side, Vec3>> = {};
  private moves: Partial<Record<Side, HandMove>> = {};

  constructor(
    private geom: MouseGeometry,
    public activeHand: Side,
    public depthM: number,
  ) {}

  setGeometry(g: MouseGeometry): void {
    this.geom = g;
    this.targets = {};
    this.moves = {};
  }

  /** Where a pointer ray meets the hand plane, limited to what the active arm can reach; undefined if it misses. */
  planePoint(origin: Vec3, dir: Vec3): Vec3 | undefined {
    const planeX = this.geom.avatarX - this.depthM;
    if (Math.abs(dir[0]) < 1e-9) return undefined;
    const s = (planeX - origin[0]) / dir[0];
    if (s <= 0) return undefined;
    return this.withinReach(add(origin, scale(dir, s)), this.activeHand);
  }

  withinReach(p: Vec3, hand: Side): Vec3 {
    const sh = this.geom.shoulders[hand];
    const d = dist(p, sh);
    return d <= this.geom.reachM ? p : add(sh, scale(sub(p, sh), this.geom.reachM / d));
  }

  /** A pointer move: the active hand's target becomes the point on the hand plane under the pointer. */
  pointerMoved(origin: Vec3, dir: Vec3): void {
    const p = this.planePoint(origin, dir);
    if (p) this.targets[this.activeHand] = p;
  }

  switchHand(): Side {
    this.activeHand = this.activeHand === 'left' ? 'right' : 'left';
    return this.activeHand;
  }

  /** The wheel: positive = farther from the avatar, clamped to [0.1, 0.8] m. */
  changeDepth(deltaM: number): number {
    this.depthM = Math.min(0.8, Math.max(0.1, this.depthM + deltaM));
    const t = this.targets[this.activeHand];
    if (t)
      this.targets[this.activeHand] = this.withinReach([this.geom.avatarX - this.depthM, t[1], t[2]], this.activeHand);
    return this.depthM;
  }

  /** Both hands back to guard (e.g. the pointer left the view). */
  release(): void {
    this.targets = {};
  }

  /** The hand on its way to the pointer's point (a new move from where it is whenever the point changes). */
  handTarget(hand: Side, t: number): HandTarget | undefined {
    const goal = this.targets[hand];
    if (!goal) {
      this.moves[hand] = undefined;
      return undefined;
    }
    let m = this.moves[hand];
    // Time went back (a reset): the hand starts again from its guard.
    const from = !m || t < m.t0 ? this.geom.guardHands[hand] : m.to === goal ? undefined : this.at(m, t).pos;
    if (from) {
      const moveS = Math.max(MOUSE_HAND_MIN_MOVE_S, durationForPeakSpeed(dist(from, goal), MOUSE_HAND_PEAK_SPEED_MPS));
      m = { from, to: goal, t0: t, tf: t + moveS };
      this.moves[hand] = m;
    }
    return this.at(m!, t);
  }

  private at(m: HandMove, t: number): HandTarget {
    return minimumJerk(m.from, m.to, m.t0, m.tf, t);
  }
}

// The mouse input source (the built-in default): the active hand follows the pointer in a plane in front
// of the avatar, the wheel moves that plane nearer or farther, a key or button switches hands, and a click
// throws a fast punch at the point under the cursor (the punch itself is run by Sim α).
import { SIDES, type Side } from '../body/roles';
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
  /** The VH's chest x (it faces +x, the avatar): the distance a click off the VH punches to, m. */
  vhX: number;
  /** Avatar shoulders, world, for the reach limit. */
  shoulders: Record<Side, Vec3>;
  /** Farthest a hand centre can be from its shoulder, m. */
  reachM: number;
  /** The avatar's guard hands, world: where a hand's first move starts. */
  guardHands: Record<Side, Vec3>;
}

/** The settings the mouse reads (held by the settings, not here). */
export interface MousePrefs {
  activeHand: Side;
  /** The hand plane's distance in front of the avatar, m. */
  mouseDepthM: number;
}

/** The hand plane's nearest and farthest, m. */
export const MOUSE_DEPTH_RANGE_M = { min: 0.1, max: 0.8 } as const;

export class MouseSource implements InputSource {
  readonly name = 'mouse';
  private targets: Partial<Record<Side, Vec3>> = {};
  private moves: Partial<Record<Side, HandMove>> = {};

  constructor(
    private geom: MouseGeometry,
    private readonly prefs: () => MousePrefs,
  ) {}

  get activeHand(): Side {
    return this.prefs().activeHand;
  }
  get depthM(): number {
    return this.prefs().mouseDepthM;
  }

  setGeometry(g: MouseGeometry): void {
    this.geom = g;
    this.targets = {};
    this.moves = {};
  }

  /** Where a pointer ray meets the hand plane, limited to what the active arm can reach; undefined if it misses. */
  planePoint(origin: Vec3, dir: Vec3): Vec3 | undefined {
    return this.rayAtX(origin, dir, this.geom.avatarX - this.depthM);
  }

  /** Where a pointer ray reaches the VH's distance, limited to what the active arm can reach: a click off the VH
   * punches there. Undefined if the ray never gets there. */
  vhDistancePoint(origin: Vec3, dir: Vec3): Vec3 | undefined {
    return this.rayAtX(origin, dir, this.geom.vhX);
  }

  private rayAtX(origin: Vec3, dir: Vec3, planeX: number): Vec3 | undefined {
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

  /** The hand the H key switches to. */
  otherHand(): Side {
    return this.activeHand === 'left' ? 'right' : 'left';
  }

  /** The wheel: the depth a move of deltaM asks for (positive = farther from the avatar), within the range. */
  depthAfter(deltaM: number): number {
    return Math.min(MOUSE_DEPTH_RANGE_M.max, Math.max(MOUSE_DEPTH_RANGE_M.min, this.depthM + deltaM));
  }

  /** The depth setting changed: the active hand's target moves onto the new plane. */
  depthChanged(): void {
    const t = this.targets[this.activeHand];
    if (t)
      this.targets[this.activeHand] = this.withinReach([this.geom.avatarX - this.depthM, t[1], t[2]], this.activeHand);
  }

  /** Both hands back to guard (e.g. the pointer left the view). */
  release(): void {
    this.targets = {};
  }

  /** Sim α's step at time t begins: a hand whose point changed starts a new move from where it is. */
  update(t: number): void {
    for (const hand of SIDES) {
      const goal = this.targets[hand];
      const m = this.moves[hand];
      if (!goal) {
        this.moves[hand] = undefined;
        continue;
      }
      // Time went back (a reset): the hand starts again from its guard.
      const from = !m || t < m.t0 ? this.geom.guardHands[hand] : m.to === goal ? undefined : this.at(m, t).pos;
      if (!from) continue;
      const moveS = Math.max(MOUSE_HAND_MIN_MOVE_S, durationForPeakSpeed(dist(from, goal), MOUSE_HAND_PEAK_SPEED_MPS));
      this.moves[hand] = { from, to: goal, t0: t, tf: t + moveS };
    }
  }

  /** The hand on its way to the pointer's point, as of the last update. */
  handTarget(hand: Side, t: number): HandTarget | undefined {
    const m = this.moves[hand];
    return m && this.at(m, t);
  }

  private at(m: HandMove, t: number): HandTarget {
    return minimumJerk(m.from, m.to, m.t0, m.tf, t);
  }
}

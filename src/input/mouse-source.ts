// The mouse input source (the built-in default): the active hand follows the pointer in a plane in front
// of the avatar, the wheel moves that plane nearer or farther, a key or button switches hands, and a click
// throws a fast punch at the point under the cursor (the punch itself is run by Sim α).
import type { Side } from '../body/roles';
import { add, dist, scale, sub, type Vec3 } from '../math/vec';
import type { HandTarget, InputSource } from './source';

export interface MouseGeometry {
  /** Avatar pelvis x (it faces −x), m. */
  avatarX: number;
  /** Avatar shoulders, world, for the reach limit. */
  shoulders: Record<Side, Vec3>;
  /** Farthest a hand centre can be from its shoulder, m. */
  reachM: number;
}

export class MouseSource implements InputSource {
  readonly name = 'mouse';
  private targets: Partial<Record<Side, Vec3>> = {};

  constructor(
    private geom: MouseGeometry,
    public activeHand: Side,
    public depthM: number,
  ) {}

  setGeometry(g: MouseGeometry): void {
    this.geom = g;
    this.targets = {};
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

  handTarget(hand: Side): HandTarget | undefined {
    const p = this.targets[hand];
    return p ? { pos: p, vel: [0, 0, 0] } : undefined;
  }
}

// The VH's balance step (issue 12): when its capture point (linear inverted pendulum: x + ẋ/ω, ω = √(g/h)) leaves
// the support polygon of its feet, no ankle or hip strategy can stop it, so one foot steps to where the capture
// point will be when it lands. Pure functions of the feet and the centre of mass; the torque controller holds the
// step's state and drives the legs.
import { clamp, type Vec3 } from '../math/vec';

/** A foot on the floor, as the support polygon sees it: its ankle joint and its sole's extent in its frame. */
export interface FootPrint {
  /** The ankle joint (the foot's frame origin), world, m. */
  ankle: Vec3;
  /** Yaw of the foot, rad. */
  yawRad: number;
}

/** The sole's extent from the ankle joint, in the foot's frame, m. */
export interface SoleExtent {
  heelM: number;
  toeM: number;
  halfWidthM: number;
}

type P2 = [number, number];

export function capturePoint(com: ArrayLike<number>, comVel: ArrayLike<number>, omega: number): P2 {
  return [com[0] + comVel[0] / omega, com[1] + comVel[1] / omega];
}

/** The pendulum's natural frequency for a centre of mass `heightM` above the floor, rad/s. */
export function pendulumOmega(gravityMps2: number, heightM: number): number {
  return Math.sqrt(gravityMps2 / Math.max(heightM, 0.1));
}

function corners(f: FootPrint, s: SoleExtent): P2[] {
  const c = Math.cos(f.yawRad);
  const n = Math.sin(f.yawRad);
  return [
    [s.toeM, s.halfWidthM],
    [s.toeM, -s.halfWidthM],
    [-s.heelM, -s.halfWidthM],
    [-s.heelM, s.halfWidthM],
  ].map(([x, y]) => [f.ankle[0] + c * x - n * y, f.ankle[1] + n * x + c * y]);
}

/** The point of a sole nearest a point: where the stance foot's centre of pressure goes to slow the body down. */
export function nearestOnSole(point: P2, f: FootPrint, s: SoleExtent): P2 {
  const c = Math.cos(f.yawRad);
  const n = Math.sin(f.yawRad);
  const dx = point[0] - f.ankle[0];
  const dy = point[1] - f.ankle[1];
  const x = clamp(c * dx + n * dy, -s.heelM, s.toeM);
  const y = clamp(-n * dx + c * dy, -s.halfWidthM, s.halfWidthM);
  return [f.ankle[0] + c * x - n * y, f.ankle[1] + n * x + c * y];
}

/** The sole's centre, between heel and toe under the ankle's line, m. */
export function soleCentre(f: FootPrint, s: SoleExtent): P2 {
  const off = (s.toeM - s.heelM) / 2;
  return [f.ankle[0] + off * Math.cos(f.yawRad), f.ankle[1] + off * Math.sin(f.yawRad)];
}

/**
 * Where a landed step holds the centre of mass: the point nearest the capture point on the line between the two
 * soles' centres, the middle of the new support. The capture point itself, where the step caught the body, may be at
 * the support's edge (the body still moved sideways while the foot was in the air), and the ankles cannot hold it there.
 */
export function betweenSoles(cp: P2, feet: readonly [FootPrint, FootPrint], s: SoleExtent): P2 {
  const [a, b] = feet.map((f) => soleCentre(f, s));
  const ex = b[0] - a[0];
  const ey = b[1] - a[1];
  const t = clamp(((cp[0] - a[0]) * ex + (cp[1] - a[1]) * ey) / (ex * ex + ey * ey || 1), 0, 1);
  return [a[0] + t * ex, a[1] + t * ey];
}

/**
 * How two feet carry a centre of pressure: the share of the weight on the left foot, at least `least` on each, and
 * each foot's own centre of pressure on its sole, together nearest `cop`, and each as near its sole's centre as that
 * allows (the foot does not roll onto an edge it need not). Of the shares that reach it, the one nearest
 * `preferShare`. A staggered stance reaches forwards through the front foot's toes only with the weight on that foot,
 * and sideways only with it on the foot on that side: one share for the whole line between the soles did neither.
 */
export function shareCop(
  cop: P2,
  feet: readonly [FootPrint, FootPrint],
  sole: SoleExtent,
  least: number,
  preferShare: number,
): { leftShare: number; points: [P2, P2] } {
  const [cl, cr] = feet.map((f) => soleCentre(f, sole));
  // For one share: from the points nearest the soles' centres that carry it, each foot's point in turn, given the
  // other's.
  const carry = (w: number) => {
    const k = 1 / (w * w + (1 - w) * (1 - w));
    const miss = [0, 1].map((i) => k * (cop[i] - w * cl[i] - (1 - w) * cr[i]));
    let l = nearestOnSole([cl[0] + w * miss[0], cl[1] + w * miss[1]], feet[0], sole);
    let r = nearestOnSole([cr[0] + (1 - w) * miss[0], cr[1] + (1 - w) * miss[1]], feet[1], sole);
    for (let i = 0; i < SHARE_ITERATIONS; i++) {
      l = nearestOnSole([(cop[0] - (1 - w) * r[0]) / w, (cop[1] - (1 - w) * r[1]) / w], feet[0], sole);
      r = nearestOnSole([(cop[0] - w * l[0]) / (1 - w), (cop[1] - w * l[1]) / (1 - w)], feet[1], sole);
    }
    const errorM = Math.hypot(w * l[0] + (1 - w) * r[0] - cop[0], w * l[1] + (1 - w) * r[1] - cop[1]);
    return { leftShare: w, points: [l, r] as [P2, P2], errorM };
  };
  // The preferred share is the nearest feasible one: if it reaches the centre of pressure, no other is chosen.
  let best = carry(clamp(preferShare, least, 1 - least));
  if (best.errorM < SHARE_TOLERANCE_M) return best;
  for (let i = 0; i <= SHARE_STEPS; i++) {
    const c = carry(least + ((1 - 2 * least) * i) / SHARE_STEPS);
    const nearer = Math.abs(c.leftShare - preferShare) < Math.abs(best.leftShare - preferShare);
    if (c.errorM < best.errorM - SHARE_TOLERANCE_M || (c.errorM < best.errorM + SHARE_TOLERANCE_M && nearer)) best = c;
  }
  return best;
}
const SHARE_STEPS = 20;
const SHARE_ITERATIONS = 6;
/** Centres of pressure this near are as good, m. */
const SHARE_TOLERANCE_M = 0.002;

/** Convex hull, counter-clockwise (Andrew's monotone chain). */
function hull(points: P2[]): P2[] {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const turn = (o: P2, a: P2, b: P2) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (pts: P2[]) => {
    const out: P2[] = [];
    for (const q of pts) {
      while (out.length >= 2 && turn(out[out.length - 2], out[out.length - 1], q) <= 0) out.pop();
      out.push(q);
    }
    out.pop();
    return out;
  };
  return [...half(p), ...half([...p].reverse())];
}

/** How far a point lies outside the support polygon of the feet, m (negative: inside, by that much). */
export function outsideSupportM(point: P2, feet: readonly FootPrint[], sole: SoleExtent): number {
  const h = hull(feet.flatMap((f) => corners(f, sole)));
  let worst = -Infinity;
  for (let i = 0; i < h.length; i++) {
    const a = h[i];
    const b = h[(i + 1) % h.length];
    const ex = b[0] - a[0];
    const ey = b[1] - a[1];
    const len = Math.hypot(ex, ey) || 1;
    // Counter-clockwise: the outward normal is (ey, −ex).
    worst = Math.max(worst, ((point[0] - a[0]) * ey - (point[1] - a[1]) * ex) / len);
  }
  return worst;
}

/**
 * The foot that steps: the one further from under the centre of mass (it bears less), so a VH that just landed does
 * not lift the foot it fell onto; with both as near, the one on the side the body falls to, or the trailing one.
 */
export function swingFootFor(cp: P2, com: ArrayLike<number>, feet: readonly [FootPrint, FootPrint]): 0 | 1 {
  const [l, r] = feet.map((f) => f.ankle);
  const fromCom = (a: Vec3) => Math.hypot(a[0] - com[0], a[1] - com[1]);
  const unloaded = fromCom(l) - fromCom(r);
  if (Math.abs(unloaded) > UNLOADED_M) return unloaded > 0 ? 0 : 1;
  const mid: P2 = [(l[0] + r[0]) / 2, (l[1] + r[1]) / 2];
  // The feet's left-right axis (left foot minus right foot), so "the side it falls to" holds whatever the yaw.
  const ax = l[0] - r[0];
  const ay = l[1] - r[1];
  const len = Math.hypot(ax, ay) || 1;
  const side = ((cp[0] - mid[0]) * ax + (cp[1] - mid[1]) * ay) / len;
  if (Math.abs(side) > SIDEWAYS_M) return side > 0 ? 0 : 1;
  // Falling back or forwards, the trailing foot steps (further back, or through).
  return l[0] < r[0] ? 0 : 1;
}

/** One foot this much further than the other from under the centre of mass is the one that steps, m. */
const UNLOADED_M = 0.04;
/** A capture point this far to one side of the feet's middle makes the step a sideways one, m. */
const SIDEWAYS_M = 0.05;

export interface StepGeometry {
  /** The least distance between the feet's ankles sideways, so the legs do not cross or collide, m. */
  minWidthM: number;
  /** The longest step from the stance foot's ankle, m. */
  maxLengthM: number;
  /** How far beyond the capture point the stepping sole's centre lands, away from the stance foot, m. */
  beyondM: number;
  /** How far outwards of the capture point the stepping sole's centre lands sideways, m. */
  sideBeyondM: number;
}

/**
 * Where the stepping foot's ankle lands: its sole's centre beyond where the capture point will be, at least the
 * legs' width from the stance foot sideways, within a step's length of it. The capture point runs away from the
 * stance foot's centre of pressure as e^(ωt) while the foot is in the air.
 */
export function landingAnkle(
  cp: P2,
  stance: FootPrint,
  stanceCop: P2,
  swing: 0 | 1,
  sole: SoleExtent,
  geom: StepGeometry,
  omega: number,
  remainingS: number,
): P2 {
  const grow = Math.exp(omega * Math.max(remainingS, 0));
  const future: P2 = [stanceCop[0] + (cp[0] - stanceCop[0]) * grow, stanceCop[1] + (cp[1] - stanceCop[1]) * grow];
  const dx = future[0] - stance.ankle[0];
  const dy = future[1] - stance.ankle[1];
  const d = Math.hypot(dx, dy) || 1;
  const soleCentreM = (sole.toeM - sole.heelM) / 2;
  let x = future[0] + (geom.beyondM * dx) / d - soleCentreM;
  const outwards = swing === 0 ? 1 : -1;
  // Sideways the sole goes outwards past the capture point, so the point ends on its inner half.
  let y = future[1] + outwards * geom.sideBeyondM;
  if (outwards * (y - stance.ankle[1]) < geom.minWidthM) y = stance.ankle[1] + outwards * geom.minWidthM;
  const lx = x - stance.ankle[0];
  const ly = y - stance.ankle[1];
  const l = Math.hypot(lx, ly);
  if (l > geom.maxLengthM) {
    x = stance.ankle[0] + (lx * geom.maxLengthM) / l;
    y = stance.ankle[1] + (ly * geom.maxLengthM) / l;
  }
  return [x, y];
}

/** The swing foot's ankle on its way: minimum-jerk over the floor, lifted by `liftM` on a half sine. */
export function swingAnkle(from: Vec3, to: Vec3, liftM: number, share: number): Vec3 {
  const s = clamp(share, 0, 1);
  const m = s * s * s * (10 - 15 * s + 6 * s * s);
  return [from[0] + m * (to[0] - from[0]), from[1] + m * (to[1] - from[1]), to[2] + liftM * Math.sin(Math.PI * s)];
}

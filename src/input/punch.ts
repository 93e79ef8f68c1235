// A scripted punch: out to a world point, arriving after `duration`, then minimum-jerk back home.
// The way out follows a path in the minimum-jerk phase s(τ) = 10τ³ − 15τ⁴ + 6τ⁵: a straight line, or for
// hooks and uppercuts a quadratic Bézier through a control point, so the timing along the curve stays
// minimum-jerk. A feint runs the phase only to a share of the path; a retargeted punch leaves its path
// half-way on a minimum-jerk move from its current position, velocity and acceleration to a new target.
import type { Side } from '../body/roles';
import { durationForPeakSpeed, minimumJerk } from '../math/min-jerk';
import { add, dist, norm, scale, sub, type Vec3 } from '../math/vec';
import type { HandTarget } from './source';

export type PunchShape = 'straight' | 'hook' | 'uppercut';

/** Change of target when the phase reaches a share of the path (e.g. 0.5: half-way). */
export interface PunchRetarget {
  atShare: number;
  target: Vec3;
}

export interface Punch {
  hand: Side;
  from: Vec3;
  target: Vec3;
  /** Where the hand returns to (its guard position). */
  home: Vec3;
  startS: number;
  durationS: number;
  returnS: number;
  /** Default 'straight'. */
  shape?: PunchShape;
  /** The Bézier control point of a curved path (the path does not pass through it); default from the shape. */
  via?: Vec3;
  /** A feint: the hand stops at this share of the path (at start + duration) and goes back home. */
  feintShare?: number;
  retarget?: PunchRetarget;
  /** Where and when the other human stopped the fist (punchStopped): its way out ended there. */
  stopped?: { atS: number; pos: Vec3 };
}

/** Default time to bring the fist back to guard, s. */
export const PUNCH_RETURN_S = 0.35;

/** Default control-point offset of hooks and uppercuts, as a share of the from → target distance. */
export const DEFAULT_BEND_SHARE = 0.5;

export function punchEndS(p: Punch): number {
  return (p.stopped?.atS ?? p.startS + p.durationS) + p.returnS;
}

/**
 * A fist that meets the other human this hard on its way out is stopped (the original's VH attacks stopped on a contact
 * above 30 N): it goes home from there, as a real punch does, instead of pressing on to its target at the hand's full
 * force (54–57 N·s into a block that holds, twice a strong boxer's punch), N.
 */
export const PUNCH_STOP_CONTACT_N = 30;

/**
 * The punch, its fist stopped at `pos` at atS: it goes home from there over its return time. Unchanged when it was
 * already stopped, or is past its way out.
 */
export function punchStopped(p: Punch, atS: number, pos: Vec3): Punch {
  if (p.stopped || atS < p.startS || atS >= p.startS + p.durationS) return p;
  return { ...p, stopped: { atS, pos: [...pos] } };
}

/**
 * The control point of a shape's path. A hook swings out on the punching hand's side and comes in from
 * there; the side is taken from the punch direction (left of it is up × direction), so no body frame is
 * needed. An uppercut dips below the straight line and comes up into the target.
 */
export function shapeVia(
  shape: PunchShape,
  hand: Side,
  from: Vec3,
  target: Vec3,
  bendShare = DEFAULT_BEND_SHARE,
): Vec3 {
  const chord = sub(target, from);
  const mid = add(from, scale(chord, 0.5));
  const reachM = norm(chord);
  if (shape === 'straight') return mid;
  if (shape === 'uppercut') return add(mid, [0, 0, -bendShare * reachM]);
  const left: Vec3 = [-chord[1], chord[0], 0]; // up × chord
  const leftNorm = norm(left);
  // A punch straight up or down has no horizontal direction: it bends along the world's y instead.
  const side: Vec3 = leftNorm > 1e-9 ? scale(left, 1 / leftNorm) : [0, 1, 0];
  return add(mid, scale(side, (hand === 'left' ? 1 : -1) * bendShare * reachM));
}

/** A point on the path with its first and second derivatives in the path phase s. */
interface PathPoint {
  pos: Vec3;
  d1: Vec3;
  d2: Vec3;
}

/** B(s) = (1 − s)² a + 2 s (1 − s) c + s² b; a line when there is no control point. */
function pathAt(a: Vec3, b: Vec3, c: Vec3 | undefined, s: number): PathPoint {
  if (!c) return { pos: add(a, scale(sub(b, a), s)), d1: sub(b, a), d2: [0, 0, 0] };
  const u = 1 - s;
  const pos = add(add(scale(a, u * u), scale(c, 2 * s * u)), scale(b, s * s));
  const d1 = add(scale(sub(c, a), 2 * u), scale(sub(b, c), 2 * s));
  const d2 = scale(add(sub(b, scale(c, 2)), a), 2);
  return { pos, d1, d2 };
}

/** The minimum-jerk phase and its first two time derivatives at t on [t0, t0 + T], held at the ends. */
function phaseAt(t0: number, T: number, t: number): { s: number; ds: number; dds: number } {
  const tau = Math.min(Math.max((t - t0) / T, 0), 1);
  const s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  const ds = (30 * tau * tau * (1 - tau) * (1 - tau)) / T;
  const dds = (60 * tau * (1 - tau) * (1 - 2 * tau)) / (T * T);
  return { s, ds, dds };
}

/** The control point the punch's path uses, or undefined for a straight line. */
function punchVia(p: Punch): Vec3 | undefined {
  if (p.via) return p.via;
  return p.shape && p.shape !== 'straight' ? shapeVia(p.shape, p.hand, p.from, p.target) : undefined;
}

/** Normalised time at which the minimum-jerk phase reaches share (bisection: s(τ) is monotonic). */
function tauAtPhase(share: number): number {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 60; i++) {
    const mid = (lo + hi) / 2;
    if (phaseAt(0, 1, mid).s < share) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

interface Kinematics {
  pos: Vec3;
  vel: Vec3;
  acc: Vec3;
}

/** On the path, with the phase scaled to end at `share` of it (1 for a full punch, less for a feint). */
function onPath(p: Punch, via: Vec3 | undefined, share: number, t: number): Kinematics {
  const ph = phaseAt(p.startS, p.durationS, t);
  const q = pathAt(p.from, p.target, via, share * ph.s);
  const ds = share * ph.ds;
  const dds = share * ph.dds;
  return { pos: q.pos, vel: scale(q.d1, ds), acc: add(scale(q.d2, ds * ds), scale(q.d1, dds)) };
}

/**
 * The minimum-jerk move from a moving state (x0, v0, a0) to rest at xf over D seconds: the quintic with
 * those six boundary conditions (Flash & Hogan's solution for non-zero initial velocity and acceleration).
 */
function quinticTo(start: Kinematics, xf: Vec3, D: number, u: number): { pos: Vec3; vel: Vec3 } {
  const tau = Math.min(Math.max(u / D, 0), 1);
  const pos: Vec3 = [0, 0, 0];
  const vel: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const c1 = start.vel[i] * D;
    const c2 = (start.acc[i] * D * D) / 2;
    const h = xf[i] - start.pos[i] - c1 - c2;
    const g = -(c1 + 2 * c2);
    const k = -2 * c2;
    const c3 = 10 * h - 4 * g + k / 2;
    const c4 = -15 * h + 7 * g - k;
    const c5 = 6 * h - 3 * g + k / 2;
    pos[i] = start.pos[i] + tau * (c1 + tau * (c2 + tau * (c3 + tau * (c4 + tau * c5))));
    vel[i] = (c1 + tau * (2 * c2 + tau * (3 * c3 + tau * (4 * c4 + tau * 5 * c5)))) / D;
  }
  return { pos, vel };
}

/** The way out, from start to start + duration. */
function outward(p: Punch, t: number): { pos: Vec3; vel: Vec3 } {
  const via = punchVia(p);
  const switchS = p.retarget ? p.startS + tauAtPhase(p.retarget.atShare) * p.durationS : Infinity;
  if (!p.retarget || t <= switchS) {
    const { pos, vel } = onPath(p, via, p.feintShare ?? 1, t);
    return { pos, vel };
  }
  const arriveS = p.startS + p.durationS;
  return quinticTo(onPath(p, via, 1, switchS), p.retarget.target, arriveS - switchS, t - switchS);
}

/** Where the way out ends: the target, the feint's stop, or the new target. */
export function punchTurnPoint(p: Punch): Vec3 {
  return outward(p, p.startS + p.durationS).pos;
}

/** True for the plain punch of old: a straight line to the target and back, nothing else. */
function isPlain(p: Punch): boolean {
  return !punchVia(p) && p.feintShare === undefined && !p.retarget;
}

/** The punch's hand target at time t, or undefined once it is over. */
export function punchTarget(p: Punch, t: number): HandTarget | undefined {
  const arrive = p.startS + p.durationS;
  if (t < p.startS || t > punchEndS(p)) return undefined;
  if (p.stopped && t >= p.stopped.atS) return minimumJerk(p.stopped.pos, p.home, p.stopped.atS, punchEndS(p), t);
  if (isPlain(p)) {
    if (t <= arrive) return minimumJerk(p.from, p.target, p.startS, arrive, t);
    return minimumJerk(p.target, p.home, arrive, punchEndS(p), t);
  }
  return t <= arrive ? outward(p, t) : minimumJerk(punchTurnPoint(p), p.home, arrive, punchEndS(p), t);
}

/** Highest hand speed on the way out, found numerically (curves and retargets have no closed form), m/s. */
export function punchPeakSpeedMps(p: Punch, samples = 2000): number {
  let peak = 0;
  for (let i = 0; i <= samples; i++) {
    peak = Math.max(peak, norm(outward(p, p.startS + (i / samples) * p.durationS).vel));
  }
  return peak;
}

export interface ShapedPunchSpec {
  hand: Side;
  from: Vec3;
  target: Vec3;
  home: Vec3;
  startS: number;
  peakSpeedMps: number;
  shape?: PunchShape;
  /** Control-point offset as a share of the from → target distance (hooks, uppercuts). */
  bendShare?: number;
  feintShare?: number;
  retarget?: PunchRetarget;
  returnS?: number;
}

/**
 * A punch of a shape with a chosen peak speed on the way out. Every part of the way out scales with the
 * duration, so the peak speed is exactly inversely proportional to it: measure at 1 s, then divide.
 */
export function shapedPunch(spec: ShapedPunchSpec): Punch {
  const shape = spec.shape ?? 'straight';
  const p: Punch = {
    hand: spec.hand,
    from: spec.from,
    target: spec.target,
    home: spec.home,
    startS: spec.startS,
    durationS: 1,
    returnS: spec.returnS ?? PUNCH_RETURN_S,
    shape,
  };
  if (shape !== 'straight') p.via = shapeVia(shape, spec.hand, spec.from, spec.target, spec.bendShare);
  if (spec.feintShare !== undefined) p.feintShare = spec.feintShare;
  if (spec.retarget) p.retarget = spec.retarget;
  const durationS = punchPeakSpeedMps(p) / spec.peakSpeedMps;
  if (!(durationS > 0) || !Number.isFinite(durationS)) {
    throw new Error('a shaped punch needs a positive peak speed and distance');
  }
  return { ...p, durationS };
}

/** A punch asked for by its target and speed (rvh.punch, a click), before it is built from where the hand is. */
export interface PunchRequest {
  hand: Side;
  target: Vec3;
  /** Seconds from now until the fist arrives; default from the peak speed. */
  duration?: number;
  /** Peak hand speed when no duration is given, m/s (the click-punch setting). */
  peakSpeedMps?: number;
  /** A curved path; straight by default. */
  shape?: PunchShape;
  /** How far a hook or uppercut bends, as a share of the distance. */
  bendShare?: number;
  /** A feint: the hand stops at this share of its path and goes back. */
  feintShare?: number;
  /** The punch switches to another target at a share of its path. */
  retarget?: PunchRetarget;
}

/**
 * The punch a request asks for, from the hand's point `from` at startS: a straight minimum-jerk punch, or a shaped
 * one (hook, uppercut, feint, retarget); it goes home to `home`. Throws, in words, on a request that makes none.
 */
export function requestedPunch(req: PunchRequest, from: Vec3, home: Vec3, startS: number): Punch {
  if (req.duration === undefined && req.peakSpeedMps === undefined) {
    throw new Error('a punch needs a duration or a peak speed');
  }
  if (!req.target.every(Number.isFinite)) throw new Error('a punch needs a finite target');
  const shaped = req.shape !== undefined || req.feintShare !== undefined || req.retarget !== undefined;
  let p: Punch;
  if (shaped) {
    const spec = { ...req, from, target: [...req.target] as Vec3, home, startS, peakSpeedMps: req.peakSpeedMps ?? 1 };
    p = shapedPunch(spec);
    if (req.duration !== undefined) p = { ...p, durationS: req.duration };
  } else {
    const durationS = req.duration ?? durationForPeakSpeed(dist(from, req.target), req.peakSpeedMps ?? NaN);
    p = { hand: req.hand, from, target: [...req.target], home, startS, durationS, returnS: PUNCH_RETURN_S };
  }
  if (!(p.durationS > 0)) throw new Error('a punch needs a positive duration');
  return p;
}

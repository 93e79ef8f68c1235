// The VH on its own muscles (issue 12, paper 5.2): a pure step function that writes joint torques (the motors'
// ctrl) and nothing else. τ = qfrc_bias (MuJoCo's gravity and bias) + joint PD towards the guard stance
// + Jᵀ f for the task targets (the same PD forces the pelvis hold's controller applies with xfrc_applied)
// − Σ J_footᵀ λ_foot, the ground wrench each stance foot must carry so that the centre of mass stays over the
// soles (virtual model control on the linear inverted pendulum: the centre of pressure that gives the wanted
// push on the centre of mass, carried by the weight's share on each foot and each foot's own centre of pressure,
// stepping.ts: shareCop), each torque capped at its motor's strength. The joint PD holds the guard stance.
// When the capture point leaves the feet, one foot steps (torque-step.ts, stepping.ts): the stance foot carries the
// weight, and the legs' PD targets come from their inverse kinematics (torque-legs.ts) instead of the guard's angles.
// The rig it drives: torque-rig.ts.
import type { Role } from '../body/roles';
import { clamp, cross, type Vec3 } from '../math/vec';
import type { BodyView } from '../physics/body-view';
import {
  groupOfTarget,
  targetGains,
  TRACKED_POSTURE_SHARE,
  type BodyTarget,
  type HumanCommand,
  type PostureGroup,
} from './human-controller';
import { pdForce } from './pd';
import { nearestOnSole, shareCop, soleCentre, type FootPrint } from './stepping';
import { steppingLegTargets, type LegTarget } from './torque-legs';
import { footPrint, type Leg, type TorqueRig } from './torque-rig';
import { advanceStep, loneFootDown, readStep, stepDropM, writeStep } from './torque-step';

/** A foot's sole: its centre (between heel and toe under the ankle's line, at the foot box's centre's height). */
export interface Sole {
  centre: Vec3;
}

function soleOf(view: BodyView, rig: TorqueRig, leg: Leg, p: FootPrint): Sole {
  const [x, y] = soleCentre(p, rig.sole);
  return { centre: [x, y, view.pos(leg.foot, new Float64Array(3))[2]] };
}

const scratch = { x: new Float64Array(3), v: new Float64Array(3) };

/** τ += sign · (Jpᵀ f + Jrᵀ m) over the rig's joints, for the body whose Jacobians are in the rig. */
function addJacobianTranspose(rig: TorqueRig, nv: number, f: Vec3, m: Vec3 | undefined, sign: number): void {
  const { jacp, jacr, torques } = rig;
  rig.joints.forEach((j, i) => {
    let t = jacp[j.dof] * f[0] + jacp[nv + j.dof] * f[1] + jacp[2 * nv + j.dof] * f[2];
    if (m) t += jacr[j.dof] * m[0] + jacr[nv + j.dof] * m[1] + jacr[2 * nv + j.dof] * m[2];
    torques[i] += sign * t;
  });
}

/** A waist target's horizontal shift, shortened to what planted feet allow the centre of mass (comShiftMaxM). */
function shiftOverFeet(rig: TorqueRig, shift: Vec3): Vec3 {
  const n = Math.hypot(shift[0], shift[1]);
  const k = n > rig.balance.comShiftMaxM ? rig.balance.comShiftMaxM / n : 1;
  return [k * shift[0], k * shift[1], 0];
}

/** The ground force that keeps the VH balanced: its weight, and a spring and damper on its centre of mass. */
export function balanceForce(
  rig: TorqueRig,
  com: ArrayLike<number>,
  comVel: ArrayLike<number>,
  shift: Vec3,
  stance: { comShift: readonly [number, number]; dropM: number } = { comShift: [0, 0], dropM: 0 },
): Vec3 {
  const b = rig.balance;
  const [sx, sy] = shiftOverFeet(rig, shift);
  const cx = rig.comTarget[0] + stance.comShift[0] + sx;
  const cy = rig.comTarget[1] + stance.comShift[1] + sy;
  const cz = rig.comTarget[2] - stance.dropM;
  return [
    b.comKp * (cx - com[0]) - b.comKd * comVel[0],
    b.comKp * (cy - com[1]) - b.comKd * comVel[1],
    rig.massKg * rig.gravityMps2 + b.heightKp * (cz - com[2]) - b.heightKd * comVel[2],
  ];
}

/**
 * Share the ground force between the two feet: the centre of pressure that gives the asked-for push on the centre of
 * mass (the linear inverted pendulum), carried by the share of the weight on each foot and each foot's own centre of
 * pressure on its sole (control/stepping.ts: shareCop), which its ankle's moment puts there. Only the weight is pushed
 * for: the horizontal force comes of the centre of pressure, since the legs pushing sideways would fold the body at
 * the hips.
 */
export function footWrenches(
  rig: TorqueRig,
  prints: readonly [FootPrint, FootPrint],
  soles: readonly [Sole, Sole],
  com: ArrayLike<number>,
  ground: Vec3,
  /** The one foot that carries the weight, while the other swings. */
  stanceFoot?: 0 | 1,
  /** The least share of the weight each foot keeps (default: the guard's). */
  minShare?: number,
): { force: Vec3; torque: Vec3 }[] {
  const [l, r] = soles.map((s) => s.centre);
  const fz = Math.max(ground[2], 0);
  const h = com[2] - (l[2] + r[2]) / 2;
  const cop: [number, number] = [
    com[0] - (h * ground[0]) / Math.max(fz, 1e-9),
    com[1] - (h * ground[1]) / Math.max(fz, 1e-9),
  ];
  let weights: [number, number];
  let points: [number, number][];
  if (stanceFoot === undefined) {
    // Of the shares that reach the centre of pressure, the one its projection on the line between the soles gives.
    const d = [r[0] - l[0], r[1] - l[1]];
    const along = ((cop[0] - l[0]) * d[0] + (cop[1] - l[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1] || 1);
    const shared = shareCop(cop, prints, rig.sole, minShare ?? rig.balance.minFootLoadShare, 1 - along);
    weights = [shared.leftShare, 1 - shared.leftShare];
    points = shared.points;
  } else {
    weights = stanceFoot === 0 ? [1, 0] : [0, 1];
    points = prints.map((p) => nearestOnSole(cop, p, rig.sole));
  }
  return weights.map((w, i) => {
    const load = w * fz;
    // The ground's moment about the sole's centre that puts this foot's load at its point.
    const dx = points[i][0] - soles[i].centre[0];
    const dy = points[i][1] - soles[i].centre[1];
    return { force: [0, 0, load], torque: [dy * load, -dx * load, 0] };
  });
}

/** The trunk parts that move with the waist in a whole-body move (the step back). */
const WHOLE_BODY_ROLES: ReadonlySet<Role> = new Set<Role>(['chest', 'head']);

/**
 * A chest or head target of a whole-body move, held back by the waist's shift beyond the feet: moved on alone, the
 * trunk would lean out over the heels and throw the VH. Past the limit the body stays, so no horizontal velocity.
 */
function withinFeet(t: BodyTarget, excess: Vec3): BodyTarget {
  if (excess[0] === 0 && excess[1] === 0) return t;
  return { ...t, pos: [t.pos[0] - excess[0], t.pos[1] - excess[1], t.pos[2]], vel: [0, 0, t.vel[2]] };
}

/** Writes the VH's motor torques (ctrl) for the coming step; never an applied wrench. */
export function controlTorque(view: BodyView, rig: TorqueRig, cmd: HumanCommand): void {
  const { x, v } = scratch;
  const base = rig.base;
  const nv = view.nv;
  const moved = cmd.bodyTargets.find((t) => t.role === 'waist');
  const relaxed = new Set<PostureGroup>();
  for (const t of cmd.bodyTargets) {
    const g = t === moved ? undefined : groupOfTarget(t.role);
    if (g) relaxed.add(g);
  }

  const com = view.centreOfMass(base.human, new Float64Array(3));
  const comVel = view.centreOfMassVel(base.human, new Float64Array(3));
  const step = readStep(view);
  const prints = rig.legs.map((l) => footPrint(view, l)) as [FootPrint, FootPrint];
  advanceStep(view, rig, step, com, comVel, prints);
  // A waist target's shift from where the guard has the waist now (its steps may have moved it).
  const [gx, gy] = [base.pelvisPos[0] + step.comShift[0], base.pelvisPos[1] + step.comShift[1]];
  const shift: Vec3 = moved ? [moved.pos[0] - gx, moved.pos[1] - gy, 0] : [0, 0, 0];
  const dropM = stepDropM(view, rig, step);
  const ground = balanceForce(rig, com, comVel, shift, { comShift: step.comShift, dropM });
  const soles = rig.legs.map((l, i) => soleOf(view, rig, l, prints[i])) as [Sole, Sole];
  const stanceFoot = step.phase === 'swing' ? ((1 - step.foot) as 0 | 1) : loneFootDown(view, rig);
  const least = step.phase === 'guard' ? rig.balance.minFootLoadShare : rig.balance.steppingMinFootLoadShare;
  const wrenches = footWrenches(rig, prints, soles, com, ground, stanceFoot, least);
  const legTargets = new Map<number, LegTarget>();
  if (step.phase !== 'guard') {
    const load = wrenches.map((w) => w.force[2] / Math.max(ground[2], 1e-9)) as [number, number];
    steppingLegTargets(view, rig, step, load, dropM, legTargets);
  }

  rig.joints.forEach((j, i) => {
    const share = relaxed.has(j.group) ? TRACKED_POSTURE_SHARE : 1;
    const angle = view.actuatorAngle(j.actuator);
    const leg = legTargets.get(i);
    rig.torques[i] =
      view.biasForce(j.dof) +
      (leg
        ? leg.stiffness * j.kpNmPerRad * (leg.rad - angle) + j.kdNmsPerRad * leg.radPerS
        : share * j.kpNmPerRad * (j.guardRad - angle));
  });

  const allowed = shiftOverFeet(rig, shift);
  const excess: Vec3 = [shift[0] - allowed[0], shift[1] - allowed[1], 0];
  for (const target of cmd.bodyTargets) {
    const body = base.bodies.get(target.role);
    if (body === undefined || target === moved) continue;
    const t = moved && WHOLE_BODY_ROLES.has(target.role) ? withinFeet(target, excess) : target;
    const gains = targetGains(base, t);
    view.pos(body, x);
    view.vel(body, v);
    view.jacobian(body, rig.jacp, rig.jacr);
    addJacobianTranspose(rig, nv, pdForce(x, v, t.pos, t.vel, gains.kp, gains.kd, gains.maxForceN), undefined, 1);
  }

  wrenches.forEach((fw, i) => {
    if (stanceFoot !== undefined && i !== stanceFoot) return;
    // The wrench acts at the sole's centre; the Jacobian is the foot's, at its centre of mass.
    view.pos(rig.feet[i], x);
    const arm: Vec3 = [soles[i].centre[0] - x[0], soles[i].centre[1] - x[1], soles[i].centre[2] - x[2]];
    const m = cross(arm, fw.force);
    view.jacobian(rig.feet[i], rig.jacp, rig.jacr);
    addJacobianTranspose(rig, nv, fw.force, [fw.torque[0] + m[0], fw.torque[1] + m[1], fw.torque[2] + m[2]], -1);
  });

  rig.joints.forEach((j, i) => {
    // The strength caps what the joint gets: the command less the motor's own damper (a muscle's viscosity).
    const damperNm = j.kdNmsPerRad * view.dofVel(j.dof);
    rig.torques[i] = clamp(rig.torques[i], damperNm - j.limitNm, damperNm + j.limitNm);
    view.setCtrl(j.actuator, rig.torques[i]);
  });
  writeStep(view, step);
}

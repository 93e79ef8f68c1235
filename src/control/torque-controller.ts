// The VH on its own muscles (issue 12, paper 5.2): a pure step function that writes joint torques (the motors'
// ctrl) and nothing else. τ = qfrc_bias (MuJoCo's gravity and bias) + joint PD towards the guard stance
// + Jᵀ f for the task targets (the same PD forces the pelvis hold's controller applies with xfrc_applied)
// − Σ J_footᵀ λ_foot, the ground wrench each stance foot must carry so that the centre of mass stays over the
// soles (virtual model control on the linear inverted pendulum: the centre of pressure that gives the wanted
// push on the centre of mass, made sideways by shifting the weight between the feet and forwards by the ankles),
// each torque capped at its motor's strength. The joint PD keeps the trunk on the pelvis and the legs straight.
import { halfAxesM } from '../body/layout';
import { hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { scaleFor, standingJointGains } from '../body/posture';
import { clamp, cross, type Vec3 } from '../math/vec';
import type { Role } from '../body/roles';
import type { BodyView } from '../physics/body-view';
import type { BalanceGains } from './gains';
import {
  groupOfTarget,
  targetGains,
  TRACKED_POSTURE_SHARE,
  type BodyTarget,
  type HumanCommand,
  type HumanRig,
  type PostureGroup,
} from './human-controller';
import { pdForce } from './pd';

interface MotorJoint {
  actuator: number;
  dof: number;
  guardRad: number;
  /** The joint spring; its damper is the motor's own velocity term (body/posture.ts: standingJointGains). */
  kpNmPerRad: number;
  limitNm: number;
  group: PostureGroup;
}

export interface TorqueRig {
  base: HumanRig;
  joints: MotorJoint[];
  massKg: number;
  gravityMps2: number;
  /** Each side's foot and toe bodies: the sole they stand on runs from under the one to under the other. */
  feet: readonly [number, number];
  toes: readonly [number, number];
  /** Centre-of-pressure reach sideways from the sole's line (the foot's half width), m. */
  copSideM: number;
  comTarget: Vec3;
  balance: BalanceGains;
  /** The last step's torques, N·m, by joint (the motors' ctrl: before their damper and MuJoCo's clamp). */
  torques: Float64Array;
  jacp: Float64Array;
  jacr: Float64Array;
}

/** Build on the pelvis hold's rig (bodies, task gains, guard angles); call with the sim in the guard stance. */
export function buildTorqueRig(view: BodyView, base: HumanRig, scene: SceneOptions, balance: BalanceGains): TorqueRig {
  const s = scaleFor(scene.heightM, scene.weightKg);
  const hs = hinges(base.human, false, true);
  const joints = hs.map((h, i) => {
    const actuator = base.posture[i].actuator;
    return {
      actuator,
      dof: view.actuatorDof(actuator),
      guardRad: h.guardRad,
      kpNmPerRad: standingJointGains(h.joint, scene.heightM, scene.weightKg).kpNmPerRad,
      limitNm: strengthNm(h, scene),
      group: base.posture[i].group,
    };
  });
  const feet = [view.bodyId(base.human, 'left_foot'), view.bodyId(base.human, 'right_foot')] as const;
  const toes = [view.bodyId(base.human, 'left_toe'), view.bodyId(base.human, 'right_toe')] as const;
  const com = view.centreOfMass(base.human, new Float64Array(3));
  return {
    base,
    joints,
    massKg: view.humanMassKg(base.human),
    gravityMps2: view.gravityMps2,
    feet,
    toes,
    copSideM: halfAxesM('foot', scene.heightM)[1],
    comTarget: [com[0], com[1], com[2]],
    balance: {
      ...balance,
      comKp: balance.comKp * s.force,
      comKd: balance.comKd * s.force,
      heightKp: balance.heightKp * s.force,
      heightKd: balance.heightKd * s.force,
    },
    torques: new Float64Array(joints.length),
    jacp: new Float64Array(3 * view.nv),
    jacr: new Float64Array(3 * view.nv),
  };
}

/** A foot's sole: its centre (halfway from the foot's centre to the toe's) and half its length, m. */
export interface Sole {
  centre: Vec3;
  halfLengthM: number;
}

function soleOf(view: BodyView, foot: number, toe: number): Sole {
  const f = view.pos(foot, new Float64Array(3));
  const t = view.pos(toe, new Float64Array(3));
  return {
    centre: [(f[0] + t[0]) / 2, (f[1] + t[1]) / 2, f[2]],
    halfLengthM: Math.hypot(t[0] - f[0], t[1] - f[1]) / 2,
  };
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
export function balanceForce(rig: TorqueRig, com: ArrayLike<number>, comVel: ArrayLike<number>, shift: Vec3): Vec3 {
  const b = rig.balance;
  const [sx, sy] = shiftOverFeet(rig, shift);
  const cx = rig.comTarget[0] + sx;
  const cy = rig.comTarget[1] + sy;
  return [
    b.comKp * (cx - com[0]) - b.comKd * comVel[0],
    b.comKp * (cy - com[1]) - b.comKd * comVel[1],
    rig.massKg * rig.gravityMps2 + b.heightKp * (rig.comTarget[2] - com[2]) - b.heightKd * comVel[2],
  ];
}

/**
 * Share the ground force between the two feet: each carries the share of the weight that puts their weighted
 * centre under the wanted centre of pressure, and the moment left over goes to the ankles, capped where the
 * centre of pressure would leave the sole (the foot would roll). Only the weight is pushed for: the horizontal
 * force comes of the centre of pressure, since the legs pushing sideways would fold the body at the hips.
 */
export function footWrenches(
  rig: TorqueRig,
  soles: readonly [Sole, Sole],
  com: ArrayLike<number>,
  ground: Vec3,
): { force: Vec3; torque: Vec3 }[] {
  const [l, r] = soles.map((s) => s.centre);
  const d = [r[0] - l[0], r[1] - l[1], r[2] - l[2]];
  // The centre of pressure that gives the asked-for horizontal force (the linear inverted pendulum).
  const fz0 = Math.max(ground[2], 1e-9);
  const h = com[2] - (l[2] + r[2]) / 2;
  const cop = [com[0] - (h * ground[0]) / fz0, com[1] - (h * ground[1]) / fz0];
  const along = ((cop[0] - l[0]) * d[0] + (cop[1] - l[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
  const wr = clamp(along, rig.balance.minFootLoadShare, 1 - rig.balance.minFootLoadShare);
  const weights = [1 - wr, wr];
  const mid: Vec3 = [0, 1, 2].map((k) => weights[0] * l[k] + weights[1] * r[k]) as Vec3;
  const arm: Vec3 = [mid[0] - com[0], mid[1] - com[1], mid[2] - com[2]];
  const fz = Math.max(ground[2], 0);
  const lever = cross(arm, [ground[0], ground[1], fz]);
  return weights.map((w, i) => {
    const load = w * fz;
    const reach = load * soles[i].halfLengthM;
    return {
      force: [0, 0, load],
      torque: [clamp(-w * lever[0], -load * rig.copSideM, load * rig.copSideM), clamp(-w * lever[1], -reach, reach), 0],
    };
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

  rig.joints.forEach((j, i) => {
    const share = relaxed.has(j.group) ? TRACKED_POSTURE_SHARE : 1;
    const angle = view.actuatorAngle(j.actuator);
    rig.torques[i] = view.biasForce(j.dof) + share * j.kpNmPerRad * (j.guardRad - angle);
  });

  const shift: Vec3 = moved ? [moved.pos[0] - base.pelvisPos[0], moved.pos[1] - base.pelvisPos[1], 0] : [0, 0, 0];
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

  const com = view.centreOfMass(base.human, new Float64Array(3));
  const comVel = view.centreOfMassVel(base.human, new Float64Array(3));
  const ground = balanceForce(rig, com, comVel, shift);
  const soles = rig.feet.map((f, i) => soleOf(view, f, rig.toes[i])) as [Sole, Sole];
  footWrenches(rig, soles, com, ground).forEach((fw, i) => {
    // The wrench acts at the sole's centre; the Jacobian is the foot's, at its centre of mass.
    view.pos(rig.feet[i], x);
    const arm: Vec3 = [soles[i].centre[0] - x[0], soles[i].centre[1] - x[1], soles[i].centre[2] - x[2]];
    const m = cross(arm, fw.force);
    view.jacobian(rig.feet[i], rig.jacp, rig.jacr);
    addJacobianTranspose(rig, nv, fw.force, [fw.torque[0] + m[0], fw.torque[1] + m[1], fw.torque[2] + m[2]], -1);
  });

  rig.joints.forEach((j, i) => {
    rig.torques[i] = clamp(rig.torques[i], -j.limitNm, j.limitNm);
    view.setCtrl(j.actuator, rig.torques[i]);
  });
}

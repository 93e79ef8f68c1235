// The VH on its own muscles (issue 12, paper 5.2): a pure step function that writes joint torques (the motors'
// ctrl) and nothing else. τ = qfrc_bias (MuJoCo's gravity and bias) + joint PD towards the guard stance
// + Jᵀ f for the task targets (the same PD forces the pelvis hold's controller applies with xfrc_applied)
// − Σ J_footᵀ λ_foot, the ground wrench each stance foot must carry so that the centre of mass stays over the
// feet and the pelvis upright (virtual model control: the ankle strategy moves the centre of pressure, the hip
// strategy turns the pelvis), each torque capped at its motor's strength.
import { halfAxesM } from '../body/layout';
import { hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { POSTURE_DAMPING_RATIO_S, POSTURE_STIFFNESS_NM_PER_RAD, scaleFor } from '../body/posture';
import { clamp, cross, quatErrorVec, type Quat, type Vec3 } from '../math/vec';
import type { BodyView } from '../physics/body-view';
import type { BalanceGains } from './gains';
import {
  groupOfTarget,
  TRACKED_POSTURE_SHARE,
  type HumanCommand,
  type HumanRig,
  type PostureGroup,
} from './human-controller';
import { pdForce } from './pd';

interface MotorJoint {
  actuator: number;
  dof: number;
  guardRad: number;
  kpNmPerRad: number;
  kdNmsPerRad: number;
  limitNm: number;
  group: PostureGroup;
}

export interface TorqueRig {
  base: HumanRig;
  joints: MotorJoint[];
  massKg: number;
  gravityMps2: number;
  feet: readonly [number, number];
  /** Centre-of-pressure reach from a foot's centre: forwards (its half length) and sideways (half width), m. */
  copForwardM: number;
  copSideM: number;
  comTarget: Vec3;
  pelvisQuat: Quat;
  balance: BalanceGains;
  /** The last step's torques, N·m, by joint (what the motors were asked for, before MuJoCo's own clamp). */
  torques: Float64Array;
  jacp: Float64Array;
  jacr: Float64Array;
}

/** Build on the pelvis hold's rig (bodies, task gains, guard angles); call with the sim in the guard stance. */
export function buildTorqueRig(view: BodyView, base: HumanRig, scene: SceneOptions, balance: BalanceGains): TorqueRig {
  const s = scaleFor(scene.heightM, scene.weightKg);
  const hs = hinges(base.human, false);
  const joints = hs.map((h, i) => {
    const kp = POSTURE_STIFFNESS_NM_PER_RAD[h.joint] * s.torque;
    const actuator = base.posture[i].actuator;
    return {
      actuator,
      dof: view.actuatorDof(actuator),
      guardRad: h.guardRad,
      kpNmPerRad: kp,
      kdNmsPerRad: kp * POSTURE_DAMPING_RATIO_S,
      limitNm: strengthNm(h, scene),
      group: base.posture[i].group,
    };
  });
  const foot = halfAxesM('foot', scene.heightM);
  const com = view.centreOfMass(base.human, new Float64Array(3));
  return {
    base,
    joints,
    massKg: view.humanMassKg(base.human),
    gravityMps2: view.gravityMps2,
    feet: [view.bodyId(base.human, 'left_foot'), view.bodyId(base.human, 'right_foot')],
    copForwardM: foot[0],
    copSideM: foot[1],
    comTarget: [com[0], com[1], com[2]],
    pelvisQuat: base.pelvisQuat,
    balance: {
      ...balance,
      comKp: balance.comKp * s.force,
      comKd: balance.comKd * s.force,
      heightKp: balance.heightKp * s.force,
      heightKd: balance.heightKd * s.force,
      kr: balance.kr * s.torque,
      kw: balance.kw * s.torque,
    },
    torques: new Float64Array(joints.length),
    jacp: new Float64Array(3 * view.nv),
    jacr: new Float64Array(3 * view.nv),
  };
}

const scratch = { x: new Float64Array(3), v: new Float64Array(3), q: new Float64Array(4), w: new Float64Array(3) };

/** τ += sign · (Jpᵀ f + Jrᵀ m) over the rig's joints, for the body whose Jacobians are in the rig. */
function addJacobianTranspose(rig: TorqueRig, nv: number, f: Vec3, m: Vec3 | undefined, sign: number): void {
  const { jacp, jacr, torques } = rig;
  rig.joints.forEach((j, i) => {
    let t = jacp[j.dof] * f[0] + jacp[nv + j.dof] * f[1] + jacp[2 * nv + j.dof] * f[2];
    if (m) t += jacr[j.dof] * m[0] + jacr[nv + j.dof] * m[1] + jacr[2 * nv + j.dof] * m[2];
    torques[i] += sign * t;
  });
}

/** The ground wrench (force on the body, torque about the centre of mass) that keeps the VH balanced. */
export function balanceWrench(
  rig: TorqueRig,
  com: ArrayLike<number>,
  comVel: ArrayLike<number>,
  pelvisQuat: ArrayLike<number>,
  pelvisAngVel: ArrayLike<number>,
  shift: Vec3,
): { force: Vec3; torque: Vec3 } {
  const b = rig.balance;
  const cx = rig.comTarget[0] + clamp(shift[0], -b.comShiftMaxM, b.comShiftMaxM);
  const cy = rig.comTarget[1] + clamp(shift[1], -b.comShiftMaxM, b.comShiftMaxM);
  const force: Vec3 = [
    b.comKp * (cx - com[0]) - b.comKd * comVel[0],
    b.comKp * (cy - com[1]) - b.comKd * comVel[1],
    rig.massKg * rig.gravityMps2 + b.heightKp * (rig.comTarget[2] - com[2]) - b.heightKd * comVel[2],
  ];
  const e = quatErrorVec(rig.pelvisQuat, pelvisQuat);
  const torque: Vec3 = [0, 1, 2].map((k) => b.kr * e[k] - b.kw * pelvisAngVel[k]) as Vec3;
  return { force, torque };
}

/**
 * Share a ground wrench between the two feet: each carries the share of the weight that puts their weighted
 * centre under the centre of mass, and the torque left over goes to the ankles, capped where the centre of
 * pressure would leave the foot (it would roll).
 */
export function footWrenches(
  rig: TorqueRig,
  feet: readonly [Vec3, Vec3],
  com: ArrayLike<number>,
  wrench: { force: Vec3; torque: Vec3 },
): { force: Vec3; torque: Vec3 }[] {
  const [l, r] = feet;
  const d = [r[0] - l[0], r[1] - l[1], r[2] - l[2]];
  const along = ((com[0] - l[0]) * d[0] + (com[1] - l[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
  const wr = clamp(along, 0, 1);
  const weights = [1 - wr, wr];
  const mid: Vec3 = [0, 1, 2].map((k) => weights[0] * l[k] + weights[1] * r[k]) as Vec3;
  const arm: Vec3 = [mid[0] - com[0], mid[1] - com[1], mid[2] - com[2]];
  const fz = Math.max(wrench.force[2], 0);
  const force: Vec3 = [wrench.force[0], wrench.force[1], fz];
  const lever = cross(arm, force);
  const ankle: Vec3 = [0, 1, 2].map((k) => wrench.torque[k] - lever[k]) as Vec3;
  return weights.map((w) => {
    const load = w * fz;
    return {
      force: [0, 0, load],
      torque: [
        clamp(w * ankle[0], -load * rig.copSideM, load * rig.copSideM),
        clamp(w * ankle[1], -load * rig.copForwardM, load * rig.copForwardM),
        0,
      ],
    };
  });
}

/** Writes the VH's motor torques (ctrl) for the coming step; never an applied wrench. */
export function controlTorque(view: BodyView, rig: TorqueRig, cmd: HumanCommand): void {
  const { x, v, q, w } = scratch;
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
    rig.torques[i] =
      view.biasForce(j.dof) + share * j.kpNmPerRad * (j.guardRad - angle) - j.kdNmsPerRad * view.dofVel(j.dof);
  });

  for (const t of cmd.bodyTargets) {
    const body = base.bodies.get(t.role);
    if (body === undefined || t === moved) continue;
    const gains = t.brace
      ? base.guardGains
      : t.role === 'head'
        ? base.headGains
        : t.role === 'chest'
          ? base.chestGains
          : base.handGains;
    view.pos(body, x);
    view.vel(body, v);
    view.jacobian(body, rig.jacp, rig.jacr);
    addJacobianTranspose(rig, nv, pdForce(x, v, t.pos, t.vel, gains.kp, gains.kd, gains.maxForceN), undefined, 1);
  }

  const com = view.centreOfMass(base.human, new Float64Array(3));
  const comVel = view.centreOfMassVel(base.human, new Float64Array(3));
  view.quat(base.waist, q);
  view.angVel(base.waist, w);
  const shift: Vec3 = moved ? [moved.pos[0] - base.pelvisPos[0], moved.pos[1] - base.pelvisPos[1], 0] : [0, 0, 0];
  const wrench = balanceWrench(rig, com, comVel, q, w, shift);
  const feet = rig.feet.map((f) => {
    view.pos(f, x);
    return [x[0], x[1], x[2]] as Vec3;
  }) as [Vec3, Vec3];
  footWrenches(rig, feet, com, wrench).forEach((fw, i) => {
    view.jacobian(rig.feet[i], rig.jacp, rig.jacr);
    addJacobianTranspose(rig, nv, fw.force, fw.torque, -1);
  });

  rig.joints.forEach((j, i) => {
    rig.torques[i] = clamp(rig.torques[i], -j.limitNm, j.limitNm);
    view.setCtrl(j.actuator, rig.torques[i]);
  });
}

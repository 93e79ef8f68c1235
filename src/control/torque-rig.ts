// The VH's torque rig (issue 12): its motors (strength, guard angle, joint spring and damper), its legs as the
// stepping VH drives them, its soles, and what it measured standing in guard; built once, with the sim in guard.
import { halfAxesM, layout } from '../body/layout';
import { hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { scaleFor, standingJointGains } from '../body/posture';
import { SIDES, type Side } from '../body/roles';
import { boxLowestZ, rollPitchYaw, rotateInverse, type Vec3 } from '../math/vec';
import type { BodyView } from '../physics/body-view';
import type { BalanceGains } from './gains';
import type { HumanRig, PostureGroup } from './human-controller';
import type { FootPrint, SoleExtent } from './stepping';

export interface MotorJoint {
  actuator: number;
  dof: number;
  guardRad: number;
  /** The joint spring; its damper is the motor's own velocity term (body/posture.ts: standingJointGains). */
  kpNmPerRad: number;
  kdNmsPerRad: number;
  limitNm: number;
  group: PostureGroup;
}

/** One leg as the stepping VH drives it: its hip and ankle bodies and the joints its inverse kinematics sets. */
export interface Leg {
  side: Side;
  thigh: number;
  foot: number;
  /** The hip joint from the waist's frame origin, in the waist's frame, m. */
  hipOffset: Vec3;
  /** Indices into the rig's joints. */
  hipFlexion: number;
  hipAbduction: number;
  hipRotation: number;
  knee: number;
  anklePlantarFlexion: number;
  ankleInversion: number;
}

export interface TorqueRig {
  base: HumanRig;
  joints: MotorJoint[];
  massKg: number;
  gravityMps2: number;
  /** Each side's foot body; its sole runs from the foot box's heel to under the toe's centre (rig.sole). */
  feet: readonly [number, number];
  comTarget: Vec3;
  balance: BalanceGains;
  legs: readonly [Leg, Leg];
  thighM: number;
  shankM: number;
  sole: SoleExtent;
  /** The right ankle to the left one standing in guard, m. */
  guardAnkleWidth: [number, number];
  /** The waist's and the ankles' frame origins' heights standing in guard, m. */
  standingWaistZ: number;
  standingAnkleZ: number;
  /** The sole box's half axes, m, and its lowest corner's height standing in guard (on the floor), m. */
  soleHalfAxes: Vec3;
  standingSoleZ: number;
  /** The centre of mass's offset from the ankles' middle standing in guard, m: kept over the feet after a step. */
  comFromAnklesM: [number, number];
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
    const gains = standingJointGains(h.joint, scene.heightM, scene.weightKg);
    return {
      actuator,
      dof: view.actuatorDof(actuator),
      guardRad: h.guardRad,
      kpNmPerRad: gains.kpNmPerRad,
      kdNmsPerRad: gains.kdNmsPerRad,
      limitNm: strengthNm(h, scene),
      group: base.posture[i].group,
    };
  });
  const feet = [view.bodyId(base.human, 'left_foot'), view.bodyId(base.human, 'right_foot')] as const;
  const com = view.centreOfMass(base.human, new Float64Array(3));
  const waistOrigin = view.origin(base.waist, new Float64Array(3));
  const waistQuat = view.quat(base.waist, new Float64Array(4));
  const jointIndex = (side: Side, joint: string, dof: string) =>
    hs.findIndex((h) => h.side === side && h.joint === joint && h.dof === dof);
  const legs = SIDES.map((side): Leg => {
    const thigh = view.bodyId(base.human, `${side}_thigh`);
    const hip = view.origin(thigh, new Float64Array(3));
    return {
      side,
      thigh,
      foot: view.bodyId(base.human, `${side}_foot`),
      hipOffset: rotateInverse(waistQuat, [hip[0] - waistOrigin[0], hip[1] - waistOrigin[1], hip[2] - waistOrigin[2]]),
      hipFlexion: jointIndex(side, 'hip', 'flexion'),
      hipAbduction: jointIndex(side, 'hip', 'abduction'),
      hipRotation: jointIndex(side, 'hip', 'internal_rotation'),
      knee: jointIndex(side, 'knee', 'flexion'),
      anklePlantarFlexion: jointIndex(side, 'ankle', 'plantar_flexion'),
      ankleInversion: jointIndex(side, 'ankle', 'inversion'),
    };
  }) as [Leg, Leg];
  const ankles = legs.map((l) => view.origin(l.foot, new Float64Array(3)));
  const lay = layout(scene.heightM);
  const footAxes = halfAxesM('foot', scene.heightM);
  return {
    base,
    joints,
    massKg: view.humanMassKg(base.human),
    gravityMps2: view.gravityMps2,
    feet,
    comTarget: [com[0], com[1], com[2]],
    legs,
    thighM: lay.thighM,
    shankM: lay.shankM,
    sole: {
      heelM: footAxes[0] - lay.place.foot.geomPos[0],
      toeM: lay.place.toe.pos[0] + lay.place.toe.geomPos[0],
      halfWidthM: footAxes[1],
    },
    standingWaistZ: waistOrigin[2],
    standingAnkleZ: (ankles[0][2] + ankles[1][2]) / 2,
    soleHalfAxes: footAxes,
    standingSoleZ: soleLowestZ(view, feet[0], footAxes),
    guardAnkleWidth: [ankles[0][0] - ankles[1][0], ankles[0][1] - ankles[1][1]],
    comFromAnklesM: [com[0] - (ankles[0][0] + ankles[1][0]) / 2, com[1] - (ankles[0][1] + ankles[1][1]) / 2],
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

export function footPrint(view: BodyView, leg: Leg): FootPrint {
  const a = view.origin(leg.foot, new Float64Array(3));
  const q = view.quat(leg.foot, new Float64Array(4));
  return {
    ankle: [a[0], a[1], a[2]],
    yawRad: rollPitchYaw(q)[2],
  };
}

/** The foot box's lowest corner: its centre is the foot body's centre of mass (the box is its one geom). */
export function soleLowestZ(view: BodyView, foot: number, halfAxes: Vec3): number {
  return boxLowestZ(view.pos(foot, new Float64Array(3)), view.quat(foot, new Float64Array(4)), halfAxes);
}

// The VH on its own muscles (issue 12, paper 5.2): a pure step function that writes joint torques (the motors'
// ctrl) and nothing else. τ = qfrc_bias (MuJoCo's gravity and bias) + joint PD towards the guard stance
// + Jᵀ f for the task targets (the same PD forces the pelvis hold's controller applies with xfrc_applied)
// − Σ J_footᵀ λ_foot, the ground wrench each stance foot must carry so that the centre of mass stays over the
// soles (virtual model control on the linear inverted pendulum: the centre of pressure that gives the wanted
// push on the centre of mass, made sideways by shifting the weight between the feet and forwards by the ankles),
// each torque capped at its motor's strength. The joint PD keeps the trunk on the pelvis and the legs straight.
// When the capture point leaves the feet, one foot steps (control/stepping.ts): the stance foot carries the weight,
// and the legs' PD targets come from their inverse kinematics (control/leg-ik.ts) instead of the guard's angles.
import { halfAxesM, layout } from '../body/layout';
import { hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { scaleFor, standingJointGains } from '../body/posture';
import { boxLowestZ, clamp, cross, rollPitchYaw, rotateInverse, type Vec3 } from '../math/vec';
import { SIDES, type Role, type Side } from '../body/roles';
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
import { legAngles, type LegAngles } from '../body/leg-ik';
import {
  betweenSoles,
  capturePoint,
  shareCop,
  soleCentre,
  landingAnkle,
  nearestOnSole,
  outsideSupportM,
  pendulumOmega,
  swingAnkle,
  swingFootFor,
  type FootPrint,
  type SoleExtent,
} from './stepping';

interface MotorJoint {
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
interface Leg {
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
    thighM: -lay.place.shank.pos[2],
    shankM: -lay.place.foot.pos[2],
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

/** Where the VH's feet are in their step: in the guard stance, one swinging, or both down where a step put them. */
export interface StepState {
  phase: 'guard' | 'swing' | 'stepped';
  /** The swinging (or last swung) foot: 0 left, 1 right. */
  foot: 0 | 1;
  t0: number;
  /** The swing foot's ankle at lift-off and where it lands, m. */
  from: Vec3;
  to: Vec3;
  /** The centre of mass's target moved with the feet, m. */
  comShift: [number, number];
  /** Where each foot's ankle was put down (at the swing's start and at its landing), m. */
  planted: [Vec3, Vec3];
  /** The swing brings the feet back into the guard stance (after a balance step, once the body is at rest). */
  returning: boolean;
}

const PHASES = ['guard', 'swing', 'stepped'] as const;

/** The step state lives in mjData.userdata (body/mjcf.ts: VH_CONTROLLER_STATE_SIZE), so snapshots carry it. */
function readStep(view: BodyView): StepState {
  const u = (i: number) => view.userData(i);
  return {
    phase: PHASES[u(0)] ?? 'guard',
    foot: u(1) === 1 ? 1 : 0,
    t0: u(2),
    from: [u(3), u(4), u(5)],
    to: [u(6), u(7), u(8)],
    comShift: [u(9), u(10)],
    planted: [
      [u(11), u(12), u(13)],
      [u(14), u(15), u(16)],
    ],
    returning: u(17) === 1,
  };
}

/** The VH's step phase, and whether its swing is one back into guard (what a test or bench watches). */
export function stepStatus(view: BodyView): { phase: StepState['phase']; returning: boolean } {
  const s = readStep(view);
  return { phase: s.phase, returning: s.returning };
}

function writeStep(view: BodyView, s: StepState): void {
  [
    PHASES.indexOf(s.phase),
    s.foot,
    s.t0,
    ...s.from,
    ...s.to,
    ...s.comShift,
    ...s.planted[0],
    ...s.planted[1],
    s.returning ? 1 : 0,
  ].forEach((x, i) => view.setUserData(i, x));
}

function footPrint(view: BodyView, leg: Leg): FootPrint {
  const a = view.origin(leg.foot, new Float64Array(3));
  const q = view.quat(leg.foot, new Float64Array(4));
  return {
    ankle: [a[0], a[1], a[2]],
    yawRad: rollPitchYaw(q)[2],
  };
}

/**
 * The one foot on the floor when the other is off it (the body rolled over onto one foot): a wrench on a foot in
 * the air would only swing its leg. A foot is down while its sole's lowest corner is: a foot tipped onto its heel or
 * toe still stands, and bears weight.
 */
function loneFootDown(view: BodyView, rig: TorqueRig): 0 | 1 | undefined {
  const up = rig.feet.map((f) => soleLowestZ(view, f, rig.soleHalfAxes) > rig.standingSoleZ + OFF_FLOOR_M);
  return up[0] === up[1] ? undefined : up[0] ? 1 : 0;
}
/** A sole whose lowest corner is this far above where it stands is off the floor, m. */
const OFF_FLOOR_M = 0.01;

/** The foot box's lowest corner: its centre is the foot body's centre of mass (the box is its one geom). */
function soleLowestZ(view: BodyView, foot: number, halfAxes: Vec3): number {
  return boxLowestZ(view.pos(foot, new Float64Array(3)), view.quat(foot, new Float64Array(4)), halfAxes);
}

/** Start a step when the capture point leaves the feet; aim it while it swings; end it when the foot is down. */
function advanceStep(
  view: BodyView,
  rig: TorqueRig,
  step: StepState,
  com: ArrayLike<number>,
  comVel: ArrayLike<number>,
  prints: readonly [FootPrint, FootPrint],
): void {
  const b = rig.balance;
  const omega = pendulumOmega(rig.gravityMps2, com[2]);
  const cp = capturePoint(com, comVel, omega);
  const t = view.time;
  if (step.phase === 'swing') {
    const share = (t - step.t0) / b.stepSwingS;
    const stance = prints[1 - step.foot];
    if (share < AIM_SHARE && !step.returning) {
      const c = rig.sole;
      // The stance foot's centre of pressure: at the heel or toe nearest the capture point; sideways, on a narrow
      // sole, under the ankle (taken at its inner edge, the VH stepped too short and fell over the landed foot).
      const cop: [number, number] = [nearestOnSole(cp, stance, c)[0], stance.ankle[1]];
      const geom = {
        minWidthM: b.stepMinWidthM,
        maxLengthM: b.stepMaxLengthM,
        beyondM: b.stepBeyondM,
        sideBeyondM: b.stepSideBeyondM,
      };
      const [x, y] = landingAnkle(cp, stance, cop, step.foot, c, geom, omega, (1 - share) * b.stepSwingS);
      step.to = [x, y, rig.standingAnkleZ];
    }
    const down = prints[step.foot].ankle[2] <= step.to[2] + LANDED_WITHIN_M;
    if ((share >= LAND_FROM_SHARE && down) || share >= LAND_BY_SHARE) {
      const [l, r] = prints.map((p) => p.ankle);
      step.t0 = t;
      step.planted = [[...l], [...r]];
      if (step.returning) {
        // Back in the guard stance: its joint angles fit the feet again, and the centre of mass goes where the
        // guard has it over them.
        step.phase = 'guard';
        step.returning = false;
        step.comShift = [
          (l[0] + r[0]) / 2 + rig.comFromAnklesM[0] - rig.comTarget[0],
          (l[1] + r[1]) / 2 + rig.comFromAnklesM[1] - rig.comTarget[1],
        ];
      } else {
        step.phase = 'stepped';
        const [x, y] = betweenSoles(cp, prints, rig.sole);
        step.comShift = [x - rig.comTarget[0], y - rig.comTarget[1]];
      }
    }
    return;
  }
  // Just landed, the feet's new support slows the body before another step is judged needed.
  if (step.phase === 'stepped' && t - step.t0 < SETTLE_S) return;
  const outside = outsideSupportM(cp, prints, rig.sole);
  if (outside > b.stepTriggerM) {
    step.foot = swingFootFor(cp, com, prints);
    const a = prints[step.foot].ankle;
    startSwing(step, t, prints, [a[0], a[1], rig.standingAnkleZ], false);
    return;
  }
  // At rest after a balance step: the foot the body is not over steps back beside the other, as in guard.
  const speed = Math.hypot(comVel[0], comVel[1]);
  if (step.phase !== 'stepped' || t - step.t0 < RETURN_AFTER_S || speed > RETURN_BELOW_MPS) return;
  if (outside > -RETURN_INSIDE_M) return;
  const foot = swingFootFor(cp, com, prints);
  const stance = prints[1 - foot];
  // Only with the body already over the stance sole: lifted with it between the feet, the VH fell (the legs cannot
  // carry the weight over; the ground force alone did not either).
  const over = nearestOnSole([com[0], com[1]], stance, rig.sole);
  if (Math.hypot(over[0] - com[0], over[1] - com[1]) > 0) return;
  step.foot = foot;
  // The centre of mass over the stance foot's sole while the other swings.
  const [x, y] = soleCentre(stance, rig.sole);
  step.comShift = [x - rig.comTarget[0], y - rig.comTarget[1]];
  const w = rig.guardAnkleWidth;
  const side = step.foot === 0 ? 1 : -1;
  const a = stance.ankle;
  startSwing(step, t, prints, [a[0] + side * w[0], a[1] + side * w[1], rig.standingAnkleZ], true);
}

function startSwing(step: StepState, t: number, prints: readonly [FootPrint, FootPrint], to: Vec3, returning: boolean) {
  step.phase = 'swing';
  step.t0 = t;
  step.from = [...prints[step.foot].ankle];
  step.to = [...to];
  step.planted = [[...prints[0].ankle], [...prints[1].ankle]];
  step.returning = returning;
}

/** After a balance step the feet go back into the guard stance once the body has stood this long, s, this still. */
const RETURN_AFTER_S = 0.6;
const RETURN_BELOW_MPS = 0.1;
/** ... and with its capture point at least this far inside the feet, m. */
const RETURN_INSIDE_M = 0.03;

/** How long a landed step stands before the next may start, s. */
const SETTLE_S = 0.3;
/** The swing foot's target follows the capture point for this share of the swing, then stays. */
const AIM_SHARE = 0.6;
/** The swing foot is down when its ankle is this near its standing height (from this share of the swing), m; or, at the latest, at LAND_BY_SHARE. */
const LANDED_WITHIN_M = 0.01;
const LAND_FROM_SHARE = 0.9;
const LAND_BY_SHARE = 1.6;
/** Past the swing's end the foot is pressed this far below the floor, so it lands and bears weight, m. */
const PRESS_M = 0.03;

/** How much lower the stepping VH stands: lowered over the first half of the swing, kept after the step, m. */
function stepDropM(view: BodyView, rig: TorqueRig, step: StepState): number {
  const b = rig.balance;
  if (step.phase === 'guard') return 0;
  if (step.phase === 'stepped') return b.stepDropM;
  const s = clamp((view.time - step.t0) / (DROP_SHARE * b.stepSwingS), 0, 1);
  return b.stepDropM * s * s * (3 - 2 * s);
}
const DROP_SHARE = 0.5;

/**
 * The legs' joint targets of a stepping VH (inverse kinematics, control/leg-ik.ts): the swing foot on its way, each
 * stance leg holding the waist upright at the stepping height over where its foot stands.
 */
function steppingLegTargets(
  view: BodyView,
  rig: TorqueRig,
  step: StepState,
  load: readonly [number, number],
  dropM: number,
  out: Map<number, LegTarget>,
): void {
  const b = rig.balance;
  const waist = view.origin(rig.base.waist, new Float64Array(3));
  const q = view.quat(rig.base.waist, new Float64Array(4));
  const set = (leg: Leg, d: Vec3, ahead: Vec3 | undefined, stiffness: number, turn: boolean) => {
    // The foot level first: its hip rotation turns the bent knee's plane, which the leg's angles must allow for.
    const hipRotationRad = levelFoot(view, rig, leg, out, stiffness, turn);
    const now = legAngles(d, rig.thighM, rig.shankM, leg.side, hipRotationRad);
    const next = ahead && legAngles(ahead, rig.thighM, rig.shankM, leg.side, hipRotationRad);
    (Object.keys(now) as (keyof LegAngles)[]).forEach((k) => {
      const rate = next ? (next[k] - now[k]) / AHEAD_S : 0;
      out.set(leg[JOINT_OF[k]], { rad: now[k], radPerS: rate, stiffness });
    });
  };
  rig.legs.forEach((leg, k) => {
    if (step.phase === 'swing' && step.foot === k) {
      const hip = view.origin(leg.thigh, new Float64Array(3));
      const at = (t: number): Vec3 => {
        const share = (t - step.t0) / b.stepSwingS;
        const a = swingAnkle(step.from, step.to, b.stepLiftM, share);
        if (share >= 1) a[2] -= PRESS_M;
        return rotateInverse(q, [a[0] - hip[0], a[1] - hip[1], a[2] - hip[2]]);
      };
      set(leg, at(view.time), at(view.time + AHEAD_S), SWING_STIFFNESS, true);
    } else {
      const a = step.planted[k];
      const o = leg.hipOffset;
      const z = rig.standingWaistZ - dropM;
      const upright: Vec3 = [a[0] - waist[0] - o[0], a[1] - waist[1] - o[1], a[2] - z - o[2]];
      // A loaded leg rights the pelvis over its foot; a light one, held to the upright pelvis as stiffly, would be
      // swung by a tilted pelvis instead and drag its foot, so it holds the foot where it stands, by its load.
      const hip = view.origin(leg.thigh, new Float64Array(3));
      const asIs = rotateInverse(q, [a[0] - hip[0], a[1] - hip[1], a[2] - hip[2]]);
      const w = clamp(2 * load[leg.side === 'left' ? 0 : 1], 0, 1);
      set(leg, [0, 1, 2].map((i) => asIs[i] + w * (upright[i] - asIs[i])) as Vec3, undefined, 1, false);
    }
  });
}

/**
 * A stepping VH's foot kept level and pointing ahead in the world, whatever the pelvis does: the swing foot lands
 * flat on its sole, and a stance foot does not roll onto its edge. The ankle and the hip's rotation are set from the
 * foot's own tilt and yaw. Returns the hip rotation's target, rad.
 */
function levelFoot(
  view: BodyView,
  rig: TorqueRig,
  leg: Leg,
  out: Map<number, LegTarget>,
  stiffness: number,
  turn: boolean,
): number {
  const [roll, pitch, yaw] = rollPitchYaw(view.quat(leg.foot, new Float64Array(4)));
  // The joints' axes (body/mjcf.ts): plantar flexion about +y; inversion about −x on the left, +x on the right; hip
  // rotation about −z on the left, +z on the right.
  const outwards = leg.side === 'left' ? 1 : -1;
  const angle = (i: number) => view.actuatorAngle(rig.joints[i].actuator);
  const keep = (i: number, rad: number) => out.set(i, { rad, radPerS: 0, stiffness });
  keep(leg.anklePlantarFlexion, angle(leg.anklePlantarFlexion) - pitch);
  keep(leg.ankleInversion, angle(leg.ankleInversion) + outwards * roll);
  // A planted foot is not turned: its hip's rotation stays the guard's, which holds the trunk's yaw over it.
  if (!turn) return rig.joints[leg.hipRotation].guardRad;
  const rad = angle(leg.hipRotation) + outwards * yaw;
  keep(leg.hipRotation, rad);
  return rad;
}

/** A leg joint's target while stepping: angle, its rate (fed forward through the motor's damper), and the stiffness. */
interface LegTarget {
  rad: number;
  radPerS: number;
  stiffness: number;
}

const JOINT_OF: Record<keyof LegAngles, 'hipFlexion' | 'hipAbduction' | 'knee'> = {
  hipFlexionRad: 'hipFlexion',
  hipAbductionRad: 'hipAbduction',
  kneeFlexionRad: 'knee',
};
/** The swing leg's look-ahead for its target rates, s, and its stiffness over the guard's, so it keeps up. */
const AHEAD_S = 0.01;
const SWING_STIFFNESS = 3;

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

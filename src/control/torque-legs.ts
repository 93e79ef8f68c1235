// The legs of a stepping torque VH (issue 12): their joint targets by their inverse kinematics (body/leg-ik.ts) instead
// of the guard's fixed angles, which fit only the feet they stood on: the swing foot on its way, each stance leg
// holding the pelvis upright over where its foot stands, every foot kept level.
import { legAngles, type LegAngles } from '../body/leg-ik';
import { clamp, rollPitchYaw, rotateInverse, type Vec3 } from '../math/vec';
import type { BodyView } from '../physics/body-view';
import { swingAnkle } from './stepping';
import type { Leg, TorqueRig } from './torque-rig';
import type { StepState } from './torque-step';

/** Past the swing's end the foot is pressed this far below the floor, so it lands and bears weight, m. */
const PRESS_M = 0.03;

/**
 * The legs' joint targets of a stepping VH (inverse kinematics, body/leg-ik.ts): the swing foot on its way, each
 * stance leg holding the waist upright at the stepping height over where its foot stands.
 */
export function steppingLegTargets(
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
export interface LegTarget {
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

// The torque VH's balance step as a state machine (issue 12): in guard; one foot swinging to where the capture point
// will be (control/stepping.ts); both down where the step put them; back into guard. Its state lives in
// mjData.userdata, so snapshots, the replay and Sim β carry a step in progress.
import { clamp, type Vec3 } from '../math/vec';
import type { BodyView } from '../physics/body-view';
import {
  betweenSoles,
  capturePoint,
  landingAnkle,
  nearestOnSole,
  outsideSupportM,
  pendulumOmega,
  soleCentre,
  swingFootFor,
  type FootPrint,
} from './stepping';
import { soleLowestZ, type TorqueRig } from './torque-rig';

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
export function readStep(view: BodyView): StepState {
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

export function writeStep(view: BodyView, s: StepState): void {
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

/**
 * The one foot on the floor when the other is off it (the body rolled over onto one foot): a wrench on a foot in
 * the air would only swing its leg. A foot is down while its sole's lowest corner is: a foot tipped onto its heel or
 * toe still stands, and bears weight.
 */
export function loneFootDown(view: BodyView, rig: TorqueRig): 0 | 1 | undefined {
  const up = rig.feet.map((f) => soleLowestZ(view, f, rig.soleHalfAxes) > rig.standingSoleZ + OFF_FLOOR_M);
  return up[0] === up[1] ? undefined : up[0] ? 1 : 0;
}
/** A sole whose lowest corner is this far above where it stands is off the floor, m. */
const OFF_FLOOR_M = 0.01;

/** Start a step when the capture point leaves the feet; aim it while it swings; end it when the foot is down. */
export function advanceStep(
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
  // The weight goes over the stance foot's sole first, and stays there while the other swings: lifted with the body
  // between the feet, the VH fell (the legs cannot carry the weight over; the ground force alone did not either).
  const [x, y] = soleCentre(stance, rig.sole);
  step.comShift = [x - rig.comTarget[0], y - rig.comTarget[1]];
  if (outsideSupportM([com[0], com[1]], [stance], rig.sole) > OVER_SOLE_M) return;
  step.foot = foot;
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
/**
 * The centre of mass is over the stance sole for the swing back when it is at most this far outside its edge, m: the
 * feet's centre of pressure cannot carry it right over (it stopped 8 mm short).
 */
const OVER_SOLE_M = 0.01;

/** How long a landed step stands before the next may start, s. */
const SETTLE_S = 0.3;
/** The swing foot's target follows the capture point for this share of the swing, then stays. */
const AIM_SHARE = 0.6;
/** The swing foot is down when its ankle is this near its standing height (from this share of the swing), m; or, at the latest, at LAND_BY_SHARE. */
const LANDED_WITHIN_M = 0.01;
const LAND_FROM_SHARE = 0.9;
const LAND_BY_SHARE = 1.6;

/** How much lower the stepping VH stands: lowered over the first half of the swing, kept after the step, m. */
export function stepDropM(view: BodyView, rig: TorqueRig, step: StepState): number {
  const b = rig.balance;
  if (step.phase === 'guard') return 0;
  if (step.phase === 'stepped') return b.stepDropM;
  const s = clamp((view.time - step.t0) / (DROP_SHARE * b.stepSwingS), 0, 1);
  return b.stepDropM * s * s * (3 - 2 * s);
}
const DROP_SHARE = 0.5;

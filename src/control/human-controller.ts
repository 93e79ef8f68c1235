// The controller of one human, a pure step function of (view, rig, command): pelvis hold, posture hold and
// task-space PD on commanded bodies (paper 3.1, 3.7). The same code drives Sim α and Sim β.
import { hinges } from '../body/mjcf';
import { SIDES, type HumanId, type Role, type Side } from '../body/roles';
import type { BodyView } from '../physics/body-view';
import { HAND_TRACK, PELVIS_HOLD, scaleFor, type TaskGains } from './gains';
import { pdForce, pdTorque } from './pd';
import type { Quat, Vec3 } from './vec';

/** A body's PD target for this step: world position and velocity. */
export interface BodyTarget {
  role: Role;
  pos: Vec3;
  vel: Vec3;
}

/** What a human is told to do this step. Plain data, so it can be sent to Sim β. */
export interface HumanCommand {
  bodyTargets: BodyTarget[];
}

/** Per-human constants the controller needs, built once per model. */
export interface HumanRig {
  human: HumanId;
  waist: number;
  /** Pelvis hold target pose (from the guard stance). */
  pelvisPos: Vec3;
  pelvisQuat: Quat;
  /** Upper-body mode: the pelvis carries the whole weight (the paper's held pelvis). */
  carryWeightN: number;
  pelvisGains: TaskGains;
  handGains: TaskGains;
  bodies: Map<Role, number>;
  /** Posture actuators with their guard angles. */
  posture: { actuator: number; guardRad: number; side?: Side; arm: boolean }[];
}

/** Share of an arm's posture stiffness kept while its hand tracks a target, so the task spring wins. */
export const TRACKED_ARM_POSTURE_SHARE = 0.15;

export function buildRig(view: BodyView, human: HumanId, opts: { upperBody: boolean; heightM: number; weightKg: number; gravityMps2: number }): HumanRig {
  const waist = view.bodyId(human, 'waist');
  const p = view.pos(waist, new Float64Array(3));
  const q = view.quat(waist, new Float64Array(4));
  const s = scaleFor(opts.heightM, opts.weightKg);
  const scaleGains = (g: TaskGains): TaskGains => ({ kp: g.kp * s.force, kd: g.kd * s.force, kr: g.kr * s.torque, kw: g.kw * s.torque, maxForceN: g.maxForceN * s.force });
  const bodies = new Map<Role, number>();
  for (const side of SIDES) for (const l of ['hand', 'forearm', 'upper_arm'] as const) bodies.set(`${side}_${l}`, view.bodyId(human, `${side}_${l}`));
  bodies.set('head', view.bodyId(human, 'head'));
  bodies.set('chest', view.bodyId(human, 'chest'));
  bodies.set('waist', waist);
  const armJoints = new Set(['shoulder', 'elbow', 'wrist']);
  return {
    human,
    waist,
    pelvisPos: [p[0], p[1], p[2]],
    pelvisQuat: [q[0], q[1], q[2], q[3]],
    carryWeightN: opts.upperBody ? view.humanMassKg(human) * opts.gravityMps2 : 0,
    pelvisGains: scaleGains(PELVIS_HOLD),
    handGains: scaleGains(HAND_TRACK),
    bodies,
    posture: hinges(human, opts.upperBody).map((h) => ({ actuator: view.actuatorId(h.name), guardRad: h.guardRad, side: h.side, arm: armJoints.has(h.joint) })),
  };
}

const scratch = { x: new Float64Array(3), v: new Float64Array(3), q: new Float64Array(4), w: new Float64Array(3) };
const ZERO: Vec3 = [0, 0, 0];

/** Writes this human's wrenches (added to xfrc_applied) and posture targets (ctrl) for the coming step. */
export function controlHuman(view: BodyView, rig: HumanRig, cmd: HumanCommand): void {
  const { x, v, q, w } = scratch;
  const g = rig.pelvisGains;
  view.pos(rig.waist, x);
  view.vel(rig.waist, v);
  view.quat(rig.waist, q);
  view.angVel(rig.waist, w);
  const f = pdForce(x, v, rig.pelvisPos, ZERO, g.kp, g.kd, g.maxForceN);
  f[2] += rig.carryWeightN;
  view.addWrench(rig.waist, f, pdTorque(q, w, rig.pelvisQuat, ZERO, g.kr, g.kw));

  const trackedSides = new Set<Side>();
  for (const t of cmd.bodyTargets) {
    const body = rig.bodies.get(t.role);
    if (body === undefined) continue;
    const gains = rig.handGains;
    view.pos(body, x);
    view.vel(body, v);
    view.addWrench(body, pdForce(x, v, t.pos, t.vel, gains.kp, gains.kd, gains.maxForceN), ZERO);
    if (t.role.endsWith('_hand') || t.role.endsWith('_forearm')) trackedSides.add(t.role.startsWith('left') ? 'left' : 'right');
  }

  for (const p of rig.posture) {
    const relaxed = p.arm && p.side !== undefined && trackedSides.has(p.side);
    // A position actuator pulls with kp·(ctrl − q); moving ctrl towards q scales its spring down.
    const now = relaxed ? view.actuatorAngle(p.actuator) : p.guardRad;
    view.setCtrl(p.actuator, now + (relaxed ? TRACKED_ARM_POSTURE_SHARE : 1) * (p.guardRad - now));
  }
}

// The controller of one human, a pure step function of (view, rig, command): pelvis hold, posture hold and
// task-space PD on commanded bodies (paper 3.1, 3.7). The same code drives Sim α and Sim β.
import { hinges } from '../body/mjcf';
import { SIDES, type HumanId, type Role } from '../body/roles';
import type { BodyView } from '../physics/body-view';
import { scaleFor } from '../body/posture';
import type { ControlGains, TaskGains } from './gains';
import { pdForce, pdTorque } from './pd';
import type { Quat, Vec3 } from '../math/vec';

/** A body's PD target for this step: world position and velocity. */
export interface BodyTarget {
  role: Role;
  pos: Vec3;
  vel: Vec3;
  /** A guard that braces: the stiffer, stronger guard gains instead of the hand's. */
  brace?: boolean;
  /** At most this force, N (below the gains' own limit). */
  maxForceN?: number;
}

/**
 * An avatar hand touching the VH presses on it with at most this, N (ours, issue 23): the user's hand is an input
 * (a mouse, SPIDAR-H, a punch's path), not a muscle, and 250 N held against a guard for 0.1 s threw the torque VH.
 * The fist's impact (its momentum) is not limited.
 */
export const AVATAR_PRESS_MAX_N = 80;

/** The avatar's command with each target of a body touching the VH held to AVATAR_PRESS_MAX_N. */
export function pressingAtMost(cmd: HumanCommand, touching: ReadonlySet<Role>): HumanCommand {
  if (!touching.size || !cmd.bodyTargets.some((t) => touching.has(t.role))) return cmd;
  return {
    bodyTargets: cmd.bodyTargets.map((t) => (touching.has(t.role) ? { ...t, maxForceN: AVATAR_PRESS_MAX_N } : t)),
  };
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
  headGains: TaskGains;
  chestGains: TaskGains;
  guardGains: TaskGains;
  bodies: Map<Role, number>;
  /** Posture actuators with their guard angles and the group a task target relaxes. */
  posture: { actuator: number; guardRad: number; group: PostureGroup }[];
}

/** Joints a task target relaxes: an arm for its hand or forearm, the trunk (waist, neck) for head or chest. */
export type PostureGroup = 'left_arm' | 'right_arm' | 'trunk' | 'legs';

/** Share of a group's posture stiffness kept while one of its bodies tracks a target, so the task spring wins. */
export const TRACKED_POSTURE_SHARE = 0.15;

export function groupOfTarget(role: Role): PostureGroup | undefined {
  if (role === 'head' || role === 'chest') return 'trunk';
  if (role.endsWith('_hand') || role.endsWith('_forearm')) return role.startsWith('left') ? 'left_arm' : 'right_arm';
  return undefined;
}

/** The task gains a body target is tracked with: a braced guard's, else its body's (head, chest, hand or forearm). */
export function targetGains(rig: HumanRig, t: BodyTarget): TaskGains {
  const g = t.brace
    ? rig.guardGains
    : t.role === 'head'
      ? rig.headGains
      : t.role === 'chest'
        ? rig.chestGains
        : rig.handGains;
  return t.maxForceN === undefined ? g : { ...g, maxForceN: Math.min(g.maxForceN, t.maxForceN) };
}

export function buildRig(
  view: BodyView,
  human: HumanId,
  opts: { upperBody: boolean; heightM: number; weightKg: number; gravityMps2: number },
  gains: ControlGains,
): HumanRig {
  const waist = view.bodyId(human, 'waist');
  const p = view.pos(waist, new Float64Array(3));
  const q = view.quat(waist, new Float64Array(4));
  const s = scaleFor(opts.heightM, opts.weightKg);
  const scaleGains = (g: TaskGains): TaskGains => ({
    kp: g.kp * s.force,
    kd: g.kd * s.force,
    kr: g.kr * s.torque,
    kw: g.kw * s.torque,
    maxForceN: g.maxForceN * s.force,
  });
  const bodies = new Map<Role, number>();
  for (const side of SIDES)
    for (const l of ['hand', 'forearm', 'upper_arm'] as const)
      bodies.set(`${side}_${l}`, view.bodyId(human, `${side}_${l}`));
  bodies.set('head', view.bodyId(human, 'head'));
  bodies.set('chest', view.bodyId(human, 'chest'));
  bodies.set('waist', waist);
  const armJoints = new Set(['shoulder', 'elbow', 'wrist']);
  const trunkJoints = new Set(['waist', 'neck']);
  return {
    human,
    waist,
    pelvisPos: [p[0], p[1], p[2]],
    pelvisQuat: [q[0], q[1], q[2], q[3]],
    carryWeightN: opts.upperBody ? view.humanMassKg(human) * opts.gravityMps2 : 0,
    pelvisGains: scaleGains(gains.pelvis),
    handGains: scaleGains(gains.hand),
    headGains: scaleGains(gains.head),
    chestGains: scaleGains(gains.chest),
    guardGains: scaleGains(gains.guard),
    bodies,
    posture: hinges(human, opts.upperBody).map((h) => ({
      actuator: view.actuatorId(h.name),
      guardRad: h.guardRad,
      group: armJoints.has(h.joint) ? (`${h.side}_arm` as PostureGroup) : trunkJoints.has(h.joint) ? 'trunk' : 'legs',
    })),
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
  // A waist target (a step back) moves the pelvis hold itself: the hold carries the body, so a second PD would fight it.
  const moved = cmd.bodyTargets.find((t) => t.role === 'waist');
  const f = pdForce(x, v, moved?.pos ?? rig.pelvisPos, moved?.vel ?? ZERO, g.kp, g.kd, g.maxForceN);
  f[2] += rig.carryWeightN;
  view.addWrench(rig.waist, f, pdTorque(q, w, rig.pelvisQuat, ZERO, g.kr, g.kw));

  const relaxedGroups = new Set<PostureGroup>();
  for (const t of cmd.bodyTargets) {
    const body = rig.bodies.get(t.role);
    if (body === undefined || t === moved) continue;
    const group = groupOfTarget(t.role);
    const gains = targetGains(rig, t);
    view.pos(body, x);
    view.vel(body, v);
    view.addWrench(body, pdForce(x, v, t.pos, t.vel, gains.kp, gains.kd, gains.maxForceN), ZERO);
    if (group) relaxedGroups.add(group);
  }

  for (const p of rig.posture) {
    const relaxed = relaxedGroups.has(p.group);
    // A position actuator pulls with kp·(ctrl − q); moving ctrl towards q scales its spring down.
    const now = relaxed ? view.actuatorAngle(p.actuator) : p.guardRad;
    view.setCtrl(p.actuator, now + (relaxed ? TRACKED_POSTURE_SHARE : 1) * (p.guardRad - now));
  }
}

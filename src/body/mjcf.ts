// Generates the boxing scene's MJCF from the body parameter table, height and weight (paper 2.3, appendix A).
import { BALANCED_ARMS_DEG, BALANCED_STANCE, GUARD_STANCE_DEG } from './guard-stance';
import { legAngles } from './leg-ik';
import { halfAxesM, layout, linkMassKg, defaultDistanceM } from './layout';
import { BODY_PARAMS, type JointName, type LinkName, type Vec3 } from './params';
import { JOINT_STRENGTH_NM } from './strength';
import { bodyName, jointName, type HumanId, type Side, SIDES } from './roles';
import {
  POSTURE_DAMPING_RATIO_S,
  POSTURE_STIFFNESS_NM_PER_RAD,
  standingJointGains,
  REFERENCE_HEIGHT_M,
  REFERENCE_WEIGHT_KG,
  scaleFor,
} from './posture';

export interface SceneOptions {
  heightM: number;
  weightKg: number;
  /** VH–avatar pelvis distance along x, metres; undefined = the avatar's straight arm reaches the VH's head. */
  distanceM?: number;
  /** The paper's experiment: upper bodies only, pelvis held. */
  upperBody: boolean;
  timestepS: number;
  /** How the VH is held up and moved in full-body mode (DEFAULT_SCENE: torque); undefined = 'pelvis hold'. Upper bodies keep the hold. */
  vhControl?: VhControl;
  /** MuJoCo's no-slip pass after the contact solver (default on; Sim β at a coarser step leaves it out: sim-beta-scene.ts). */
  noSlip?: boolean;
}

/** The VH's control: the pelvis hold and task-space forces (paper mode), or joint torques only (issue 12). */
export const VH_CONTROLS = ['pelvis hold', 'torque'] as const;
export type VhControl = (typeof VH_CONTROLS)[number];

/** Whether the VH of this scene has motors and runs on joint torques alone. */
export function vhOnTorques(opts: SceneOptions): boolean {
  return opts.vhControl === 'torque' && !opts.upperBody;
}

/** A hinge's motor limit, N·m, for a human of this size. */
export function strengthNm(h: HingeInfo, opts: SceneOptions): number {
  return JOINT_STRENGTH_NM[h.joint][h.dof] * scaleFor(opts.heightM, opts.weightKg).torque;
}

export const DEFAULT_SCENE: SceneOptions = {
  heightM: REFERENCE_HEIGHT_M,
  weightKg: REFERENCE_WEIGHT_KG,
  upperBody: false,
  timestepS: 0.001,
  vhControl: 'torque',
};

/** Collision bits: a human's geoms touch the other human and the floor, never themselves. */
const CONTACT_BITS: Record<HumanId | 'floor', { contype: number; conaffinity: number }> = {
  vh: { contype: 1, conaffinity: 2 },
  avatar: { contype: 2, conaffinity: 1 },
  floor: { contype: 4, conaffinity: 3 },
};

const COLOURS: Record<HumanId, { skin: string; cloth: string }> = {
  vh: { skin: '0.85 0.67 0.55 1', cloth: '0.70 0.15 0.15 1' },
  avatar: { skin: '0.80 0.66 0.58 1', cloth: '0.15 0.30 0.70 1' },
};

const CLOTHED: ReadonlySet<LinkName> = new Set(['chest', 'waist', 'thigh']);

interface JointSpec {
  joint: JointName;
  child: LinkName;
}

/** Parent → children of the body tree, each with the joint that connects it. */
const TREE: Record<LinkName, JointSpec[]> = {
  waist: [
    { joint: 'waist', child: 'chest' },
    { joint: 'hip', child: 'thigh' },
  ],
  chest: [
    { joint: 'neck', child: 'head' },
    { joint: 'shoulder', child: 'upper_arm' },
  ],
  upper_arm: [{ joint: 'elbow', child: 'forearm' }],
  forearm: [{ joint: 'wrist', child: 'hand' }],
  thigh: [{ joint: 'knee', child: 'shank' }],
  shank: [{ joint: 'ankle', child: 'foot' }],
  foot: [{ joint: 'toe', child: 'toe' }],
  head: [],
  hand: [],
  toe: [],
};

const BILATERAL: ReadonlySet<JointName> = new Set(['shoulder', 'elbow', 'wrist', 'hip', 'knee', 'ankle', 'toe']);
const LEG_JOINTS: ReadonlySet<JointName> = new Set(['hip', 'knee', 'ankle', 'toe']);

/** A rotation axis mirrored in the sagittal plane (axial vector: x and z flip). */
export function mirrorAxis(a: Vec3): Vec3 {
  return [-a[0], a[1], -a[2]];
}

function fmt(n: number): string {
  const r = Math.abs(n) < 5e-13 ? 0 : n;
  return Number(r.toPrecision(10)).toString();
}
const v3 = (v: readonly number[]) => v.map(fmt).join(' ');

export interface HingeInfo {
  name: string;
  joint: JointName;
  dof: string;
  side?: Side;
  guardRad: number;
}

/** The hinges of one human in MJCF order; `balanced`: the stance of a human on its own feet (torque control). */
export function hinges(human: HumanId, upperBody: boolean, balanced = false): HingeInfo[] {
  const out: HingeInfo[] = [];
  const legs = balanced ? { left: balancedLegRad('left'), right: balancedLegRad('right') } : undefined;
  const visit = (link: LinkName, side?: Side) => {
    for (const { joint, child } of TREE[link]) {
      if (upperBody && LEG_JOINTS.has(joint)) continue;
      const sides: (Side | undefined)[] = BILATERAL.has(joint) && side === undefined ? [...SIDES] : [side];
      const key = (dof: string) => `${joint}/${dof}`;
      const guardDeg = (dof: string) =>
        (balanced ? BALANCED_ARMS_DEG[key(dof)] : undefined) ?? GUARD_STANCE_DEG[joint][dof];
      for (const s of sides) {
        for (const dof of BODY_PARAMS.joints[joint].dofs) {
          out.push({
            name: jointName(human, joint, dof.name, s),
            joint,
            dof: dof.name,
            side: s,
            guardRad: (legs && s ? legs[s][key(dof.name)] : undefined) ?? guardDeg(dof.name) * (Math.PI / 180),
          });
        }
        visit(child, s);
      }
    }
  };
  visit('waist');
  return out;
}

function bodyXml(human: HumanId, link: LinkName, side: Side | undefined, opts: SceneOptions, indent: string): string {
  const lay = layout(opts.heightM);
  const mirrorY = (v: Vec3): Vec3 => (side === 'right' ? [v[0], -v[1], v[2]] : v);
  const role = side ? `${side}_${link}` : link;
  const colour = CLOTHED.has(link) ? COLOURS[human].cloth : COLOURS[human].skin;
  const bits = CONTACT_BITS[human];
  const lines: string[] = [];
  // A VH on its own feet stands on soles: an ellipsoid touches the floor at a point, and a foot cannot balance on one.
  const sole = link === 'foot' && human === 'vh' && vhOnTorques(opts);
  const g =
    `<geom name="${bodyName(human, role as never)}" type="${sole ? 'box' : 'ellipsoid'}" size="${v3(halfAxesM(link, opts.heightM))}" ` +
    `pos="${v3(mirrorY(lay.place[link].geomPos))}" mass="${fmt(linkMassKg(link, opts.weightKg))}" ` +
    `contype="${bits.contype}" conaffinity="${bits.conaffinity}" rgba="${colour}"/>`;
  lines.push(`${indent}  ${g}`);
  for (const { joint, child } of TREE[link]) {
    if (opts.upperBody && LEG_JOINTS.has(joint)) continue;
    const sides: (Side | undefined)[] = BILATERAL.has(joint) && side === undefined ? [...SIDES] : [side];
    for (const s of sides) {
      const childRole = s ? `${s}_${child}` : child;
      const pos = lay.place[child].pos;
      const p: Vec3 = s === 'right' ? [pos[0], -pos[1], pos[2]] : pos;
      lines.push(`${indent}  <body name="${bodyName(human, childRole as never)}" pos="${v3(p)}">`);
      for (const dof of BODY_PARAMS.joints[joint].dofs) {
        const axis = s === 'right' ? mirrorAxis(dof.axis) : dof.axis;
        lines.push(
          `${indent}    <joint name="${jointName(human, joint, dof.name, s)}" axis="${v3(axis)}" range="${v3(dof.rangeDeg)}"/>`,
        );
      }
      lines.push(bodyXml(human, child, s, opts, `${indent}  `));
      lines.push(`${indent}  </body>`);
    }
  }
  return lines.join('\n');
}

/** Pelvis height in the guard stance: straight legs, lifted a little by the hip abduction. */
export function guardWaistHeightM(opts: SceneOptions): number {
  const lay = layout(opts.heightM);
  const legLength = lay.waistHeightM + lay.place.thigh.pos[2];
  const abduction = (GUARD_STANCE_DEG.hip.abduction * Math.PI) / 180;
  return lay.waistHeightM - (opts.upperBody ? 0 : legLength * (1 - Math.cos(abduction)));
}

/** The stance of a VH on its own feet (torque control): each ankle, from its hip, as a share of the leg's length. */
function balancedAnkleShares(side: Side): Vec3 {
  const b = BALANCED_STANCE;
  const across = Math.sin((GUARD_STANCE_DEG.hip.abduction * Math.PI) / 180);
  const down = Math.sqrt(b.reachShare * b.reachShare - b.feetBackShare * b.feetBackShare - across * across);
  return [-b.feetBackShare, side === 'left' ? across : -across, -down];
}

/** The leg hinges' angles of the balanced stance, rad, by `joint/dof`: the leg's inverse kinematics, feet flat. */
function balancedLegRad(side: Side): Record<string, number> {
  const { thighM, shankM } = layout(REFERENCE_HEIGHT_M);
  const a = balancedAnkleShares(side).map((x) => x * (thighM + shankM)) as Vec3;
  const leg = legAngles(a, thighM, shankM, side);
  return {
    'hip/flexion': leg.hipFlexionRad,
    'hip/abduction': leg.hipAbductionRad,
    'knee/flexion': leg.kneeFlexionRad,
    // Flat on the floor: the ankle undoes the leg's pitch and roll.
    'ankle/plantar_flexion': leg.hipFlexionRad - leg.kneeFlexionRad,
    'ankle/inversion': leg.hipAbductionRad,
  };
}

/** The VH's pelvis height standing on its own feet: its hips as far above its ankles as the stance puts them. */
function balancedWaistHeightM(opts: SceneOptions): number {
  const lay = layout(opts.heightM);
  return lay.waistHeightM - (lay.thighM + lay.shankM) * (1 + balancedAnkleShares('left')[2]);
}

export function sceneDistanceM(opts: SceneOptions): number {
  return opts.distanceM ?? defaultDistanceM(opts.heightM);
}

export interface HumanPlacement {
  pos: Vec3;
  /** MuJoCo quaternion (w x y z) of the human frame in the world. */
  quat: [number, number, number, number];
}

/** VH at the origin facing +x; avatar at (D, 0) facing −x (docs/design-notes.md §2). */
export function humanPlacement(human: HumanId, opts: SceneOptions): HumanPlacement {
  const z = human === 'vh' && vhOnTorques(opts) ? balancedWaistHeightM(opts) : guardWaistHeightM(opts);
  return human === 'vh'
    ? { pos: [0, 0, z], quat: [1, 0, 0, 0] }
    : { pos: [sceneDistanceM(opts), 0, z], quat: [0, 0, 0, 1] };
}

function humanXml(human: HumanId, opts: SceneOptions): string {
  const pl = humanPlacement(human, opts);
  return [
    `    <body name="${bodyName(human, 'waist')}" pos="${v3(pl.pos)}" quat="${v3(pl.quat)}">`,
    `      <freejoint name="${human}/root"/>`,
    bodyXml(human, 'waist', undefined, opts, '    '),
    '    </body>',
  ].join('\n');
}

function actuatorsXml(human: HumanId, opts: SceneOptions): string {
  const scale = scaleFor(opts.heightM, opts.weightKg).torque;
  const motors = human === 'vh' && vhOnTorques(opts);
  return hinges(human, opts.upperBody)
    .map((h) => {
      if (motors) {
        // A torque motor (force = ctrl) with the joint damper as its velocity term: force = ctrl − kd·q̇, capped.
        const r = fmt(strengthNm(h, opts));
        const kd = fmt(standingJointGains(h.joint, opts.heightM, opts.weightKg).kdNmsPerRad);
        return `    <general name="${h.name}" joint="${h.name}" gainprm="1" biastype="affine" biasprm="0 0 -${kd}" forcerange="-${r} ${r}"/>`;
      }
      const kp = POSTURE_STIFFNESS_NM_PER_RAD[h.joint] * scale;
      return `    <position name="${h.name}" joint="${h.name}" kp="${fmt(kp)}" kv="${fmt(kp * POSTURE_DAMPING_RATIO_S)}"/>`;
    })
    .join('\n');
}

function keyframeXml(opts: SceneOptions): string {
  const qpos: number[] = [];
  const ctrl: number[] = [];
  for (const human of ['vh', 'avatar'] as const) {
    const pl = humanPlacement(human, opts);
    qpos.push(...pl.pos, ...pl.quat);
    for (const h of hinges(human, opts.upperBody, human === 'vh' && vhOnTorques(opts))) {
      qpos.push(h.guardRad);
      // A motor's control is a torque: none until the controller's first step.
      ctrl.push(human === 'vh' && vhOnTorques(opts) ? 0 : h.guardRad);
    }
  }
  return `    <key name="guard" qpos="${v3(qpos)}" ctrl="${v3(ctrl)}"/>`;
}

/** Numbers the VH's torque controller keeps in mjData.userdata (its step: control/torque-controller.ts). */
export const VH_CONTROLLER_STATE_SIZE = 18;

/** No-slip iterations: they keep the standing humans from creeping (1 mm/s without). */
const NO_SLIP_ITERATIONS = 2;

export function generateSceneMjcf(opts: SceneOptions): string {
  const mode = opts.upperBody
    ? 'upper bodies, pelvis held'
    : vhOnTorques(opts)
      ? 'full bodies, VH on motors'
      : 'full bodies';
  return `<!-- Generated by src/body/mjcf.ts from models/body-params.json; do not edit. ${fmt(opts.heightM)} m, ${fmt(opts.weightKg)} kg, ${mode}. -->
<mujoco model="reactive-virtual-human">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="${fmt(opts.timestepS)}" integrator="implicitfast" noslip_iterations="${opts.noSlip === false ? 0 : NO_SLIP_ITERATIONS}"/>
  <size nuserdata="${vhOnTorques(opts) ? VH_CONTROLLER_STATE_SIZE : 0}"/>
  <default>
    <joint type="hinge" armature="0.01" damping="0.2"/>
    <geom friction="0.9 0.01 0.001" solref="0.01 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="6 6 0.1" contype="${CONTACT_BITS.floor.contype}" conaffinity="${CONTACT_BITS.floor.conaffinity}" rgba="0.55 0.55 0.52 1"/>
${humanXml('vh', opts)}
${humanXml('avatar', opts)}
  </worldbody>
  <actuator>
${actuatorsXml('vh', opts)}
${actuatorsXml('avatar', opts)}
  </actuator>
  <keyframe>
${keyframeXml(opts)}
  </keyframe>
</mujoco>
`;
}

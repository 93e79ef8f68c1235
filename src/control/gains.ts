// Every task-space controller gain in one place, with units, for the reference human (1.70 m, 65 kg).
// Gains scale with the human's mass and size (body/posture.ts: scaleFor) so a heavier or taller model behaves
// alike. The flat settings of them (GAIN_SPECS) are declared here once; docs/settings.md is generated from them.
import { BODY_PARAMS, type LinkName } from '../body/params';
import { REFERENCE_WEIGHT_KG } from '../body/posture';
import { defaultsOf, num, type ValuesOf } from '../schema/param';

export interface TaskGains {
  /** Position spring, N/m. */
  kp: number;
  /** Velocity damper, N·s/m. */
  kd: number;
  /** Orientation spring, N·m/rad. */
  kr: number;
  /** Angular damper, N·m·s/rad. */
  kw: number;
  /** Control force cap, N (original implementation: a reach gives up above 350 N). */
  maxForceN: number;
}

/** Pelvis hold: small gains give the waist some freedom (paper 3.1). */
export const PELVIS_HOLD: TaskGains = { kp: 3000, kd: 300, kr: 600, kw: 40, maxForceN: 1500 };

/** Head reaching (the dodge, paper 3.6): about 30 rad/s for the 4.5 kg head. */
export const HEAD_REACH: TaskGains = { kp: 4000, kd: 180, kr: 0, kw: 0, maxForceN: 600 };

/** Chest reaching (the dodge): about 27 rad/s for the 20 kg chest against the pelvis hold. */
export const CHEST_REACH: TaskGains = { kp: 15000, kd: 700, kr: 0, kw: 0, maxForceN: 2000 };

/** Hand tracking / reaching (paper 3.1, 3.7). */
export const HAND_TRACK: TaskGains = { kp: 4000, kd: 120, kr: 0, kw: 0, maxForceN: 250 };

/**
 * A braced guard (ours): the guarding forearm and hand hold their target twice as stiffly as a reach, with the
 * strength of an arm braced against the body (docs/body-strength.md), so a fist that meets the guard is stopped.
 */
export const GUARD_BRACE: TaskGains = { kp: 8000, kd: 200, kr: 0, kw: 0, maxForceN: 500 };

/** Balance on the VH's own feet (torque control, issue 12): the ground force its legs ask for. */
export interface BalanceGains {
  /** Horizontal centre-of-mass spring, N/m, and damper, N·s/m (≈ 5 rad/s, critically damped, for 65 kg). */
  comKp: number;
  comKd: number;
  /** Vertical centre-of-mass spring and damper, N/m and N·s/m. */
  heightKp: number;
  heightKd: number;
  /** The least share of the weight each foot keeps, so that friction holds it where it stands. */
  minFootLoadShare: number;
  /** How far a waist target (a step back) may move the centre of mass, and the chest and head with it, m. */
  comShiftMaxM: number;
  /** A balance step (control/stepping.ts): it starts when the capture point is this far outside the feet, m. */
  stepTriggerM: number;
  /** The swing's duration, s, and the swing foot's lift, m. */
  stepSwingS: number;
  stepLiftM: number;
  /** How much lower the centre of mass goes while stepping (bent knees, so the swing leg reaches the floor), m. */
  stepDropM: number;
  /** The stepping geometry: least width between the ankles, longest step, the sole beyond the capture point, m. */
  stepMinWidthM: number;
  stepMaxLengthM: number;
  stepBeyondM: number;
  /** How far outwards of the capture point the stepping sole's centre lands sideways, m. */
  stepSideBeyondM: number;
  /** The least share of the weight each foot keeps once the VH steps: the body must be able to go over onto one. */
  steppingMinFootLoadShare: number;
}

export const BALANCE: BalanceGains = {
  comKp: 1600,
  comKd: 650,
  heightKp: 3000,
  heightKd: 300,
  minFootLoadShare: 0.15,
  comShiftMaxM: 0.04,
  stepTriggerM: 0.03,
  stepSwingS: 0.3,
  stepLiftM: 0.05,
  stepDropM: 0.03,
  stepMinWidthM: 0.22,
  stepMaxLengthM: 0.55,
  stepBeyondM: 0.03,
  stepSideBeyondM: 0.07,
  steppingMinFootLoadShare: 0.02,
};

/** The task-space gains of one human's controller, for the reference human. */
export interface ControlGains {
  pelvis: TaskGains;
  hand: TaskGains;
  head: TaskGains;
  chest: TaskGains;
  guard: TaskGains;
}

const g = { group: 'gains', rebuilds: 'model' } as const;
const springLimit = 'ours: at most 10⁵ N/m; together with the damper bounded by the step check (PD_BODIES)';

// Damper bounds: the controllers push with xfrc_applied, whose velocity term implicitfast cannot see (it is
// explicit), so a damper that removes more than twice a body's velocity in one step diverges (kd·Δt0/m < 2).
// The body's own mass is a lower bound on its effective mass (joints only add mass), so at the default
// Δt0 = 1 ms: hand 0.39 kg → 780, head 4.5 kg → 9000, chest 20 kg → 40000, waist 9.75 kg → 19500 N·s/m; the
// bounds below sit under those. The exact test, with the spring and the chosen Δt0, is the settings' cross
// check over PD_BODIES (pdStepNumber).
/** The task-space gains as flat settings (the settings panel, rvh.settings), for the reference human. */
export const GAIN_SPECS = [
  num({
    ...g,
    key: 'pelvisKp',
    default: PELVIS_HOLD.kp,
    unit: 'N/m',
    range: [1, 100_000],
    step: 100,
    label: { en: 'Pelvis kp', ja: '骨盤の kp' },
    source: `paper 3.1: small gains give the waist some freedom; ${springLimit}`,
  }),
  num({
    ...g,
    key: 'pelvisKd',
    default: PELVIS_HOLD.kd,
    unit: 'N·s/m',
    range: [0, 19_000],
    step: 10,
    label: { en: 'Pelvis kd', ja: '骨盤の kd' },
    source: 'ours: the bound keeps kd·Δt0/m < 2 for the 9.75 kg waist at Δt0 = 1 ms',
  }),
  num({
    ...g,
    key: 'pelvisKr',
    default: PELVIS_HOLD.kr,
    unit: 'N·m/rad',
    range: [1, 10_000],
    step: 10,
    label: { en: 'Pelvis kr', ja: '骨盤の kr' },
    source: 'ours: the pelvis hold’s orientation spring',
  }),
  // The waist alone (0.035 kg·m²) would allow only 70 N·m·s/rad, but it turns with the trunk on it (the 20 kg
  // chest ≈ 0.15 m above: ≈ 0.5 kg·m²), so kw·Δt0/I stays below 1 up to 500 at Δt0 = 1 ms.
  num({
    ...g,
    key: 'pelvisKw',
    default: PELVIS_HOLD.kw,
    unit: 'N·m·s/rad',
    range: [0, 500],
    step: 5,
    label: { en: 'Pelvis kw', ja: '骨盤の kw' },
    source: 'ours: the pelvis hold’s angular damper; the bound keeps kw·Δt0/I < 1 with the trunk',
  }),
  num({
    ...g,
    key: 'handKp',
    default: HAND_TRACK.kp,
    unit: 'N/m',
    range: [1, 100_000],
    step: 100,
    label: { en: 'Hand kp', ja: '手の kp' },
    source: `paper 3.1, 3.7: hand tracking and hand/forearm reaches; ${springLimit}`,
  }),
  num({
    ...g,
    key: 'handKd',
    default: HAND_TRACK.kd,
    unit: 'N·s/m',
    range: [0, 750],
    step: 5,
    label: { en: 'Hand kd', ja: '手の kd' },
    source: 'ours: the bound keeps kd·Δt0/m < 2 for the 0.39 kg hand at Δt0 = 1 ms',
  }),
  // Far above the original's 350 N and a punch's few hundred N; a larger cap would only hide a diverging PD.
  num({
    ...g,
    key: 'handMaxForceN',
    default: HAND_TRACK.maxForceN,
    unit: 'N',
    range: [1, 1000],
    step: 10,
    label: { en: 'Hand force cap', ja: '手の力の上限' },
    source: 'original: a reach gives up above 350 N of control force; here the force is capped there',
  }),
  num({
    ...g,
    key: 'headKp',
    default: HEAD_REACH.kp,
    unit: 'N/m',
    range: [1, 100_000],
    step: 100,
    label: { en: 'Head kp', ja: '頭の kp' },
    source: `ours: head reach (dodge), ≈ 30 rad/s for the 4.5 kg head; ${springLimit}`,
  }),
  num({
    ...g,
    key: 'headKd',
    default: HEAD_REACH.kd,
    unit: 'N·s/m',
    range: [0, 8000],
    step: 5,
    label: { en: 'Head kd', ja: '頭の kd' },
    source: 'ours: the bound keeps kd·Δt0/m < 2 for the 4.5 kg head at Δt0 = 1 ms',
  }),
  num({
    ...g,
    key: 'chestKp',
    default: CHEST_REACH.kp,
    unit: 'N/m',
    range: [1, 100_000],
    step: 500,
    label: { en: 'Chest kp', ja: '胸の kp' },
    source: `ours: chest reach (dodge), ≈ 27 rad/s for the 20 kg chest; ${springLimit}`,
  }),
  num({
    ...g,
    key: 'chestKd',
    default: CHEST_REACH.kd,
    unit: 'N·s/m',
    range: [0, 40_000],
    step: 20,
    label: { en: 'Chest kd', ja: '胸の kd' },
    source: 'ours: the bound keeps kd·Δt0/m < 2 for the 20 kg chest at Δt0 = 1 ms',
  }),
] as const;

export type GainSettings = ValuesOf<typeof GAIN_SPECS>;

export const DEFAULT_GAIN_SETTINGS: GainSettings = defaultsOf(GAIN_SPECS);

/** Each translational PD and the body it pushes (the hand gains also drive the heavier forearm). */
export const PD_BODIES = [
  { spring: 'pelvisKp', damper: 'pelvisKd', link: 'waist' },
  { spring: 'handKp', damper: 'handKd', link: 'hand' },
  { spring: 'headKp', damper: 'headKd', link: 'head' },
  { spring: 'chestKp', damper: 'chestKd', link: 'chest' },
] as const satisfies readonly { spring: keyof GainSettings; damper: keyof GainSettings; link: LinkName }[];

/** A link's mass in the reference human, kg. Gains scale with mass too, so the ratios below hold at any size. */
export const referenceMassKg = (link: LinkName): number =>
  (BODY_PARAMS.links[link].massPercent / 100) * REFERENCE_WEIGHT_KG;

/**
 * The step number of a PD on mass m, pushed by xfrc_applied (explicit) and stepped by semi-implicit Euler,
 * (kp·Δt² + 2·kd·Δt)/m: by Jury's test on v′ = v − Δt(kp·x + kd·v)/m, x′ = x + Δt·v′ the step diverges
 * at 4.
 */
export function pdStepNumber(kp: number, kd: number, massKg: number, dtS: number): number {
  return (kp * dtS * dtS + 2 * kd * dtS) / massKg;
}

export function controlGains(g: GainSettings): ControlGains {
  return {
    pelvis: { ...PELVIS_HOLD, kp: g.pelvisKp, kd: g.pelvisKd, kr: g.pelvisKr, kw: g.pelvisKw },
    hand: { ...HAND_TRACK, kp: g.handKp, kd: g.handKd, maxForceN: g.handMaxForceN },
    head: { ...HEAD_REACH, kp: g.headKp, kd: g.headKd },
    chest: { ...CHEST_REACH, kp: g.chestKp, kd: g.chestKd },
    guard: GUARD_BRACE,
  };
}

export const DEFAULT_CONTROL_GAINS: ControlGains = controlGains(DEFAULT_GAIN_SETTINGS);

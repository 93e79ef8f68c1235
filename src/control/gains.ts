// Every task-space controller gain in one place, with units, for the reference human (1.70 m, 65 kg).
// Gains scale with the human's mass and size (body/posture.ts: scaleFor) so a heavier or taller model behaves alike.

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
export const HAND_TRACK: TaskGains = { kp: 4000, kd: 120, kr: 0, kw: 0, maxForceN: 350 };

/** The task-space gains of one human's controller, for the reference human. */
export interface ControlGains {
  pelvis: TaskGains;
  hand: TaskGains;
  head: TaskGains;
  chest: TaskGains;
}

/** The same gains as flat settings (the settings panel, rvh.settings); units in the names' docs. */
export interface GainSettings {
  /** Pelvis hold: N/m, N·s/m, N·m/rad, N·m·s/rad. */
  pelvisKp: number;
  pelvisKd: number;
  pelvisKr: number;
  pelvisKw: number;
  /** Hand tracking and hand/forearm reaches: N/m, N·s/m, and the force cap, N. */
  handKp: number;
  handKd: number;
  handMaxForceN: number;
  /** Head and chest reaches (the dodge): N/m, N·s/m. */
  headKp: number;
  headKd: number;
  chestKp: number;
  chestKd: number;
}

export const DEFAULT_GAIN_SETTINGS: GainSettings = {
  pelvisKp: PELVIS_HOLD.kp,
  pelvisKd: PELVIS_HOLD.kd,
  pelvisKr: PELVIS_HOLD.kr,
  pelvisKw: PELVIS_HOLD.kw,
  handKp: HAND_TRACK.kp,
  handKd: HAND_TRACK.kd,
  handMaxForceN: HAND_TRACK.maxForceN,
  headKp: HEAD_REACH.kp,
  headKd: HEAD_REACH.kd,
  chestKp: CHEST_REACH.kp,
  chestKd: CHEST_REACH.kd,
};

export function controlGains(g: GainSettings): ControlGains {
  return {
    pelvis: { ...PELVIS_HOLD, kp: g.pelvisKp, kd: g.pelvisKd, kr: g.pelvisKr, kw: g.pelvisKw },
    hand: { ...HAND_TRACK, kp: g.handKp, kd: g.handKd, maxForceN: g.handMaxForceN },
    head: { ...HEAD_REACH, kp: g.headKp, kd: g.headKd },
    chest: { ...CHEST_REACH, kp: g.chestKp, kd: g.chestKd },
  };
}

export const DEFAULT_CONTROL_GAINS: ControlGains = controlGains(DEFAULT_GAIN_SETTINGS);

/** Gains must be finite, springs positive, dampers non-negative, and the spring at most 10⁵ N/m (Δt0 stability). */
export function validateGainSettings(g: GainSettings): string[] {
  const errors: string[] = [];
  for (const [k, v] of Object.entries(g) as [keyof GainSettings, number][]) {
    const damper = k.endsWith('Kd') || k.endsWith('Kw');
    if (typeof v !== 'number' || !Number.isFinite(v)) errors.push(`${k} must be a finite number`);
    else if (damper ? v < 0 : v <= 0) errors.push(`${k} must be ${damper ? '≥ 0' : '> 0'} (got ${v})`);
    else if (k.endsWith('Kp') && v > 1e5) errors.push(`${k} must be at most 100000 N/m (got ${v})`);
  }
  return errors;
}

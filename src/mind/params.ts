// Every parameter of the predictive action model, with its unit, its default, where the default comes
// from, and the paper's constraint on it (checked by validateMindParams). docs/mind-parameters.md lists them.

export interface MindParams {
  /** Trigger (3.3): the user's hand speed above which it may be attacking, m/s. Original: 2. */
  triggerSpeedMps: number;
  /** Trigger: largest angle between the hand's velocity and the line to a VH target, rad. Original: π/8. */
  triggerAngleRad: number;
  /** Trigger: largest estimated time to contact, s. Original: 0.5. */
  triggerTimeToContactS: number;
  /** Extrapolation (appendix B): samples N in the weighted least-squares fit. Original: 10. */
  fitSamples: number;
  /** Extrapolation: polynomial degree n < N. Original: 1. */
  fitDegree: number;
  /** Extrapolation: time between samples, s. Original: the 6 ms step of the 2005 system. */
  fitSampleIntervalS: number;
  /** Sim β step Δt1, s. */
  simBetaTimestepS: number;
  /** Sim β look-ahead horizon S(CΔt1 − Δt0), s. Original: 4 sub-steps × 10 repetitions. */
  horizonS: number;
  /** Medium-importance contact: keep predicting this long for something more important, s. */
  mediumWindowS: number;
  /** Dodge p' = p + s(p − a), s > 0. */
  dodgeS: number;
  /** Dodge r = b + u(b − q), u > 0. */
  dodgeU: number;
  /** Dodge: the body moves at least this far (original: 0.25 m), m. */
  dodgeMinDistanceM: number;
  /** Dodge duration as a share of the time to contact: 1 = the paper's t1 − t0, 0.5 = the original code's. */
  dodgeTimeShare: number;
  /** Dodge: shortest reach duration (original: 0.1 s), s. */
  dodgeMinDurationS: number;
  /** Dodge (ours): share of the dodge distance added along the punch direction, a lean away. 0 = the paper's r. */
  dodgeBackShare: number;
  /** Dodge: the chest moves this share of the head's displacement (and the head the chest's). */
  dodgeFollowShare: number;
  /** Guard p' = a + s(p − a), 0 < s < 1. */
  guardS: number;
  /** Guard duration u(t1 − t0), 0 < u < s. */
  guardU: number;
  /** Guard: shortest reach duration (original: 0.05 s), s. */
  guardMinDurationS: number;
  /** Reaches hold their end point this long before the part returns to wait, s. */
  reachHoldS: number;
  /** Spontaneous attacks: probability per 6 ms (original: 0.004). */
  attackProbabilityPer6ms: number;
  /** Attack: time from choosing the target to striking (original: 0.2), s. */
  attackWindupS: number;
  /** Attack: reach duration (original: 0.5), s. */
  attackDurationS: number;
  /** Attack: random spread of the target point (each axis, ±), m, and of the duration (±), s. */
  attackTargetJitterM: number;
  attackDurationJitterS: number;
  /** Attack: probability of switching to the farther of head and chest (the paper's "randomly switched"). */
  attackSwitchProbability: number;
  /** Attack: the reach stops on a contact above this, N (original: 30). */
  attackStopContactN: number;
  /** Any reach is abandoned above this contact force, N (original: 100). */
  reachAbandonContactN: number;
  /** The VH reacts (predict=off turns the whole model off: the paper's "no reaction"). */
  predictionEnabled: boolean;
  spontaneousAttacks: boolean;
  /** Manual clock: sim time between a prediction request and its result being used, s. */
  manualClockLatencyS: number;
}

export const DEFAULT_MIND_PARAMS: MindParams = {
  triggerSpeedMps: 2,
  triggerAngleRad: Math.PI / 8,
  triggerTimeToContactS: 0.5,
  fitSamples: 10,
  fitDegree: 1,
  fitSampleIntervalS: 0.006,
  simBetaTimestepS: 0.004,
  horizonS: 0.5,
  mediumWindowS: 0.15,
  dodgeS: 0.5,
  dodgeU: 1.5,
  dodgeMinDistanceM: 0.25,
  dodgeTimeShare: 0.5,
  dodgeMinDurationS: 0.1,
  dodgeFollowShare: 0.5,
  dodgeBackShare: 0.5,
  guardS: 0.6,
  guardU: 0.4,
  guardMinDurationS: 0.05,
  reachHoldS: 0.2,
  attackProbabilityPer6ms: 0.004,
  attackWindupS: 0.2,
  attackDurationS: 0.5,
  attackTargetJitterM: 0.04,
  attackDurationJitterS: 0.1,
  attackSwitchProbability: 0.25,
  attackStopContactN: 30,
  reachAbandonContactN: 100,
  predictionEnabled: true,
  spontaneousAttacks: true,
  manualClockLatencyS: 0.01,
};

type Check = [keyof MindParams, (p: MindParams) => boolean, string];

const CHECKS: Check[] = [
  ['triggerSpeedMps', (p) => p.triggerSpeedMps > 0, 'must be > 0'],
  ['triggerAngleRad', (p) => p.triggerAngleRad > 0 && p.triggerAngleRad < Math.PI / 2, 'must be in (0, π/2)'],
  ['triggerTimeToContactS', (p) => p.triggerTimeToContactS > 0, 'must be > 0'],
  ['fitSamples', (p) => Number.isInteger(p.fitSamples) && p.fitSamples >= 2 && p.fitSamples <= 100, 'must be a whole number from 2 to 100'],
  ['fitDegree', (p) => Number.isInteger(p.fitDegree) && p.fitDegree >= 0 && p.fitDegree < p.fitSamples && p.fitDegree <= 4, 'must be a whole number with 0 ≤ n < N and n ≤ 4 (appendix B)'],
  ['fitSampleIntervalS', (p) => p.fitSampleIntervalS > 0 && p.fitSampleIntervalS <= 0.05, 'must be in (0, 0.05] s'],
  ['simBetaTimestepS', (p) => p.simBetaTimestepS >= 0.0005 && p.simBetaTimestepS <= 0.005, 'must be in [0.5, 5] ms'],
  ['horizonS', (p) => p.horizonS > 0 && p.horizonS <= 2, 'must be in (0, 2] s'],
  ['mediumWindowS', (p) => p.mediumWindowS >= 0 && p.mediumWindowS <= 0.5, 'must be in [0, 0.5] s'],
  ['dodgeS', (p) => p.dodgeS > 0, 'must be > 0 (paper 3.6: s > 0)'],
  ['dodgeU', (p) => p.dodgeU > 0, 'must be > 0 (paper 3.6: u > 0)'],
  ['dodgeMinDistanceM', (p) => p.dodgeMinDistanceM >= 0 && p.dodgeMinDistanceM <= 0.5, 'must be in [0, 0.5] m'],
  ['dodgeTimeShare', (p) => p.dodgeTimeShare > 0 && p.dodgeTimeShare <= 1, 'must be in (0, 1]'],
  ['dodgeMinDurationS', (p) => p.dodgeMinDurationS > 0, 'must be > 0'],
  ['dodgeBackShare', (p) => p.dodgeBackShare >= 0 && p.dodgeBackShare <= 2, 'must be in [0, 2]'],
  ['dodgeFollowShare', (p) => p.dodgeFollowShare >= 0 && p.dodgeFollowShare <= 1, 'must be in [0, 1]'],
  ['guardS', (p) => p.guardS > 0 && p.guardS < 1, 'must be in (0, 1) (paper 3.6: 0 < s < 1)'],
  ['guardU', (p) => p.guardU > 0 && p.guardU < p.guardS, 'must satisfy 0 < u < s (paper 3.6)'],
  ['guardMinDurationS', (p) => p.guardMinDurationS > 0, 'must be > 0'],
  ['reachHoldS', (p) => p.reachHoldS >= 0, 'must be ≥ 0'],
  ['attackProbabilityPer6ms', (p) => p.attackProbabilityPer6ms >= 0 && p.attackProbabilityPer6ms <= 1, 'must be a probability'],
  ['attackWindupS', (p) => p.attackWindupS >= 0, 'must be ≥ 0'],
  ['attackDurationS', (p) => p.attackDurationS > p.attackDurationJitterS, 'must exceed its jitter'],
  ['attackTargetJitterM', (p) => p.attackTargetJitterM >= 0, 'must be ≥ 0'],
  ['attackDurationJitterS', (p) => p.attackDurationJitterS >= 0, 'must be ≥ 0'],
  ['attackSwitchProbability', (p) => p.attackSwitchProbability >= 0 && p.attackSwitchProbability <= 1, 'must be a probability'],
  ['attackStopContactN', (p) => p.attackStopContactN > 0, 'must be > 0'],
  ['reachAbandonContactN', (p) => p.reachAbandonContactN > 0, 'must be > 0'],
  ['manualClockLatencyS', (p) => p.manualClockLatencyS >= 0 && p.manualClockLatencyS <= 0.2, 'must be in [0, 0.2] s'],
];

/** The reasons a parameter set breaks the paper's constraints (empty = valid). */
export function validateMindParams(p: MindParams): string[] {
  const errors: string[] = [];
  for (const [key, ok, why] of CHECKS) {
    const v = p[key];
    if (typeof v === 'number' && !Number.isFinite(v)) errors.push(`${key} must be a finite number`);
    else if (!ok(p)) errors.push(`${key} ${why} (got ${JSON.stringify(v)})`);
  }
  return errors;
}

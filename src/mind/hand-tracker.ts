// What the mind knows of one user hand: its recent samples, and the plan Sim β assumes for it, fitted from
// them by the chosen extrapolation: appendix B's weighted least-squares polynomial (newest N samples), or the
// reach model (a minimum-jerk reach with a bend, fitted to the samples since movement onset).
import type { Vec3 } from '../math/vec';
import { fitHand, HandHistory, type Sample } from './extrapolate';
import type { HandPlan } from './hand-plan';
import type { MindParams } from './params';
import { fitReach, sampleReachFits, type ReachFitOptions } from './reach-model';

/** The reach model's samples: this often, over this long (a slow 1 m/s punch lasts about 0.9 s), s. */
export const REACH_SAMPLE_INTERVAL_S = 0.005;
export const REACH_HISTORY_S = 1;
/**
 * The reach model's prior on where a reach ends: in front of the middle of the VH's head and chest, this far
 * ahead of it, with this spread, m. Early in a punch the samples barely fix its end; the prior does (bench).
 */
export const REACH_END_AHEAD_M = 0.05;
export const REACH_END_PRIOR_SIGMA_M = 0.15;
/** A fit whose residuals exceed this is refitted to the newest SUBMOVEMENT_WINDOW_S alone (a retargeted punch), m, s. */
export const SUBMOVEMENT_RESIDUAL_M = 0.004;
export const SUBMOVEMENT_WINDOW_S = 0.06;

/**
 * At most REACH_FIT_SAMPLES samples for a fit: the newest half as they are, the older ones evenly thinned. A fit
 * costs about its sample count in time, and a slow reach has hundreds; the newest samples matter most.
 */
export const REACH_FIT_SAMPLES = 40;

export function thinned(newestFirst: readonly Sample[]): Sample[] {
  if (newestFirst.length <= REACH_FIT_SAMPLES) return [...newestFirst];
  const keep = REACH_FIT_SAMPLES / 2;
  const older = newestFirst.slice(keep);
  const stride = older.length / keep;
  return [...newestFirst.slice(0, keep), ...Array.from({ length: keep }, (_, i) => older[Math.floor(i * stride)])];
}

export class HandTracker {
  private readonly polynomial: HandHistory;
  private readonly reach = new HandHistory(
    Math.ceil(REACH_HISTORY_S / REACH_SAMPLE_INTERVAL_S),
    REACH_SAMPLE_INTERVAL_S,
  );
  private cached: { t: number; plan: HandPlan | undefined } | undefined;

  constructor(
    private readonly params: MindParams,
    private readonly reachOptions: Partial<ReachFitOptions>,
  ) {
    this.polynomial = new HandHistory(params.fitSamples, params.fitSampleIntervalS);
  }

  offer(t: number, pos: Vec3): void {
    this.polynomial.offer(t, pos);
    this.reach.offer(t, pos);
  }

  clear(): void {
    this.polynomial.clear();
    this.reach.clear();
    this.cached = undefined;
  }

  /** Whether there are samples enough to fit (appendix B: all N). */
  get ready(): boolean {
    return this.params.extrapolation === 'reach' ? this.reach.newestFirst().length >= 3 : this.polynomial.full;
  }

  /**
   * The fitted plan at time t (fitted once per t), or undefined when the samples do not allow a fit. `vhFront`:
   * the point in front of the VH's head and chest, where the reach model expects a punch to end.
   */
  plan(t: number, vhFront: Vec3): HandPlan | undefined {
    if (this.cached?.t === t) return this.cached.plan;
    let plan: HandPlan | undefined;
    if (!this.ready) plan = undefined;
    else if (this.params.extrapolation === 'polynomial') {
      plan = { kind: 'fit', fit: fitHand(this.polynomial.newestFirst(), this.params.fitDegree) };
    } else {
      try {
        const endPrior = { point: vhFront, sigmaM: REACH_END_PRIOR_SIGMA_M };
        const samples = thinned(this.reach.newestFirst());
        let fit = fitReach(samples, { endPrior, ...this.reachOptions });
        // One reach does not fit a punch that changed its target: fit the newest sub-movement on its own.
        if (fit.residualRmsM > SUBMOVEMENT_RESIDUAL_M) {
          const recent = samples.filter((x) => x.t >= t - SUBMOVEMENT_WINDOW_S);
          const sub = fitReach(recent, { endPrior, ...this.reachOptions, onsetLookBackS: 0 });
          if (sub.residualRmsM < fit.residualRmsM) fit = sub;
        }
        plan = { kind: 'reach', fit };
      } catch {
        plan = undefined;
      }
    }
    this.cached = { t, plan };
    return plan;
  }

  /** K − 1 further plausible plans for an ensemble, drawn from the reach fit's uncertainty (none for the polynomial). */
  members(plan: HandPlan, count: number, random: () => number): HandPlan[] {
    if (plan.kind !== 'reach' || count <= 0) return [];
    return sampleReachFits(plan.fit, count, random).map((fit) => ({ kind: 'reach', fit }));
  }
}

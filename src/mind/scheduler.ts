// Scheduling of predictions (paper Fig. 2, 3.3): the user's hands, the trigger, one pending request to Sim β at
// a time (so the cadence is what the pool delivers), renewed with the newest fit every repredictIntervalS while the
// threat lasts, each planned within the budget (budget.ts: the horizon and the members that fit the deadline), and
// when a result may be used: as soon as it arrives (real time) or, under the manual clock (deterministic), exactly
// predictionLatencyS after the request, or after its modelled cost (modelledStepCostUs); in every case no sooner
// than reactionDelayS after the request. A prediction made while the VH is not yet answering, not arrived by its
// deadline (the manual clock: by predictionLatencyS), holds Sim α: waitFor says so. Once the VH answers, a
// renewal refines the answer and never holds it in real time.
import { SIDES, hand, type Side } from '../body/roles';
import type { Reach } from '../control/reach';
import { seededRandom } from '../math/random';
import { modelledCostMs, planRequest, PredictionBudget, type PredictionPlan } from './budget';
import { add, scale, type Vec3 } from '../math/vec';
import type { LogEvent } from './events';
import { handPlanTarget, type HandPlan } from './hand-plan';
import { HandTracker, REACH_END_AHEAD_M } from './hand-tracker';
import type { MindParams } from './params';
import type { Predictor, PredictorStats } from './predictor';
import type { ReachFitOptions } from './reach-model';
import type { PredictionRequest, PredictionResult } from './sim-beta';
import { approachTrigger, attackTrigger, closingSpeedMps, firstWithinReach, type TriggerResult } from './trigger';
import type { MindWorld } from './world-view';

interface Pending {
  id: number;
  /** The hand whose threat it predicts. */
  hand: Side;
  /** It replaced a pending prediction of the other hand (and so is not replaced in turn). */
  superseded?: boolean;
  /** The result is used at this Sim α time at the earliest. */
  dueS: number;
  /** Sim α waits for the result from this time on (waitFor). */
  holdS: number;
  /** Sim α time and wall time of the request, s and ms. */
  requestS: number;
  requestWallMs: number;
  result?: PredictionResult;
  failed?: boolean;
  /** Resolves when the result (or a failure) arrives; made by the first waitFor. */
  arrival?: Promise<void>;
  arrived?: () => void;
  /** Contacts Sim β has streamed back so far. */
  found: number;
}

/** What the scheduler found this step: nothing new, or the threat being answered is over. */
export type ThreatNews = 'none' | 'over';

/** In front of the middle of the VH's head and chest (it faces +x): where punches at it end. */
function vhFront(w: MindWorld): Vec3 {
  const mid = scale(add(w.vhTargets.head.pos, w.vhTargets.chest.pos), 0.5);
  return [mid[0] + REACH_END_AHEAD_M, mid[1], mid[2]];
}

/** A hand that touched the VH this recently still threatens it, s. */
const THREAT_TOUCH_GRACE_S = 0.03;

/** Where the path of a threatening hand is searched for the threat radius, s. */
const THREAT_SAMPLE_S = 0.01;

export class PredictionScheduler {
  private readonly hands: Record<Side, HandTracker>;
  private pending: Pending | undefined;
  private nextId = 1;
  private lastRequestS = -Infinity;
  /** The hand the current threat comes from (approach trigger only): its plans are renewed, or the threat ends. */
  private threatHand: Side | undefined;
  /** When each hand last touched the VH: a fist that a guard has just stopped still threatens, s. */
  private readonly lastTouchS: Record<Side, number> = { left: -Infinity, right: -Infinity };
  /** Wall time and Sim α time of the attack onset that started the running prediction, ms and s. */
  onsetWallMs = 0;
  onsetS = 0;
  /** Simulated seconds per wall second of the last prediction. */
  betaSpeed = 0;
  /** What a Sim β step costs, and how many results were late. */
  readonly budget = new PredictionBudget();
  /** The last request's plan. */
  lastPlan: PredictionPlan | undefined;

  constructor(
    private readonly params: MindParams,
    private readonly predictor: Predictor,
    private readonly manualClock: boolean,
    private readonly log: LogEvent,
    /** Seeds the ensemble's draws (per request), so a run is the same whatever the machine's speed. */
    private readonly ensembleSeed: number,
    reachOptions: Partial<ReachFitOptions> = {},
  ) {
    this.hands = { left: new HandTracker(params, reachOptions), right: new HandTracker(params, reachOptions) };
  }

  reset(): void {
    for (const s of SIDES) this.hands[s].clear();
    this.pending?.arrived?.();
    this.pending = undefined;
    this.lastRequestS = -Infinity;
    this.threatHand = undefined;
    this.lastTouchS.left = this.lastTouchS.right = -Infinity;
  }

  /** A hand the VH answers still threatens it (approach trigger only). */
  get threatened(): boolean {
    return this.threatHand !== undefined;
  }

  get predicting(): boolean {
    return this.pending !== undefined;
  }
  get contactsSoFar(): number {
    return this.pending?.found ?? 0;
  }

  /** A promise to await before stepping on, when the result Sim α should hold for has not arrived yet (the same one until it does). */
  waitFor(t: number): Promise<void> | undefined {
    const p = this.pending;
    if (!p || p.result || p.failed || t + 1e-12 < p.holdS) return undefined;
    p.arrival ??= new Promise<void>((resolve) => (p.arrived = resolve));
    return p.arrival;
  }

  /** Sample the user's hands (every step; each history keeps one sample per its interval). */
  observe(w: MindWorld): void {
    for (const side of SIDES) {
      this.hands[side].offer(w.time, w.userHand(side).pos);
      if (w.contacts.some((c) => c.avatarRole === hand(side))) this.lastTouchS[side] = w.time;
    }
  }

  /**
   * The finished prediction, once it is due (paper: t0 = the real time when the prediction ends); a failed one is
   * dropped. Its age: the Sim α time since its request, beyond the reaction delay, s.
   */
  takeDue(w: MindWorld): { result: PredictionResult; ageS: number } | undefined {
    const p = this.pending;
    if (!p || (!p.result && !p.failed) || w.time + 1e-12 < p.dueS) return undefined;
    this.pending = undefined;
    return p.result && { result: p.result, ageS: w.time - p.requestS - this.params.reactionDelayS };
  }

  /**
   * Start a prediction when a hand threatens the VH and none is pending, at most every repredictIntervalS.
   * `vhReaches` are what the VH will go on doing. Returns 'over' when the hand the VH answers no longer threatens
   * it (a feint that stopped short), so the reaction can end.
   */
  maybePredict(w: MindWorld, vhReaches: Reach[], answering = false): ThreatNews {
    if (w.time + 1e-12 < this.lastRequestS + this.params.repredictIntervalS) return 'none';
    if (this.pending) {
      this.maybeSupersede(w, vhReaches);
      return 'none';
    }
    const order: Side[] = this.threatHand === 'right' ? ['right', 'left'] : [...SIDES];
    for (const side of order) {
      const found = this.assess(w, side);
      if (!found) continue;
      if (this.threatHand !== side) {
        this.onsetWallMs = performance.now();
        this.onsetS = w.time;
      }
      this.threatHand = this.params.triggerMode === 'approach' ? side : undefined;
      this.request(w, side, found.plan, vhReaches, found.trigger, { renewal: answering });
      return 'none';
    }
    if (this.threatHand && !this.stillThreatens(w, this.threatHand)) {
      this.threatHand = undefined;
      return 'over';
    }
    return 'none';
  }

  /**
   * A threat from the other hand than the running prediction's is new: it does not wait for that prediction, which
   * it makes stale (the worker drops it for the newer request). A result already in is used as it is, and the
   * replacement is not replaced in turn (two hands would take turns for ever).
   */
  private maybeSupersede(w: MindWorld, vhReaches: Reach[]): void {
    const p = this.pending;
    if (!p || p.result || p.superseded) return;
    const side: Side = p.hand === 'left' ? 'right' : 'left';
    const found = this.assess(w, side);
    if (!found) return;
    this.pending = undefined;
    p.arrived?.();
    this.onsetWallMs = performance.now();
    this.onsetS = w.time;
    this.threatHand = this.params.triggerMode === 'approach' ? side : undefined;
    this.request(w, side, found.plan, vhReaches, found.trigger, { superseded: true });
  }

  /** The trigger for one hand, with the plan to send; undefined when it does not fire. */
  private assess(w: MindWorld, side: Side): { trigger: TriggerResult; plan: HandPlan } | undefined {
    const tracker = this.hands[side];
    if (!tracker.ready) return undefined;
    const { pos, vel } = w.userHand(side);
    const p = this.params;
    if (p.triggerMode === 'speed') {
      const trig = attackTrigger(pos, vel, [w.vhCentreOfMass(), w.bodyPos('vh', 'chest'), w.bodyPos('vh', 'head')], p);
      const plan = trig.attacking ? tracker.plan(w.time, vhFront(w)) : undefined;
      return plan ? { trigger: trig, plan } : undefined;
    }
    const targets = [w.vhTargets.head, w.vhTargets.chest];
    // A cheap gate before the fit: the hand must close in on the head or the chest.
    if (!targets.some((c) => closingSpeedMps(pos, vel, c.pos) >= p.approachMinSpeedMps)) return undefined;
    const plan = tracker.plan(w.time, vhFront(w));
    if (!plan) return undefined;
    const trig = approachTrigger((t) => handPlanTarget(plan, t).pos, w.time, pos, vel, targets, p);
    return trig.attacking ? { trigger: trig, plan } : undefined;
  }

  /**
   * Whether the hand (closing in or not) is predicted to come within reach (plus the margin) within the horizon, or
   * touched the VH within THREAT_TOUCH_GRACE_S: a fist slowed by a guard looks like a feint, but is not one.
   */
  private stillThreatens(w: MindWorld, side: Side): boolean {
    if (w.time - this.lastTouchS[side] < THREAT_TOUCH_GRACE_S) return true;
    const plan = this.hands[side].plan(w.time, vhFront(w));
    if (!plan) return false;
    const path = (t: number) => handPlanTarget(plan, t).pos;
    const targets = [w.vhTargets.head, w.vhTargets.chest];
    const touching = { ...this.params, threatMarginM: 0 };
    return firstWithinReach(path, w.time, targets, touching, undefined, THREAT_SAMPLE_S) !== undefined;
  }

  private request(
    w: MindWorld,
    side: Side,
    plan: HandPlan,
    vhReaches: Reach[],
    trig: TriggerResult,
    { superseded = false, renewal = false }: { superseded?: boolean; renewal?: boolean } = {},
  ): void {
    const id = this.nextId++;
    const t = w.time;
    const p = this.params;
    const budgeted = planRequest(
      p,
      trig.timeToContactS,
      this.manualClock ? undefined : this.budget.stepMs,
      this.predictor.workers,
    );
    this.lastPlan = budgeted;
    const random = seededRandom((this.ensembleSeed ^ Math.imul(id, 0x9e3779b1)) >>> 0);
    const members = this.hands[side].members(plan, budgeted.members - 1, random).map((m) => ({ [side]: m }));
    const req: PredictionRequest = {
      id,
      state: w.getState(),
      realTimeS: t,
      vhReaches,
      handPlans: { [side]: plan },
      members: members.length ? members : undefined,
      horizonS: budgeted.horizonS,
      mediumWindowS: p.mediumWindowS,
    };
    // Real time holds only while the VH is not yet answering (a renewal refines an answer), and only past the deadline.
    const holdS = this.manualClock
      ? t + p.predictionLatencyS + p.reactionDelayS
      : renewal
        ? Infinity
        : t + p.predictionDeadlineMs / 1000 + p.reactionDelayS;
    const dueS = this.manualClock ? holdS : t + p.reactionDelayS;
    const pending: Pending = {
      id,
      hand: side,
      superseded,
      dueS,
      holdS,
      requestS: t,
      requestWallMs: performance.now(),
      found: 0,
    };
    this.pending = pending;
    this.lastRequestS = t;
    this.log({ t, kind: 'prediction', id, hand: side, speedMps: trig.speedMps, timeToContactS: trig.timeToContactS });
    this.predictor.request(req, {
      onResult: (r: PredictionResult, stats: PredictorStats) => {
        if (this.pending !== pending) return;
        pending.result = r;
        this.betaSpeed = stats.speed;
        const tookMs = this.manualClock ? modelledCostMs(p, stats.steps) : performance.now() - pending.requestWallMs;
        if (this.manualClock) pending.dueS = Math.max(pending.dueS, t + tookMs / 1000 + p.reactionDelayS);
        const late = this.budget.record(stats.steps, stats.wallMs, tookMs, p.predictionDeadlineMs);
        const contacts = r.contacts.length;
        this.log({
          t: w.time,
          kind: 'result',
          id,
          lookAheadS: r.lookAheadS,
          stoppedBy: r.stoppedBy,
          contacts,
          wallMs: stats.wallMs,
          tookMs,
          late,
        });
        pending.arrived?.();
      },
      onError: (message) => {
        if (this.pending !== pending) return;
        pending.failed = true;
        this.log({ t: w.time, kind: 'error', message });
        pending.arrived?.();
      },
      onContact: () => {
        if (this.pending === pending) pending.found++;
      },
    });
  }
}

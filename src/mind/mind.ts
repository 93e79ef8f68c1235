// The VH's mind (paper Fig. 2) as a short pipeline over each Sim α step: sample the user's hands, finish
// reaches, use a due prediction (decision contact → state machines → target motions), maybe start the next
// prediction, maybe attack. The parts: scheduler.ts (predictions), reactions.ts (state machines and target
// motions), attacks.ts (spontaneous attacks), events.ts (the log).
import type { Role } from '../body/roles';
import type { Reach } from '../control/reach';
import type { Vec3 } from '../math/vec';
import { SpontaneousAttacks } from './attacks';
import { PATTERN_GLYPH, type Pattern } from './classify';
import { BoundedLog, MAX_LOGGED_EVENTS, type MindEvent } from './events';
import type { MindParams } from './params';
import type { Predictor } from './predictor';
import { Reactions } from './reactions';
import type { ReachFitOptions } from './reach-model';
import { PredictionScheduler } from './scheduler';
import { reacting, type ActionState } from './state-machine';
import type { MindWorld } from './world-view';

export interface MindSnapshot {
  state: ActionState;
  predicting: boolean;
  /** Contacts found so far by the running prediction. */
  contactsSoFar: number;
  lastLookAheadS: number;
  betaSpeed: number;
  decision?: {
    pattern: Pattern;
    glyph: string;
    vh: Role;
    avatar: Role;
    predictedTimeS: number;
    pos: Vec3;
    /** Share of the ensemble's rollouts that predicted this pattern (1 for a single rollout). */
    probability: number;
  };
  handPath: Vec3[];
  /** The ensemble's planned hand paths (one per rollout). */
  fan: Vec3[][];
  /** The budget (budget.ts): a Sim β step's measured cost, the last plan, the results so far and the late ones. */
  budget: {
    stepUs: number;
    horizonS: number;
    members: number;
    expectedMs: number;
    lastTookMs: number;
    results: number;
    late: number;
    /** Due results dropped because the contact they answer was already past when they came (a stale state). */
    stale: number;
  };
}

/**
 * Balance first: a decision older than this (Sim α time since its request) is answered by the arms alone, s. A body
 * move started 150 ms late threw the torque VH, and with 0.06 s here the e2e's late punches still did; a result Sim α
 * held for is used at about the deadline, 20 ms, and may move the body.
 */
export const BODY_MOVE_MAX_AGE_S = 0.03;

type LastPrediction = Pick<MindSnapshot, 'lastLookAheadS' | 'handPath' | 'fan' | 'decision'>;

export class Mind {
  private readonly log = new BoundedLog<MindEvent>(MAX_LOGGED_EVENTS);
  private readonly scheduler: PredictionScheduler;
  private readonly reactions: Reactions;
  private readonly attacks: SpontaneousAttacks;
  private last: LastPrediction = { lastLookAheadS: 0, handPath: [], fan: [] };
  /** Due results whose decision contact was already past (re-checked before use, and dropped). */
  private stale = 0;
  /** Wall time and Sim α time from the attack onset (the trigger) to the first reaction (a dodge or a guard), ms and s. */
  lastDecisionLatencyMs = 0;
  lastDecisionLatencyS = 0;
  /** The wall-time latency of each first reaction, the last MAX_LOGGED_EVENTS, ms. */
  readonly decisionLatenciesMs: number[] = [];

  constructor(
    public params: MindParams,
    predictor: Predictor,
    random: () => number,
    /** Manual clock: results are used exactly predictionLatencyS after the request (deterministic); real time: on arrival. */
    manualClock: boolean,
    /** Seeds the ensemble's draws. */
    ensembleSeed = 1,
    reachOptions: Partial<ReachFitOptions> = {},
  ) {
    const log = (e: MindEvent) => this.log.push(e);
    this.scheduler = new PredictionScheduler(params, predictor, manualClock, log, ensembleSeed, reachOptions);
    this.reactions = new Reactions(params, log);
    this.attacks = new SpontaneousAttacks(params, random, log);
  }

  get state(): ActionState {
    return this.reactions.state;
  }

  /** A prediction is running or waiting to be used. */
  get predicting(): boolean {
    return this.scheduler.predicting;
  }

  reset(): void {
    this.reactions.reset();
    this.scheduler.reset();
    this.attacks.reset();
    this.log.clear();
    this.last = { lastLookAheadS: 0, handPath: [], fan: [] };
  }

  events(): MindEvent[] {
    return this.log.items().map((e) => structuredClone(e));
  }

  snapshot(): MindSnapshot {
    const s = this.scheduler;
    return {
      state: { ...this.state },
      predicting: s.predicting,
      contactsSoFar: s.contactsSoFar,
      betaSpeed: s.betaSpeed,
      budget: {
        stepUs: s.budget.stepMs * 1000,
        horizonS: s.lastPlan?.horizonS ?? 0,
        members: s.lastPlan?.members ?? 0,
        expectedMs: s.lastPlan?.expectedMs ?? 0,
        lastTookMs: s.budget.lastRoundTripMs,
        results: s.budget.results,
        late: s.budget.late,
        stale: this.stale,
      },
      ...structuredClone(this.last),
    };
  }

  /** A promise to await before stepping on, when a prediction Sim α should hold for has not arrived yet. */
  waitFor(t: number): Promise<void> | undefined {
    return this.scheduler.waitFor(t);
  }

  /** The VH's reaches for the coming Sim α step. */
  update(w: MindWorld): Reach[] {
    this.scheduler.observe(w);
    this.reactions.finishReaches(w, this.scheduler.threatened);
    if (this.params.predictionEnabled) {
      const due = this.scheduler.takeDue(w);
      if (due) {
        const r = due.result;
        this.last = { ...this.last, lastLookAheadS: r.lookAheadS, handPath: r.handPath, fan: r.fan };
        // A late result is re-checked against the state it now meets: a contact already past is no decision.
        const past = r.decision !== undefined && r.decision.predictedTimeS < w.time;
        if (past) this.stale++;
        const d = past ? undefined : r.decision;
        if (d) {
          this.last.decision = {
            probability: r.probability,
            pattern: d.pattern,
            glyph: PATTERN_GLYPH[d.pattern],
            vh: d.vhRole,
            avatar: d.userRole,
            predictedTimeS: d.predictedTimeS,
            pos: d.pos,
          };
          const calm = !reacting(this.reactions.state);
          this.reactions.decide(w, d, r.id, due.ageS > BODY_MOVE_MAX_AGE_S);
          if (calm && reacting(this.reactions.state)) {
            this.lastDecisionLatencyMs = performance.now() - this.scheduler.onsetWallMs;
            this.lastDecisionLatencyS = w.time - this.scheduler.onsetS;
            this.decisionLatenciesMs.push(this.lastDecisionLatencyMs);
            if (this.decisionLatenciesMs.length > MAX_LOGGED_EVENTS) this.decisionLatenciesMs.shift();
          }
        }
      }
      const answering = reacting(this.reactions.state);
      if (this.scheduler.maybePredict(w, this.reactions.all(), answering) === 'over') this.reactions.threatOver(w);
      if (this.params.spontaneousAttacks) this.attacks.update(w, this.reactions, this.scheduler.predicting);
    }
    return this.reactions.all();
  }
}

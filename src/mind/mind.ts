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
}

type LastPrediction = Pick<MindSnapshot, 'lastLookAheadS' | 'handPath' | 'fan' | 'decision'>;

export class Mind {
  private readonly log = new BoundedLog<MindEvent>(MAX_LOGGED_EVENTS);
  private readonly scheduler: PredictionScheduler;
  private readonly reactions: Reactions;
  private readonly attacks: SpontaneousAttacks;
  private last: LastPrediction = { lastLookAheadS: 0, handPath: [], fan: [] };
  /** Wall time and Sim α time from the attack onset (the trigger) to the first reaction (a dodge or a guard), ms and s. */
  lastDecisionLatencyMs = 0;
  lastDecisionLatencyS = 0;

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
      const r = this.scheduler.takeDue(w);
      if (r) {
        this.last = { ...this.last, lastLookAheadS: r.lookAheadS, handPath: r.handPath, fan: r.fan };
        const d = r.decision;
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
          this.reactions.decide(w, d, r.id);
          if (calm && reacting(this.reactions.state)) {
            this.lastDecisionLatencyMs = performance.now() - this.scheduler.onsetWallMs;
            this.lastDecisionLatencyS = w.time - this.scheduler.onsetS;
          }
        }
      }
      if (this.scheduler.maybePredict(w, this.reactions.all()) === 'over') this.reactions.threatOver(w);
      if (this.params.spontaneousAttacks) this.attacks.update(w, this.reactions, this.scheduler.predicting);
    }
    return this.reactions.all();
  }
}

// The VH's predictive action model (paper 2.5, 3.2–3.6, Fig. 6), run once per Sim α step: watch the user's
// hands, trigger a Sim β prediction when one attacks, take the decision contact, step the state machines,
// and turn the new actions into reaches (Table 1). Also the spontaneous attacks.
import { SIDES, hand, type Role, type Side } from '../body/roles';
import type { Reach } from '../control/reach';
import { add, dist, scale, sub, type Vec3 } from '../math/vec';
import type { HumanContact } from '../physics/sim';
import { PATTERN_GLYPH, type Pattern } from './classify';
import type { PredictedContact } from './decision';
import { fitHand, HandHistory } from './extrapolate';
import type { MindParams } from './params';
import type { Predictor, PredictorStats } from './predictor';
import type { PredictionRequest, PredictionResult } from './sim-beta';
import { transition, WAITING, type ActionEvent, type ActionState } from './state-machine';
import { attackTarget, dodgeDuration, dodgeTarget, guardDuration, guardTarget } from './targets';
import { attackTrigger } from './trigger';

/** What the mind reads of Sim α. */
export interface MindWorld {
  readonly time: number;
  readonly timestep: number;
  bodyPos(human: 'vh' | 'avatar', role: Role): Vec3;
  bodyVel(human: 'vh' | 'avatar', role: Role): Vec3;
  vhCentreOfMass(): Vec3;
  getState(): Float64Array;
  readonly contacts: readonly HumanContact[];
}

type Part = 'body' | Side;

export type MindEvent =
  | { t: number; kind: 'prediction'; id: number; hand: Side; speedMps: number; timeToContactS: number }
  | { t: number; kind: 'result'; id: number; lookAheadS: number; stoppedBy: string; contacts: number; wallMs: number }
  | { t: number; kind: 'decision'; id: number; pattern: Pattern; importance: string; vh: Role; avatar: Role; predictedTimeS: number; from: ActionState; to: ActionState }
  | { t: number; kind: 'attack'; arm: Side; region: 'head' | 'chest'; strikeS: number }
  | { t: number; kind: 'done'; part: Part; reason: 'finished' | 'contact'; to: ActionState }
  | { t: number; kind: 'error'; message: string };

export interface MindSnapshot {
  state: ActionState;
  predicting: boolean;
  /** Contacts found so far by the running prediction. */
  contactsSoFar: number;
  lastLookAheadS: number;
  betaSpeed: number;
  decision?: { pattern: Pattern; glyph: string; vh: Role; avatar: Role; predictedTimeS: number; pos: Vec3 };
  handPath: Vec3[];
}

interface Pending {
  id: number;
  requestedS: number;
  /** Manual clock: the result is used at this Sim α time. */
  dueS: number;
  hand: Side;
  result?: PredictionResult;
  failed?: boolean;
  arrived?: () => void;
  /** Contacts Sim β has streamed back so far. */
  found: number;
}

const REPREDICT_INTERVAL_S = 0.03;
/** The log keeps the newest events only, so a long session does not grow without bound. */
export const MAX_LOGGED_EVENTS = 5000;
/** The 2005 system's step, the unit of its attack probability. */
const ORIGINAL_STEP_S = 0.006;

export class Mind {
  state: ActionState = WAITING;
  private reaches: Record<Part, Reach[]> = { body: [], left: [], right: [] };
  private partEnd: Record<Part, number> = { body: Infinity, left: Infinity, right: Infinity };
  private readonly histories: Record<Side, HandHistory>;
  private pending: Pending | undefined;
  private nextId = 1;
  private lastPredictionEndS = -Infinity;
  private pendingStrike: { arm: Side; atS: number; target: Vec3; durationS: number } | undefined;
  private readonly log = new BoundedLog<MindEvent>(MAX_LOGGED_EVENTS);
  private snapshotInfo: Omit<MindSnapshot, 'state' | 'predicting' | 'contactsSoFar'> = { lastLookAheadS: 0, betaSpeed: 0, handPath: [] };
  /** Wall-clock figures of the last decision: attack onset → reaction chosen, ms. */
  lastDecisionLatencyMs = 0;
  private onsetWallMs = 0;

  constructor(
    public params: MindParams,
    private readonly predictor: Predictor,
    private readonly random: () => number,
    /** Manual clock: results are used exactly manualClockLatencyS after the request (deterministic). */
    private readonly manualClock: boolean,
  ) {
    this.histories = { left: new HandHistory(params.fitSamples, params.fitSampleIntervalS), right: new HandHistory(params.fitSamples, params.fitSampleIntervalS) };
  }

  reset(): void {
    this.state = WAITING;
    this.reaches = { body: [], left: [], right: [] };
    this.partEnd = { body: Infinity, left: Infinity, right: Infinity };
    for (const s of SIDES) this.histories[s].clear();
    this.pending = undefined;
    this.pendingStrike = undefined;
    this.lastPredictionEndS = -Infinity;
    this.log.clear();
    this.snapshotInfo = { lastLookAheadS: 0, betaSpeed: 0, handPath: [] };
  }

  events(): MindEvent[] {
    return this.log.items().map((e) => structuredClone(e));
  }

  snapshot(): MindSnapshot {
    return { state: { ...this.state }, predicting: this.pending !== undefined, contactsSoFar: this.pending?.found ?? 0, ...structuredClone(this.snapshotInfo) };
  }

  /** Manual clock: a promise to await before stepping on, when the result due now has not arrived yet. */
  waitFor(t: number): Promise<void> | undefined {
    const p = this.pending;
    if (!p || p.result || p.failed || t + 1e-12 < p.dueS) return undefined;
    return new Promise<void>((resolve) => (p.arrived = resolve));
  }

  /** The VH's reaches for the coming Sim α step. */
  update(w: MindWorld): Reach[] {
    const t = w.time;
    for (const side of SIDES) this.histories[side].offer(t, w.bodyPos('avatar', hand(side)));
    this.finishReaches(w);
    if (this.params.predictionEnabled) {
      this.usePrediction(w);
      if (!this.pending && t - this.lastPredictionEndS >= REPREDICT_INTERVAL_S) this.maybeTrigger(w);
      if (this.params.spontaneousAttacks) this.spontaneousAttack(w);
    }
    return [...this.reaches.body, ...this.reaches.left, ...this.reaches.right];
  }

  private fire(e: ActionEvent): ActionState {
    const from = this.state;
    this.state = transition(this.state, e);
    for (const part of ['body', 'left', 'right'] as const) {
      const was = part === 'body' ? from.body : from[part];
      const now = part === 'body' ? this.state.body : this.state[part];
      if (now === 'wait' && was !== 'wait') {
        this.reaches[part] = [];
        this.partEnd[part] = Infinity;
        if (part !== 'body' && this.pendingStrike?.arm === part) this.pendingStrike = undefined;
      }
    }
    return from;
  }

  private finishReaches(w: MindWorld): void {
    const t = w.time;
    for (const part of ['body', 'left', 'right'] as const) {
      const active = part === 'body' ? this.state.body !== 'wait' : this.state[part] !== 'wait';
      if (!active) continue;
      const roles = this.reaches[part].map((r) => r.role);
      // A guard is meant to be hit; attacks stop on a light touch, dodges give up under a heavy one.
      const armState = part === 'body' ? undefined : this.state[part];
      const limit = armState === 'guard' ? Infinity : armState === 'attack' ? this.params.attackStopContactN : this.params.reachAbandonContactN;
      const hit = w.contacts.some((c) => roles.includes(c.vhRole) && c.normalForceN > limit);
      if (hit || t >= this.partEnd[part]) {
        this.fire({ kind: 'done', part });
        this.log.push({ t, kind: 'done', part, reason: hit ? 'contact' : 'finished', to: { ...this.state } });
      }
    }
  }

  private maybeTrigger(w: MindWorld): void {
    const targets = [w.vhCentreOfMass(), w.bodyPos('vh', 'chest'), w.bodyPos('vh', 'head')];
    for (const side of SIDES) {
      const h = this.histories[side];
      if (!h.full) continue;
      const trig = attackTrigger(w.bodyPos('avatar', hand(side)), w.bodyVel('avatar', hand(side)), targets, this.params);
      if (!trig.attacking) continue;
      this.onsetWallMs = performance.now();
      this.requestPrediction(w, side, trig.speedMps, trig.timeToContactS);
      return;
    }
  }

  private requestPrediction(w: MindWorld, side: Side, speedMps: number, ttc: number): void {
    const id = this.nextId++;
    const t = w.time;
    const req: PredictionRequest = {
      id,
      state: w.getState(),
      realTimeS: t,
      vhReaches: [...this.reaches.body, ...this.reaches.left, ...this.reaches.right],
      handPlans: { [side]: { kind: 'fit', fit: fitHand(this.histories[side].newestFirst(), this.params.fitDegree) } },
      horizonS: this.params.horizonS,
      mediumWindowS: this.params.mediumWindowS,
    };
    const pending: Pending = { id, requestedS: t, dueS: t + (this.manualClock ? this.params.manualClockLatencyS : 0), hand: side, found: 0 };
    this.pending = pending;
    this.log.push({ t, kind: 'prediction', id, hand: side, speedMps, timeToContactS: ttc });
    this.predictor.request(req, {
      onResult: (r: PredictionResult, stats: PredictorStats) => {
        if (this.pending !== pending) return;
        pending.result = r;
        this.snapshotInfo.betaSpeed = stats.speed;
        this.log.push({ t: w.time, kind: 'result', id, lookAheadS: r.lookAheadS, stoppedBy: r.stoppedBy, contacts: r.contacts.length, wallMs: stats.wallMs });
        pending.arrived?.();
      },
      onError: (message) => {
        if (this.pending !== pending) return;
        pending.failed = true;
        this.log.push({ t: w.time, kind: 'error', message });
        pending.arrived?.();
      },
      onContact: () => {
        if (this.pending === pending) pending.found++;
      },
    });
  }

  /** Use a finished prediction once it is due (paper: t0 = the real time when the prediction ends). */
  private usePrediction(w: MindWorld): void {
    const p = this.pending;
    if (!p || (!p.result && !p.failed) || w.time + 1e-12 < p.dueS) return;
    this.pending = undefined;
    this.lastPredictionEndS = w.time;
    const r = p.result;
    if (!r) return;
    this.snapshotInfo.lastLookAheadS = r.lookAheadS;
    this.snapshotInfo.handPath = r.handPath;
    const d = r.decision;
    if (!d) return;
    this.snapshotInfo.decision = { pattern: d.pattern, glyph: PATTERN_GLYPH[d.pattern], vh: d.vhRole, avatar: d.userRole, predictedTimeS: d.predictedTimeS, pos: d.pos };
    const from = this.fire({ kind: 'decision', pattern: d.pattern, preferredGuard: this.betterGuardArm(w, d) });
    if (d.pattern === 1) this.react(w, d, from);
    this.lastDecisionLatencyMs = performance.now() - this.onsetWallMs;
    this.log.push({ t: w.time, kind: 'decision', id: r.id, pattern: d.pattern, importance: d.importance, vh: d.vhRole, avatar: d.userRole, predictedTimeS: d.predictedTimeS, from, to: { ...this.state } });
  }

  private guardPoint(w: MindWorld, d: PredictedContact, arm: Side): Vec3 {
    return guardTarget(w.bodyPos('avatar', d.userRole), d.pos, w.bodyPos('vh', `${arm}_forearm`), this.params.guardS);
  }

  private betterGuardArm(w: MindWorld, d: PredictedContact): Side {
    const cost = (arm: Side) => dist(this.guardPoint(w, d, arm), w.bodyPos('vh', `${arm}_forearm`));
    return cost('left') <= cost('right') ? 'left' : 'right';
  }

  /**
   * Reaches for the new dodge and guard (Table 1, Figs. 10–11). A part that was already dodging or guarding
   * keeps its target (a fresh dodge from where the body now is would add up) and only hurries if the new
   * prediction puts the contact earlier.
   */
  private react(w: MindWorld, d: PredictedContact, from: ActionState): void {
    const t0 = w.time;
    const t1 = d.predictedTimeS;
    const p = this.params;
    const a = w.bodyPos('avatar', d.userRole);
    const hurry = (part: Part, tf: number) => {
      if (tf >= this.reaches[part][0].tf) return;
      this.reaches[part] = this.reaches[part].map((r) => ({ ...r, from: w.bodyPos('vh', r.role), t0, tf }));
      this.partEnd[part] = tf + p.reachHoldS;
    };
    if (this.state.body === 'dodge' && from.body === 'dodge' && this.reaches.body.length) hurry('body', t0 + dodgeDuration(t0, t1, p.dodgeTimeShare, p.dodgeMinDurationS));
    else if (this.state.body === 'dodge') {
      const primary: Role = d.vhRole === 'chest' ? 'chest' : 'head';
      const follower: Role = primary === 'head' ? 'chest' : 'head';
      const b = w.bodyPos('vh', primary);
      const { r } = dodgeTarget(a, b, d.pos, p.dodgeS, p.dodgeU, p.dodgeMinDistanceM, a, p.dodgeBackShare);
      const tf = t0 + dodgeDuration(t0, t1, p.dodgeTimeShare, p.dodgeMinDurationS);
      const fb = w.bodyPos('vh', follower);
      this.reaches.body = [
        { role: primary, from: b, to: r, t0, tf },
        { role: follower, from: fb, to: add(fb, scale(sub(r, b), p.dodgeFollowShare)), t0, tf },
      ];
      this.partEnd.body = tf + p.reachHoldS;
    }
    for (const arm of SIDES) {
      if (this.state[arm] !== 'guard') continue;
      if (from[arm] === 'guard' && this.reaches[arm].length) {
        hurry(arm, t0 + guardDuration(t0, t1, p.guardU, p.guardMinDurationS));
        continue;
      }
      const fa = w.bodyPos('vh', `${arm}_forearm`);
      const hd = w.bodyPos('vh', `${arm}_hand`);
      const q = this.guardPoint(w, d, arm);
      const tf = t0 + guardDuration(t0, t1, p.guardU, p.guardMinDurationS);
      this.reaches[arm] = [
        { role: `${arm}_forearm`, from: fa, to: q, t0, tf },
        { role: `${arm}_hand`, from: hd, to: add(q, sub(hd, fa)), t0, tf },
      ];
      this.partEnd[arm] = tf + p.reachHoldS;
    }
  }

  /** Spontaneous attacks (DESIGN.md §4.4: p per 6 ms, a wind-up, then a reach at the user's head or chest). */
  private spontaneousAttack(w: MindWorld): void {
    const t = w.time;
    const p = this.params;
    const strike = this.pendingStrike;
    if (strike && t >= strike.atS) {
      this.pendingStrike = undefined;
      if (this.state[strike.arm] === 'attack') {
        const from = w.bodyPos('vh', hand(strike.arm));
        this.reaches[strike.arm] = [{ role: hand(strike.arm), from, to: strike.target, t0: t, tf: t + strike.durationS }];
        this.partEnd[strike.arm] = t + strike.durationS + p.reachHoldS;
      }
      return;
    }
    if (strike || this.pending || this.state.body !== 'wait' || this.state.left === 'attack' || this.state.right === 'attack') return;
    const perStep = 1 - Math.pow(1 - p.attackProbabilityPer6ms, w.timestep / ORIGINAL_STEP_S);
    if (this.random() >= perStep) return;
    const arm: Side = this.random() < 0.5 ? 'left' : 'right';
    if (this.state[arm] !== 'wait') return;
    this.fire({ kind: 'attack', arm });
    const target = attackTarget(w.bodyPos('vh', hand(arm)), w.bodyPos('avatar', 'head'), w.bodyPos('avatar', 'chest'), p.attackSwitchProbability, p.attackTargetJitterM, this.random);
    const durationS = p.attackDurationS + (2 * this.random() - 1) * p.attackDurationJitterS;
    this.pendingStrike = { arm, atS: t + p.attackWindupS, target: target.pos, durationS };
    this.partEnd[arm] = Infinity;
    this.log.push({ t, kind: 'attack', arm, region: target.region, strikeS: t + p.attackWindupS });
  }
}

/** An append-only list that forgets its oldest entries beyond a capacity. */
class BoundedLog<T> {
  private entries: T[] = [];
  constructor(private readonly capacity: number) {}
  push(e: T): void {
    this.entries.push(e);
    if (this.entries.length > 2 * this.capacity) this.entries = this.entries.slice(-this.capacity);
  }
  items(): T[] {
    return this.entries.slice(-this.capacity);
  }
  clear(): void {
    this.entries = [];
  }
}

// Scheduling of predictions (paper Fig. 2, 3.3): the user's hand histories, the attack trigger, one pending
// request to Sim β at a time, and when its result may be used: as soon as it arrives (real time) or exactly
// manualClockLatencyS after the request (manual clock, so runs are deterministic).
import { SIDES, hand, type Side } from '../body/roles';
import type { Reach } from '../control/reach';
import { fitHand, HandHistory } from './extrapolate';
import type { LogEvent } from './events';
import type { MindParams } from './params';
import type { Predictor, PredictorStats } from './predictor';
import type { PredictionRequest, PredictionResult } from './sim-beta';
import { attackTrigger } from './trigger';
import type { MindWorld } from './world-view';

interface Pending {
  id: number;
  /** Manual clock: the result is used at this Sim α time. */
  dueS: number;
  result?: PredictionResult;
  failed?: boolean;
  arrived?: () => void;
  /** Contacts Sim β has streamed back so far. */
  found: number;
}

/** After a prediction is used, the trigger waits this long before it may start the next, s. */
const REPREDICT_INTERVAL_S = 0.03;

export class PredictionScheduler {
  private readonly histories: Record<Side, HandHistory>;
  private pending: Pending | undefined;
  private nextId = 1;
  private lastPredictionEndS = -Infinity;
  /** Wall time of the attack onset that started the running prediction, ms. */
  onsetWallMs = 0;
  /** Simulated seconds per wall second of the last prediction. */
  betaSpeed = 0;

  constructor(
    private readonly params: MindParams,
    private readonly predictor: Predictor,
    private readonly manualClock: boolean,
    private readonly log: LogEvent,
  ) {
    const history = () => new HandHistory(params.fitSamples, params.fitSampleIntervalS);
    this.histories = { left: history(), right: history() };
  }

  reset(): void {
    for (const s of SIDES) this.histories[s].clear();
    this.pending = undefined;
    this.lastPredictionEndS = -Infinity;
  }

  get predicting(): boolean {
    return this.pending !== undefined;
  }
  get contactsSoFar(): number {
    return this.pending?.found ?? 0;
  }

  /** Manual clock: a promise to await before stepping on, when the result due now has not arrived yet. */
  waitFor(t: number): Promise<void> | undefined {
    const p = this.pending;
    if (!p || p.result || p.failed || t + 1e-12 < p.dueS) return undefined;
    return new Promise<void>((resolve) => (p.arrived = resolve));
  }

  /** Sample the user's hands (every step; the histories keep one sample per fit interval). */
  observe(w: MindWorld): void {
    for (const side of SIDES) this.histories[side].offer(w.time, w.bodyPos('avatar', hand(side)));
  }

  /** The finished prediction, once it is due (paper: t0 = the real time when the prediction ends); a failed one is dropped. */
  takeDue(w: MindWorld): PredictionResult | undefined {
    const p = this.pending;
    if (!p || (!p.result && !p.failed) || w.time + 1e-12 < p.dueS) return undefined;
    this.pending = undefined;
    this.lastPredictionEndS = w.time;
    return p.result;
  }

  /** Start a prediction when a hand is attacking and none is running; `vhReaches` are what the VH will go on doing. */
  maybeTrigger(w: MindWorld, vhReaches: Reach[]): void {
    if (this.pending || w.time - this.lastPredictionEndS < REPREDICT_INTERVAL_S) return;
    const targets = [w.vhCentreOfMass(), w.bodyPos('vh', 'chest'), w.bodyPos('vh', 'head')];
    for (const side of SIDES) {
      if (!this.histories[side].full) continue;
      const trig = attackTrigger(
        w.bodyPos('avatar', hand(side)),
        w.bodyVel('avatar', hand(side)),
        targets,
        this.params,
      );
      if (!trig.attacking) continue;
      this.onsetWallMs = performance.now();
      this.request(w, side, vhReaches, trig.speedMps, trig.timeToContactS);
      return;
    }
  }

  private request(w: MindWorld, side: Side, vhReaches: Reach[], speedMps: number, ttc: number): void {
    const id = this.nextId++;
    const t = w.time;
    const req: PredictionRequest = {
      id,
      state: w.getState(),
      realTimeS: t,
      vhReaches,
      handPlans: { [side]: { kind: 'fit', fit: fitHand(this.histories[side].newestFirst(), this.params.fitDegree) } },
      horizonS: this.params.horizonS,
      mediumWindowS: this.params.mediumWindowS,
    };
    const pending: Pending = { id, dueS: t + (this.manualClock ? this.params.manualClockLatencyS : 0), found: 0 };
    this.pending = pending;
    this.log({ t, kind: 'prediction', id, hand: side, speedMps, timeToContactS: ttc });
    this.predictor.request(req, {
      onResult: (r: PredictionResult, stats: PredictorStats) => {
        if (this.pending !== pending) return;
        pending.result = r;
        this.betaSpeed = stats.speed;
        const contacts = r.contacts.length;
        this.log({
          t: w.time,
          kind: 'result',
          id,
          lookAheadS: r.lookAheadS,
          stoppedBy: r.stoppedBy,
          contacts,
          wallMs: stats.wallMs,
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

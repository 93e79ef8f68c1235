// The one stepping stack of Sim α, for both clocks (clock.ts: the policy says when to step and how long to wait
// for a due prediction). Steps are owed, by the wall clock (real time: advance) or by a caller (step: rvh.step, the
// study, the benches), and drained one at a time; before each, a due prediction that has not arrived pauses the
// drain (a new wait for each prediction, bounded by the policy), and so does anything a step's observer must await
// (a manual-clock emulated SPIDAR-H's lockstep) or a frame the page should draw during a long run.
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import { DivergenceError } from '../physics/sim';
import { RateMeter } from '../math/rate-meter';
import { advanceAccumulator, type ClockPolicy } from './clock';
import type { SimAlpha } from './sim-alpha';

/** What the stepper needs of Sim α (a stand-in in the tests). */
export type SteppedWorld = Pick<SimAlpha, 'time' | 'timestep' | 'tick'> & {
  mind?: { waitFor(t: number): Promise<void> | undefined };
};

export interface StepperParts<W extends SteppedWorld = SimAlpha> {
  /** The current Sim α (the page rebuilds it when the model changes). */
  world: () => W;
  clock: ClockPolicy;
  /** After each step (the page's SPIDAR-H); a promise returned pauses the drain until it settles. */
  afterStep?: (world: W) => Promise<void> | void;
  /** Resolves once the page has had a chance to draw (the manual clock's yield during long runs). */
  nextFrame?: () => Promise<void>;
  /** Sim α diverged (MuJoCo reset it), worldS seconds into this world's life. */
  diverged?: (e: DivergenceError, worldS: number) => void;
  /** Any other error in a step nobody awaits (real time). */
  failed?: (e: Error) => void;
  /** Sim α time this world has run passed one of these marks, s (the page keeps settings that ran). */
  ranFor?: { atS: number; then: () => void };
}

/** One frame of a 60 Hz display: what a single step while paused advances, s. */
export const FRAME_S = 1 / 60;

interface Caller {
  untilStep: number;
  log: ContactLog;
  resolve: (pairs: TouchedPair[]) => void;
  reject: (e: unknown) => void;
}

export class Stepper<W extends SteppedWorld = SimAlpha> {
  /** Real time: wall time dropped because ticks came too late, s. */
  droppedS = 0;
  /** Wall time Sim α waited for late predictions, s, and how many waits. */
  heldS = 0;
  holds = 0;
  /** Sim α time stepped in all, s (across resets). */
  ranS = 0;
  readonly simRate = new RateMeter();
  /** Real time: while paused, Sim α stands still (singleStep moves it one frame). */
  paused = false;
  private accumulatorS = 0;
  /** Steps paid for by wall time, capped by the lag limit. */
  private owedSteps = 0;
  /** Steps callers asked for (never dropped). */
  private askedSteps = 0;
  private stepsRun = 0;
  private callers: Caller[] = [];
  /** What the drain waits for now, and the prediction it waited for last (each is waited for once). */
  private waiting: Promise<void> | undefined;
  private waitedFor: Promise<void> | undefined;
  /** Sim α stands still for a late prediction now (real time: the page need not draw the same scene again). */
  holding = false;
  private sliceStartMs = performance.now();
  /** Sim α time this world has run (a divergence does not restart it; a new world does), s. */
  private worldS = 0;

  constructor(private readonly p: StepperParts<W>) {}

  /** Steps run or waiting to: the stepper is busy. */
  get busy(): boolean {
    return this.askedSteps + this.owedSteps > 0;
  }

  /** The clock's figures: Sim α time run, its rate against the wall clock, time held and dropped. */
  figures(): { ranS: number; realTimeFactor: number; heldS: number; holds: number; droppedS: number } {
    const { ranS, heldS, holds, droppedS } = this;
    return { ranS, realTimeFactor: this.simRate.rate(), heldS, holds, droppedS };
  }

  /** Forget the time owed (a new world starts from its own time). */
  restart(): void {
    this.accumulatorS = 0;
    this.owedSteps = 0;
    this.worldS = 0;
  }

  /** Real time: run the steps this tick's wall time pays for, slowed by timeScale (at most the lag limit owed). */
  advance(nowMs: number, elapsedS: number): void {
    const c = this.p.clock;
    if (c.manual || this.paused) return;
    const dt = this.p.world().timestep;
    const maxLagS = c.maxLagPerFrameMs() / 1000;
    const adv = advanceAccumulator(this.accumulatorS, elapsedS * c.timeScale(), dt, maxLagS);
    this.accumulatorS = adv.accumulatorS;
    this.droppedS += adv.droppedS;
    const owed = this.owedSteps + adv.steps;
    this.owedSteps = Math.min(owed, Math.floor(maxLagS / dt + 1e-9));
    this.droppedS += (owed - this.owedSteps) * dt;
    this.drain(nowMs);
  }

  /** While paused: one frame's worth of steps (FRAME_S of Sim α time). */
  singleStep(nowMs: number): void {
    if (!this.paused) return;
    this.askedSteps += Math.round(FRAME_S / this.p.world().timestep);
    this.drain(nowMs);
  }

  /** n Sim α steps, by the clock's rules; the VH–avatar body pairs that touched meanwhile. */
  step(n: number): Promise<TouchedPair[]> {
    return new Promise<TouchedPair[]>((resolve, reject) => {
      if (!this.callers.length) this.sliceStartMs = performance.now();
      this.askedSteps += n;
      this.callers.push({ untilStep: this.stepsRun + this.askedSteps, log: new ContactLog(), resolve, reject });
      this.drain(performance.now());
    });
  }

  /** Run what is owed until done or until something must be awaited. */
  private drain(nowMs: number): void {
    if (this.waiting) return;
    const world = this.p.world();
    let ran = 0;
    try {
      for (;;) {
        // A caller's run ends once its last step's observer has settled.
        this.resolveCallers();
        if (!this.busy) break;
        const wait = this.waitBeforeStep(world);
        if (wait) {
          this.pauseOn(wait);
          break;
        }
        const t = world.time;
        const contacts = world.tick();
        for (const c of this.callers) c.log.record(t, contacts);
        if (this.askedSteps > 0) this.askedSteps--;
        else this.owedSteps--;
        this.stepsRun++;
        ran++;
        this.countWorldTime(world.timestep);
        const after = this.p.afterStep?.(world);
        if (after) {
          this.pauseOn(after);
          break;
        }
      }
    } catch (e) {
      this.fail(e);
    }
    this.simRate.add(nowMs, ran * world.timestep);
    this.ranS += ran * world.timestep;
  }

  /** What to await before the next step: a frame for the page during a long asked-for run, or a due prediction. */
  private waitBeforeStep(world: W): Promise<void> | undefined {
    const yieldMs = this.p.clock.yieldEveryMs;
    if (yieldMs !== undefined && this.callers.length && performance.now() - this.sliceStartMs >= yieldMs) {
      return (this.p.nextFrame ?? (() => Promise.resolve()))();
    }
    const late = world.mind?.waitFor(world.time);
    const holdMs = this.p.clock.predictionHoldMs();
    if (!late || late === this.waitedFor || !(holdMs > 0)) return undefined;
    this.waitedFor = late;
    this.holds++;
    this.holding = true;
    const startMs = performance.now();
    let timer: ReturnType<typeof setTimeout> | undefined;
    const limit = Number.isFinite(holdMs) ? new Promise<void>((r) => (timer = setTimeout(r, holdMs))) : late;
    return Promise.race([late, limit]).then(() => {
      clearTimeout(timer);
      this.holding = false;
      this.heldS += (performance.now() - startMs) / 1000;
    });
  }

  private pauseOn(wait: Promise<void>): void {
    this.waiting = wait;
    wait.then(
      () => {
        this.waiting = undefined;
        this.sliceStartMs = performance.now();
        this.drain(performance.now());
      },
      (e: unknown) => {
        this.waiting = undefined;
        this.fail(e);
      },
    );
  }

  private resolveCallers(): void {
    while (this.callers.length && this.callers[0].untilStep <= this.stepsRun) {
      const c = this.callers.shift()!;
      c.resolve(c.log.touched());
    }
  }

  /** A failed step ends every run owed; a divergence goes to the page (which resets or reverts) and to the callers. */
  private fail(e: unknown): void {
    this.owedSteps = 0;
    this.askedSteps = 0;
    if (e instanceof DivergenceError) this.p.diverged?.(e, this.worldS);
    const callers = this.callers;
    this.callers = [];
    if (callers.length) for (const c of callers) c.reject(e);
    else if (!(e instanceof DivergenceError)) this.p.failed?.(e as Error);
  }

  private countWorldTime(dtS: number): void {
    const before = this.worldS;
    this.worldS += dtS;
    const mark = this.p.ranFor;
    if (mark && before < mark.atS && this.worldS >= mark.atS) mark.then();
  }
}

// The loop: the one stepping policy of the page. Real time: an accumulator turns each tick's wall time into
// Sim α steps (the ticks come from ticker.ts, apart from drawing; capped per tick, the excess is dropped and reported); a prediction's result is used when it
// arrives, and one older than predictionLatencyS holds Sim α until it does (at most maxPredictionHoldMs of wall
// time, then Sim α goes on without it): the steps owed meanwhile run as soon as it arrives. Manual clock (rvh.step): a due prediction is awaited, so runs are deterministic. With a SPIDAR-H
// attached (or emulated) Sim α steps one at a time and feeds the FORCE stream after each step; a manual-clock
// emulated device ticks in lockstep.
import { fill } from '../i18n/catalog';
import type { Label } from '../i18n/lang';
import { APP_TEXT } from './app-text';
import type { SpidarHost } from '../devices/spidar/host';
import type { SpidarEmulator } from '../devices/spidar/emulator/emulator';
import { RateMeter } from '../math/rate-meter';
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import { DivergenceError } from '../physics/sim';
import { advanceAccumulator } from './clock';
import { EARLY_DIVERGENCE_S, LAST_GOOD_AFTER_S } from './divergence';
import type { SimAlpha } from '../game/sim-alpha';

export interface LoopParts {
  /** The current Sim α (it is rebuilt when the model changes). */
  alpha: () => SimAlpha;
  spidar: Pick<SpidarHost, 'engaged' | 'afterStep'>;
  emulator: SpidarEmulator | undefined;
  manualClock: boolean;
  maxLagPerFrameMs: () => number;
  /** Real time: Sim α seconds per wall second (slow motion below 1). */
  timeScale: () => number;
  maxPredictionHoldMs: () => number;
  /** Resolves once the page has had a chance to draw (rvh.step's yield). */
  nextFrame: () => Promise<void>;
  notify: (text: Label, level: 'info' | 'error') => void;
  /**
   * Sim α diverged (MuJoCo reset it): the page resets the humans, or, when it happened within
   * EARLY_DIVERGENCE_S of this world's start, goes back to settings that ran.
   */
  diverged: (e: DivergenceError, early: boolean) => void;
  /** This world has run LAST_GOOD_AFTER_S without diverging: its settings are good to go back to. */
  ranWell: () => void;
}

/** One frame of a 60 Hz display: what a single step while paused advances, s. */
export const FRAME_S = 1 / 60;
/** rvh.step yields to the page this often, ms of wall time, and checks the clock every this many steps. */
export const STEP_YIELD_MS = 100;
const STEP_CHUNK = 20;

export class Loop {
  private accumulatorS = 0;
  /** Wall time dropped because frames came too late, s. */
  droppedS = 0;
  /** Simulated time stepped with the SPIDAR-H attached: the SPIDAR-H host clock under the manual clock, ms. */
  steppedMs = 0;
  /** Wall time Sim α held for late predictions, s, and how many holds. */
  heldS = 0;
  holds = 0;
  readonly simRate = new RateMeter();
  /** Real time: steps paid for and not yet run (they wait while Sim α holds for a prediction). */
  private owedSteps = 0;
  /** The prediction Sim α is holding for, or last gave up holding for. */
  private holdingFor: Promise<void> | undefined;
  private holding = false;

  constructor(private readonly p: LoopParts) {}

  /** Sim α time this world has run (a divergence does not restart it; a new world does), s. */
  private worldS = 0;

  /** Forget the time owed (a new world starts from its own time). */
  restart(): void {
    this.accumulatorS = 0;
    this.owedSteps = 0;
    this.worldS = 0;
  }

  private countWorldTime(steps: number): void {
    const before = this.worldS;
    this.worldS += steps * this.p.alpha().timestep;
    if (before < LAST_GOOD_AFTER_S && this.worldS >= LAST_GOOD_AFTER_S) this.p.ranWell();
  }

  /** Real time: while paused, Sim α stands still (singleStep moves it one frame). */
  paused = false;

  /**
   * Real time: run the steps this tick's wall time pays for, slowed by timeScale (at most maxLagPerFrameMs of them
   * owed at once).
   */
  advance(nowMs: number, elapsedS: number): void {
    if (this.p.manualClock || this.paused) return;
    const dt = this.p.alpha().timestep;
    const maxLagS = this.p.maxLagPerFrameMs() / 1000;
    const adv = advanceAccumulator(this.accumulatorS, elapsedS * this.p.timeScale(), dt, maxLagS);
    this.accumulatorS = adv.accumulatorS;
    this.droppedS += adv.droppedS;
    const maxOwed = Math.floor(maxLagS / dt + 1e-9);
    const owed = this.owedSteps + adv.steps;
    this.owedSteps = Math.min(owed, maxOwed);
    this.droppedS += (owed - this.owedSteps) * dt;
    this.drain(nowMs);
  }

  /** While paused: one frame's worth of steps (FRAME_S of Sim α time). */
  singleStep(nowMs: number): void {
    if (!this.paused) return;
    this.owedSteps += Math.round(FRAME_S / this.p.alpha().timestep);
    this.drain(nowMs);
  }

  /** Run the owed steps, stopping to hold for a late prediction (a new hold for each prediction, bounded in wall time). */
  private drain(nowMs: number): void {
    if (this.holding) return;
    const alpha = this.p.alpha();
    let ran = 0;
    try {
      this.guarded(() => {
        while (this.owedSteps > 0) {
          const late = alpha.mind?.waitFor(alpha.time);
          if (late && late !== this.holdingFor && this.p.maxPredictionHoldMs() > 0) {
            this.hold(late);
            return;
          }
          this.runNow(1);
          this.owedSteps--;
          ran++;
          this.countWorldTime(1);
        }
      });
    } catch (e) {
      if (!(e instanceof DivergenceError))
        this.p.notify(fill(APP_TEXT.simulationError, { error: (e as Error).message }), 'error');
      this.owedSteps = 0;
    }
    this.simRate.add(nowMs, ran * alpha.timestep);
  }

  /** Wait for the late prediction (or the hold's wall-time limit), then run what is owed. */
  private hold(late: Promise<void>): void {
    this.holdingFor = late;
    this.holding = true;
    this.holds++;
    const startMs = performance.now();
    let timer: ReturnType<typeof setTimeout> | undefined;
    const limit = new Promise<void>((resolve) => (timer = setTimeout(resolve, this.p.maxPredictionHoldMs())));
    void Promise.race([late, limit]).then(() => {
      clearTimeout(timer);
      const now = performance.now();
      this.heldS += (now - startMs) / 1000;
      this.holding = false;
      this.drain(now);
    });
  }

  /**
   * rvh.step: n Sim α steps, awaiting due predictions; the VH–avatar body pairs that touched meanwhile. Every
   * STEP_YIELD_MS of wall time it lets the page draw a frame, so a long run does not freeze the tab.
   */
  async step(n: number): Promise<TouchedPair[]> {
    const alpha = this.p.alpha();
    const { spidar, emulator } = this.p;
    return this.guarded(async () => {
      const log = new ContactLog();
      const oneByOne = spidar.engaged || emulator !== undefined;
      let sliceStartMs = performance.now();
      for (let done = 0; done < n;) {
        if (performance.now() - sliceStartMs >= STEP_YIELD_MS) {
          await this.p.nextFrame();
          sliceStartMs = performance.now();
        }
        const chunk = oneByOne ? 1 : Math.min(STEP_CHUNK, n - done);
        await alpha.runAwaitingMind(chunk, log);
        done += chunk;
        this.countWorldTime(chunk);
        if (!oneByOne) continue;
        this.afterSpidarStep();
        if (emulator?.clock === 'manual') await emulator.advance(alpha.timestep * 1000);
      }
      return log.touched();
    });
  }

  /** Never waits for a prediction. */
  private runNow(n: number): void {
    const alpha = this.p.alpha();
    if (!this.p.spidar.engaged) {
      alpha.run(n);
      return;
    }
    for (let i = 0; i < n; i++) {
      alpha.run(1);
      this.afterSpidarStep();
    }
  }

  /** After each step while a SPIDAR-H is attached: its contacts feed the FORCE stream. */
  private afterSpidarStep(): void {
    const dtMs = this.p.alpha().timestep * 1000;
    this.steppedMs += dtMs;
    this.p.spidar.afterStep(dtMs, this.p.alpha().contacts);
  }

  /** A divergence goes to the page (which resets or reverts), and the app runs on; the error still reaches the caller. */
  private guarded<T>(run: () => T): T {
    const onError = (e: unknown): never => {
      if (e instanceof DivergenceError) this.p.diverged(e, this.worldS < EARLY_DIVERGENCE_S);
      throw e;
    };
    try {
      const out = run();
      return (out instanceof Promise ? out.catch(onError) : out) as T;
    } catch (e) {
      return onError(e);
    }
  }
}

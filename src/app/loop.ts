// The loop: the one stepping policy of the page. Real time: an accumulator turns each frame's wall time into
// Sim α steps (capped per frame; the excess is dropped and reported); a prediction's result is used when it
// arrives. Manual clock (rvh.step): a due prediction is awaited, so runs are deterministic. With a SPIDAR-H
// attached (or emulated) Sim α steps one at a time and feeds the FORCE stream after each step; a manual-clock
// emulated device ticks in lockstep.
import type { SpidarHost } from '../devices/spidar/host';
import type { SpidarEmulator } from '../devices/spidar/emulator/emulator';
import { RateMeter } from '../math/rate-meter';
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import { DivergenceError } from '../physics/sim';
import { advanceAccumulator } from './clock';
import type { SimAlpha } from './sim-alpha';

export interface LoopParts {
  /** The current Sim α (it is rebuilt when the model changes). */
  alpha: () => SimAlpha;
  spidar: SpidarHost;
  emulator: SpidarEmulator | undefined;
  manualClock: boolean;
  maxLagPerFrameMs: () => number;
  notify: (text: string, level: 'info' | 'error') => void;
}

export class Loop {
  private accumulatorS = 0;
  /** Wall time dropped because frames came too late, s. */
  droppedS = 0;
  /** Simulated time stepped with the SPIDAR-H attached: the SPIDAR-H host clock under the manual clock, ms. */
  steppedMs = 0;
  readonly simRate = new RateMeter();

  constructor(private readonly p: LoopParts) {}

  /** Forget the time owed (a new world starts from its own time). */
  restart(): void {
    this.accumulatorS = 0;
  }

  /** Real time: run the steps this frame's wall time pays for. */
  frame(nowMs: number, elapsedS: number): void {
    if (this.p.manualClock) return;
    const dt = this.p.alpha().timestep;
    const adv = advanceAccumulator(this.accumulatorS, elapsedS, dt, this.p.maxLagPerFrameMs() / 1000);
    this.accumulatorS = adv.accumulatorS;
    this.droppedS += adv.droppedS;
    try {
      this.guarded(() => this.runNow(adv.steps));
    } catch (e) {
      if (!(e instanceof DivergenceError)) this.p.notify(`simulation error: ${(e as Error).message}`, 'error');
    }
    this.simRate.add(nowMs, adv.steps * dt);
  }

  /** rvh.step: n Sim α steps, awaiting due predictions; the VH–avatar body pairs that touched meanwhile. */
  async step(n: number): Promise<TouchedPair[]> {
    const alpha = this.p.alpha();
    const { spidar, emulator } = this.p;
    return this.guarded(async () => {
      if (!spidar.engaged && !emulator) return alpha.runAwaitingMind(n);
      const log = new ContactLog();
      for (let i = 0; i < n; i++) {
        const t = alpha.time;
        await alpha.runAwaitingMind(1);
        log.record(t, alpha.contacts);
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

  /** A divergence is reported, both humans are reset, and the app runs on; the error still reaches the caller. */
  private guarded<T>(run: () => T): T {
    const onError = (e: unknown): never => {
      if (e instanceof DivergenceError) {
        this.p.notify(`${e.message}; both humans were reset to guard.`, 'error');
        this.p.alpha().reset();
      }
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

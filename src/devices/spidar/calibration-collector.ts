// The guided home step's collection: with the grips held at home, the next CALIBRATION_SAMPLES readable positions
// of each grip (or what came before the timeout), then the calibration they give (calibrateHome), kept by the driver.
import type { Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import {
  CALIBRATION_SAMPLES,
  CALIBRATION_TEXT,
  CalibrationError,
  calibrateHome,
  type Calibration,
} from './calibration';

/** Calibrate gives up if it cannot collect its samples within this long, ms. */
export const CALIBRATION_TIMEOUT_MS = 2000;

export class CalibrationCollector {
  private collecting:
    { samples: Vec3[][]; untilMs: number; resolve(c: Calibration): void; reject(e: Error): void } | undefined;

  /** Collect from host time nowMs on; a collection already running is given up. */
  start(nowMs: number): Promise<Calibration> {
    this.stop(CALIBRATION_TEXT.restarted);
    return new Promise((resolve, reject) => {
      this.collecting = { samples: [[], []], untilMs: nowMs + CALIBRATION_TIMEOUT_MS, resolve, reject };
    });
  }

  /** One STATE's readable grip positions, by hand. */
  add(readings: readonly (Vec3 | undefined)[]): void {
    readings.forEach((pos, hand) => {
      if (pos) this.collecting?.samples[hand].push(pos);
    });
  }

  /**
   * Once every grip has its samples (or the time is up): the calibration they give from the current one, handed
   * to keep (saved, then adopted); the promise of start() settles when that is done, or with why it failed.
   */
  finishIfDue(nowMs: number, current: Calibration, keep: (cal: Calibration) => Promise<void> | undefined): void {
    const c = this.collecting;
    if (!c) return;
    const done = c.samples.every((s) => s.length >= CALIBRATION_SAMPLES);
    if (!done && nowMs < c.untilMs) return;
    this.collecting = undefined;
    try {
      const cal = calibrateHome(
        current,
        c.samples.map((s) => s.slice(-CALIBRATION_SAMPLES)),
        new Date(),
      );
      void Promise.resolve(keep(cal)).then(
        () => c.resolve(cal),
        (e: unknown) => c.reject(e as Error),
      );
    } catch (e) {
      c.reject(e as Error);
    }
  }

  /** Give up the collection running, if any, saying why. */
  stop(why: Label): void {
    this.collecting?.reject(new CalibrationError(why));
    this.collecting = undefined;
  }
}

// How the host gets (back) to a port: connection attempts one at a time (a `connect` event during one queues one
// more), and a port that would not open tried again with backoff while it stays plugged in.
import type { Label } from '../../schema/param';
import type { SerialPortLike } from './web-serial';

/** A port that would not open is tried again after these waits while it stays plugged in, ms; the last repeats. */
export const OPEN_RETRY_MS = [250, 500, 1000, 2000, 4000] as const;

/**
 * Connection attempts in turn. Attempts never overlap: two at once would open the same port twice, or close the
 * port the other had just opened.
 */
export class AttemptQueue {
  /** The attempt running (and any queued after it); undefined when none is. */
  private attempts: Promise<void> | undefined;
  /** An attempt queued behind the running one. */
  private queued: Promise<void> | undefined;

  /** An attempt is running or queued. */
  get running(): boolean {
    return this.attempts !== undefined;
  }

  /** Run one attempt after the one running (if any). */
  run(attempt: () => Promise<void>): Promise<void> {
    const next = (this.attempts ?? Promise.resolve()).then(attempt);
    const tail: Promise<void> = next
      .catch(() => undefined)
      .then(() => {
        if (this.attempts === tail) this.attempts = undefined;
      });
    this.attempts = tail;
    return next;
  }

  /** Run an attempt now if none is running, else queue one more: several calls during one attempt make one more. */
  runOrQueue(attempt: () => Promise<void>): Promise<void> {
    if (!this.attempts) return this.run(attempt);
    this.queued ??= this.run(() => {
      this.queued = undefined;
      return attempt();
    });
    return this.queued;
  }
}

export interface OpenRetryEvents {
  /** The port's next try is due. */
  due(port: SerialPortLike): void;
  /** A retry was given up or became due (the page shows whether one is waiting). */
  changed(): void;
}

/** The backoff of a port that would not open. */
export class OpenRetry {
  /** The port that would not open, the next try (host time) and why it failed. */
  private retry: { port: SerialPortLike; atMs: number; why: Label; timer: ReturnType<typeof setTimeout> } | undefined;
  /** Failed opens in a row (the backoff's index). */
  private failed = 0;

  constructor(
    private readonly clock: () => number,
    private readonly events: OpenRetryEvents,
  ) {}

  /** The port waiting to be tried again, and why it would not open. */
  get waiting(): { port: SerialPortLike; why: Label } | undefined {
    return this.retry;
  }

  /** Failed opens in a row. */
  get failures(): number {
    return this.failed;
  }

  /** An open succeeded, or the user chose a port: the backoff starts again from its first wait. */
  reset(): void {
    this.failed = 0;
  }

  /** Try the port again after the backoff's next wait. */
  schedule(port: SerialPortLike, why: Label): void {
    const waitMs = OPEN_RETRY_MS[Math.min(this.failed, OPEN_RETRY_MS.length - 1)];
    this.failed++;
    this.retry = { port, atMs: this.clock() + waitMs, why, timer: setTimeout(() => this.check(), waitMs) };
  }

  /**
   * Try the port again once its time (host time) has come. A timer wakes this in real time; under the manual
   * clock host time moves only with the steps, which call it too (afterStep), so a timer that finds the clock
   * where it left it does not wait again.
   */
  check(): void {
    const r = this.retry;
    if (!r) return;
    const now = this.clock();
    if (now < r.atMs) {
      const armedAt = now;
      clearTimeout(r.timer);
      r.timer = setTimeout(() => {
        if (this.clock() !== armedAt) this.check();
      }, r.atMs - now);
      return;
    }
    this.stop();
    this.events.due(r.port);
  }

  stop(): void {
    if (!this.retry) return;
    clearTimeout(this.retry.timer);
    this.retry = undefined;
    this.events.changed();
  }
}

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { SIM_TICK_MS, startTicker } from './ticker';

describe('the Sim α ticker', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('ticks every SIM_TICK_MS with the wall time since the last tick, until stopped', () => {
    const elapsed: number[] = [];
    const stop = startTicker((_now, elapsedS) => elapsed.push(elapsedS));
    vi.advanceTimersByTime(10 * SIM_TICK_MS);
    expect(elapsed).toHaveLength(10);
    for (const e of elapsed) expect(e).toBeCloseTo(SIM_TICK_MS / 1000, 9);
    stop();
    vi.advanceTimersByTime(10 * SIM_TICK_MS);
    expect(elapsed).toHaveLength(10);
  });
});

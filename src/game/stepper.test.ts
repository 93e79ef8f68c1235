import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DivergenceError } from '../physics/sim';
import { manualClock, realTimeClock } from './clock';
import { Stepper, type SteppedWorld, type StepperParts } from './stepper';

/** A Sim α stand-in: 1 ms steps, and a mind whose prediction is late from `lateAtS` until `arrive()`. */
function fakeWorld(lateAtS: number) {
  let resolve = () => {};
  const arrival = new Promise<void>((r) => (resolve = r));
  let arrived = false;
  const alpha = {
    time: 0,
    timestep: 0.001,
    tick() {
      this.time += 0.001;
      return [];
    },
    mind: {
      waitFor: (t: number) => (!arrived && t + 1e-12 >= lateAtS ? arrival : undefined),
    },
  };
  const arrive = () => {
    arrived = true;
    resolve();
  };
  return { alpha, arrive };
}

function loopFor<W extends SteppedWorld>(
  world: W,
  maxHoldMs: number,
  parts: Partial<StepperParts<W>> = {},
): Stepper<W> {
  const settings = { maxPredictionHoldMs: maxHoldMs, timeScale: 1, maxLagPerFrameMs: 50 };
  return new Stepper<W>({ world: () => world, clock: realTimeClock(() => settings), ...parts });
}

describe('the real-time loop and a late prediction', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('holds Sim α where the prediction is due and runs the owed steps when it arrives', async () => {
    const { alpha, arrive } = fakeWorld(0.01);
    const loop = loopFor(alpha, 250);
    loop.advance(0, 0.03);
    expect(alpha.time).toBeCloseTo(0.01, 12);
    loop.advance(16, 0.016);
    expect(alpha.time).toBeCloseTo(0.01, 12);
    arrive();
    await vi.advanceTimersByTimeAsync(0);
    expect(alpha.time).toBeCloseTo(0.046, 12);
    expect(loop.holds).toBe(1);
  });

  it('gives up holding after maxPredictionHoldMs and does not hold again for the same prediction', async () => {
    const { alpha } = fakeWorld(0.005);
    const loop = loopFor(alpha, 100);
    loop.advance(0, 0.02);
    expect(alpha.time).toBeCloseTo(0.005, 12);
    await vi.advanceTimersByTimeAsync(100);
    expect(alpha.time).toBeCloseTo(0.02, 12);
    loop.advance(116, 0.01);
    expect(alpha.time).toBeCloseTo(0.03, 12);
    expect(loop.holds).toBe(1);
  });

  it('never holds with maxPredictionHoldMs = 0', () => {
    const { alpha } = fakeWorld(0.005);
    const loop = loopFor(alpha, 0);
    loop.advance(0, 0.02);
    expect(alpha.time).toBeCloseTo(0.02, 12);
    expect(loop.holds).toBe(0);
  });
});

describe('a divergence', () => {
  /** A Sim α stand-in that diverges at each of the given times (s), and counts its resets. */
  function divergingWorld(atS: number[]) {
    return {
      time: 0,
      timestep: 0.001,
      resets: 0,
      tick() {
        const t = this.time;
        this.time += 0.001;
        if (atS.some((a) => Math.abs(a - t) < 1e-9)) throw new DivergenceError(t);
        return [];
      },
      reset() {
        this.resets++;
      },
    };
  }

  it('within the first 0.1 s of a world is early (the page reverts its settings); later it is not', () => {
    const seen: { early: boolean; t: number }[] = [];
    let good = 0;
    const loop = loopFor(divergingWorld([0.05, 1.5]), 0, {
      diverged: (e, worldS) => seen.push({ early: worldS < 0.1, t: e.timeS }),
      ranFor: { atS: 1, then: () => good++ },
    });
    for (let i = 0; i < 100; i++) loop.advance(i * 20, 0.02);
    expect(seen.map((s) => s.early)).toEqual([true, false]);
    expect(seen[0].t).toBeCloseTo(0.05, 9);
    expect(good).toBe(1);
    loop.restart();
    expect(good).toBe(1);
  });
});

describe('the manual clock, on the same stack', () => {
  it('waits for a due prediction however long it takes, and runs exactly the steps asked for', async () => {
    vi.useFakeTimers();
    const { alpha, arrive } = fakeWorld(0.005);
    const stepper = new Stepper({ world: () => alpha, clock: manualClock() });
    let done = false;
    const run = stepper.step(20).then(() => (done = true));
    stepper.advance(0, 1);
    await vi.advanceTimersByTimeAsync(10_000);
    expect(alpha.time).toBeCloseTo(0.005, 12);
    expect(done).toBe(false);
    arrive();
    await run;
    expect(alpha.time).toBeCloseTo(0.02, 12);
    expect(stepper.holds).toBe(1);
    vi.useRealTimers();
  });

  it('ends a run only once its last step’s observer has settled, and hands a divergence to its caller', async () => {
    const { alpha } = fakeWorld(Infinity);
    const settled: number[] = [];
    const stepper = new Stepper({
      world: () => alpha,
      clock: manualClock(),
      afterStep: (w) => Promise.resolve().then(() => void settled.push(w.time)),
    });
    await stepper.step(3);
    expect(settled.map((t) => +t.toFixed(6))).toEqual([0.001, 0.002, 0.003]);
    const diverging = {
      time: 0,
      timestep: 0.001,
      tick: () => {
        throw new DivergenceError(0);
      },
    };
    const seen: number[] = [];
    const failing = new Stepper({ world: () => diverging, clock: manualClock(), diverged: (e) => seen.push(e.timeS) });
    await expect(failing.step(5)).rejects.toBeInstanceOf(DivergenceError);
    expect(seen).toEqual([0]);
    expect(failing.busy).toBe(false);
  });
});

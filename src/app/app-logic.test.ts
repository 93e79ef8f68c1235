import { describe, expect, it } from 'vitest';
import { advanceAccumulator } from '../game/clock';
import { parseUrlOptions } from './url-options';
import { RollingStats } from '../math/rolling-stats';

describe('real-time accumulator', () => {
  it('runs whole steps and carries the remainder', () => {
    const a = advanceAccumulator(0.0004, 0.0163, 0.001, 0.05);
    expect(a.steps).toBe(16);
    expect(a.accumulatorS).toBeCloseTo(0.0007, 12);
    expect(a.droppedS).toBe(0);
  });
  it('drops time beyond the cap instead of spiralling', () => {
    const a = advanceAccumulator(0, 2.0, 0.001, 0.05);
    expect(a.steps).toBe(50);
    expect(a.droppedS).toBeCloseTo(1.95, 12);
  });
});

describe('URL options', () => {
  it('read clock=manual and seed=N, and report bad values', () => {
    expect(parseUrlOptions('?clock=manual&seed=42')).toEqual({
      manualClock: true,
      seed: 42,
      predict: true,
      device: 'serial',
      errors: [],
    });
    expect(parseUrlOptions('?predict=off').predict).toBe(false);
    expect(parseUrlOptions('?device=emulated').device).toBe('emulated');
    const bad = parseUrlOptions('?clock=fast&seed=abc&predict=maybe&device=usb');
    expect(bad.manualClock).toBe(false);
    expect(bad.device).toBe('serial');
    expect(bad.errors).toHaveLength(4);
  });
});

describe('rolling statistics', () => {
  it('give mean, median and p99 of the last N samples', () => {
    const s = new RollingStats(100);
    for (let i = 1; i <= 200; i++) s.push(i);
    const { mean, median, p99 } = s.summary();
    expect(mean).toBeCloseTo(150.5, 12);
    expect(median).toBe(151);
    expect(p99).toBe(200);
  });
});

import { describe, expect, it } from 'vitest';
import { advanceAccumulator } from './clock';
import { DEFAULT_SETTINGS, loadSettings, patchSettings, saveSettings, SettingsError } from './settings';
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

describe('settings', () => {
  it('validate every key and change nothing on a bad patch', () => {
    expect(patchSettings(DEFAULT_SETTINGS, { heightM: 1.8 }).heightM).toBe(1.8);
    expect(() => patchSettings(DEFAULT_SETTINGS, { heightM: 1.8, weightKg: -3 })).toThrow(SettingsError);
    expect(() => patchSettings(DEFAULT_SETTINGS, { heigth: 1.8 })).toThrow(/unknown setting "heigth"/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { timestepMs: Number.NaN })).toThrow(/timestepMs/);
    expect(patchSettings(DEFAULT_SETTINGS, { distanceM: null }).distanceM).toBeNull();
  });
  it('persist, and ignore stored keys that no longer validate', () => {
    const store = new Map<string, string>();
    const storage = { getItem: (k: string) => store.get(k) ?? null, setItem: (k: string, v: string) => void store.set(k, v) };
    saveSettings(storage, { ...DEFAULT_SETTINGS, weightKg: 72 });
    expect(loadSettings(storage).settings.weightKg).toBe(72);
    store.set([...store.keys()][0], JSON.stringify({ weightKg: 9999, heightM: 1.75 }));
    const loaded = loadSettings(storage);
    expect(loaded.settings.weightKg).toBe(DEFAULT_SETTINGS.weightKg);
    expect(loaded.settings.heightM).toBe(1.75);
    expect(loaded.warning).toMatch(/weightKg/);
    store.set([...store.keys()][0], '{not json');
    expect(loadSettings(storage).warning).toMatch(/unreadable/);
  });
});

describe('URL options', () => {
  it('read clock=manual and seed=N, and report bad values', () => {
    expect(parseUrlOptions('?clock=manual&seed=42')).toEqual({ manualClock: true, seed: 42, predict: true, device: 'serial', errors: [] });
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

describe('gain settings', () => {
  it('are validated and reach the controllers', async () => {
    const { controlGainsOf } = await import('./settings');
    expect(() => patchSettings(DEFAULT_SETTINGS, { handKp: -1 })).toThrow(/handKp/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { chestKd: Number.POSITIVE_INFINITY })).toThrow(/chestKd/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { headKp: 2e6 })).toThrow(/100000/);
    const s = patchSettings(DEFAULT_SETTINGS, { handKp: 3000, pelvisKw: 0 });
    expect(controlGainsOf(s).hand.kp).toBe(3000);
    expect(controlGainsOf(s).pelvis.kw).toBe(0);
  });
});

describe('SPIDAR-H settings', () => {
  it('default to the original’s 4 N and a FORCE rate of at least 250 Hz, and are validated', async () => {
    const { spidarSettingsOf } = await import('./settings');
    expect(spidarSettingsOf(DEFAULT_SETTINGS)).toMatchObject({ maxForceN: 4, tMinN: 0.5, tMaxN: 20, watchdogMs: 100 });
    expect(DEFAULT_SETTINGS.spidarForceRateHz).toBeGreaterThanOrEqual(250);
    expect(() => patchSettings(DEFAULT_SETTINGS, { spidarForceRateHz: 100 })).toThrow(/spidarForceRateHz/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { spidarBaudRate: 9600.5 })).toThrow(/whole number/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { spidarTMinN: 3, spidarTMaxN: 2 })).toThrow(/below spidarTMaxN/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { spidarWatchdogMs: 10, spidarForceRateHz: 250 })).toThrow(/4 FORCE periods/);
    expect(() => patchSettings(DEFAULT_SETTINGS, { spidarUsbFilters: 'stm32' })).toThrow(/not a USB filter/);
    expect(patchSettings(DEFAULT_SETTINGS, { spidarUsbFilters: '0483:5740, 2e8a' }).spidarUsbFilters).toBe('0483:5740, 2e8a');
  });
});

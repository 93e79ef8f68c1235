import { describe, expect, it } from 'vitest';
import { DEFAULT_SETTINGS } from '../settings/settings';
import { changedSettings, divergenceMessage, loadLastGood, revertTarget, saveLastGood } from './divergence';

function memoryStorage(): Storage {
  const m = new Map<string, string>();
  return {
    getItem: (k) => m.get(k) ?? null,
    setItem: (k, v) => void m.set(k, v),
    removeItem: (k) => void m.delete(k),
    clear: () => m.clear(),
    key: () => null,
    get length() {
      return m.size;
    },
  };
}

describe('a divergence message', () => {
  it('names each setting that differs from its default by label, value and unit, in both languages', () => {
    const s = { ...DEFAULT_SETTINGS, pelvisKw: 500, heightM: 1.8 };
    const changed = changedSettings(s);
    expect(changed.en).toMatch(/500 N·m·s\/rad/);
    expect(changed.en).toMatch(/1\.8 m/);
    expect(changed.en).not.toMatch(/pelvisKw|heightM/);
    expect(changed.ja).toMatch(/500 N·m·s\/rad/);
    const m = divergenceMessage(s, 0.0031);
    expect(m.en).toContain('t = 0.003 s');
    expect(m.en).toContain(changed.en);
    expect(divergenceMessage(DEFAULT_SETTINGS, 1).en).toContain('defaults: none');
    expect(changedSettings({ ...DEFAULT_SETTINGS, camera: 'side' })).toEqual(changedSettings(DEFAULT_SETTINGS));
    expect(divergenceMessage(s, 0.01, 'last good').en).toMatch(/Back to the last settings that ran/);
  });
});

describe('going back after an early divergence', () => {
  it('goes to the last settings that ran, else the defaults, and never to the same settings', () => {
    const bad = { ...DEFAULT_SETTINGS, pelvisKw: 500 };
    const good = { ...DEFAULT_SETTINGS, heightM: 1.8 };
    expect(revertTarget(bad, good)).toEqual({ settings: good, which: 'last good' });
    expect(revertTarget(bad, undefined)).toEqual({ settings: DEFAULT_SETTINGS, which: 'defaults' });
    expect(revertTarget(bad, bad)).toEqual({ settings: DEFAULT_SETTINGS, which: 'defaults' });
    expect(revertTarget(DEFAULT_SETTINGS, undefined)).toBeUndefined();
  });

  it('keeps the last settings that ran in storage, and ignores unreadable ones', () => {
    const storage = memoryStorage();
    expect(loadLastGood(storage)).toBeUndefined();
    saveLastGood(storage, { ...DEFAULT_SETTINGS, heightM: 1.8 });
    expect(loadLastGood(storage)?.heightM).toBe(1.8);
    storage.setItem('rvh.settings.lastGood.v1', '{not json');
    expect(loadLastGood(storage)).toBeUndefined();
  });
});

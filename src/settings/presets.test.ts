import { describe, expect, it } from 'vitest';
import { presetOf, PRESET_IDS, PRESET_KEYS, PRESETS } from './presets';
import { DEFAULT_SETTINGS, patchSettings } from './settings';

describe('the opponent presets', () => {
  it('are the defaults at master, and each bundle is valid settings that the switch then shows', () => {
    expect(presetOf(DEFAULT_SETTINGS)).toBe('master');
    for (const id of PRESET_IDS) {
      const s = patchSettings(DEFAULT_SETTINGS, PRESETS[id]);
      expect(presetOf(s)).toBe(id);
      for (const k of PRESET_KEYS) expect(s[k]).toBe(PRESETS[id][k]);
    }
  });

  it('are told apart, and a bundle key set on its own is no preset', () => {
    const bundles = PRESET_IDS.map((id) => JSON.stringify(PRESETS[id]));
    expect(new Set(bundles).size).toBe(PRESET_IDS.length);
    expect(PRESETS.training.reactionDelayS).toBeGreaterThan(PRESETS.fair.reactionDelayS);
    expect(PRESETS.fair.reactionDelayS).toBeGreaterThan(PRESETS.master.reactionDelayS);
    expect(presetOf(patchSettings(DEFAULT_SETTINGS, { reactionDelayS: 0.05 }))).toBeUndefined();
  });
});

import { describe, expect, it } from 'vitest';
import { REGIONS } from './regions';
import { STRINGS, paramsOf, t, type StringKey } from './strings';

describe('study strings', () => {
  it('have the same keys in ja and en, none empty', () => {
    expect(Object.keys(STRINGS.ja).sort()).toEqual(Object.keys(STRINGS.en).sort());
    for (const lang of ['ja', 'en'] as const)
      for (const [key, text] of Object.entries(STRINGS[lang])) expect(text.trim(), `${lang} ${key}`).not.toBe('');
  });
  it('ask for the same {params} in both languages', () => {
    for (const key of Object.keys(STRINGS.en) as StringKey[])
      expect(new Set(paramsOf(STRINGS.ja[key])), key).toEqual(new Set(paramsOf(STRINGS.en[key])));
  });
  it('label every region', () => {
    for (const r of REGIONS) expect(t('ja', `region.${r}`)).toBeTruthy();
    expect(REGIONS.map((r) => t('ja', `region.${r}`))).toEqual(['左頭', '右頭', '左胸', '右胸']);
  });
  it('fill in {params}, and throw on a missing one', () => {
    expect(t('en', 'trial.progress', { n: 3, total: 32 })).toBe('Clip 3 of 32');
    expect(t('ja', 'results.accuracy', { value: '0.802' })).toBe('識別正答率: 0.802');
    expect(() => t('en', 'trial.progress', { n: 3 })).toThrow(/\{total\}/);
  });
});

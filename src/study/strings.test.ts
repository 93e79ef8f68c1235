import { describe, expect, it } from 'vitest';
import { catalogProblems, catalogs, fill } from '../i18n/catalog';
import { LANGS } from '../i18n/lang';
import { REGIONS } from './regions';
import { STRINGS, STUDY_TEXT, type StudyKey } from './strings';

describe('study strings', () => {
  it('are a registered catalog, every key in ja and en, none empty, the same {params} in both', () => {
    expect(catalogs().get('study')).toBe(STUDY_TEXT);
    expect(catalogProblems('study', STUDY_TEXT)).toEqual([]);
    for (const [key, label] of Object.entries(STUDY_TEXT))
      for (const lang of LANGS) expect(label[lang]?.trim(), `${lang} ${key}`).toBeTruthy();
  });
  it('give each language every key, as the e2e specs read them', () => {
    for (const lang of LANGS) expect(Object.keys(STRINGS[lang]).sort()).toEqual(Object.keys(STUDY_TEXT).sort());
    expect(STRINGS.ja['setup.title']).toBe(STUDY_TEXT['setup.title'].ja);
  });
  it('label every region and confidence level', () => {
    expect(REGIONS.map((r) => STUDY_TEXT[`region.${r}`].ja)).toEqual(['左頭', '右頭', '左胸', '右胸']);
    // Whose left: the VH's own (regions.ts), not the participant's, who faces it.
    expect(REGIONS.map((r) => STUDY_TEXT[`region.${r}`].en)).toEqual([
      'Head, the VH’s left',
      'Head, the VH’s right',
      'Chest, the VH’s left',
      'Chest, the VH’s right',
    ]);
    for (const level of [1, 2, 3, 4, 5]) expect(STUDY_TEXT[`confidence.${level}` as StudyKey]).toBeDefined();
  });
  it('fill in {params}', () => {
    expect(fill(STUDY_TEXT['trial.progress'], { n: 3, total: 32 }).en).toBe('Clip 3 of 32');
    expect(fill(STUDY_TEXT['results.accuracy'], { value: '0.802' }).ja).toBe('識別正答率：0.802');
    // @ts-expect-error: a template's {params} are the compiler's to check
    expect(fill(STUDY_TEXT['trial.progress'], { n: 3 }).en).toBe('Clip 3 of {total}');
    const region = STUDY_TEXT['region.chest-left'];
    expect(fill(STUDY_TEXT['feedback.incorrect'], { region })).toEqual({
      en: 'Not this time: the attack was at Chest, the VH’s left.',
      ja: '不正解です。攻撃されたのは左胸でした。',
    });
  });
});

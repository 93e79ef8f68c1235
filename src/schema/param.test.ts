import { describe, expect, it } from 'vitest';
import { catalogProblems } from '../i18n/catalog';
import { bool, choice, crossIssues, int, issueText, nullableNum, num, PARAM_TEXT, text, validateValue } from './param';

const base = { group: 'g', rebuilds: 'nothing', source: 'test' } as const;
const height = num({
  ...base,
  key: 'heightM',
  default: 1.7,
  unit: 'm',
  range: [1.2, 2.2],
  step: 0.01,
  label: { en: 'Height', ja: '身長' },
});
const steps = int({
  ...base,
  key: 'n',
  default: 3,
  unit: '',
  range: [1, 9],
  step: 1,
  label: { en: 'Samples', ja: 'サンプル数' },
});
const distance = nullableNum({
  ...base,
  key: 'distanceM',
  default: null,
  unit: 'm',
  range: [0.4, 2],
  step: 0.01,
  nullMeans: { en: 'auto', ja: '自動' },
  label: { en: 'Distance', ja: '対戦距離' },
});
const camera = choice({
  ...base,
  key: 'camera',
  default: 'user',
  unit: '',
  choices: ['user', 'side'],
  label: { en: 'Camera', ja: 'カメラ' },
});
const shadows = bool({ ...base, key: 'shadows', default: true, unit: '', label: { en: 'Shadows', ja: '影' } });
const filters = text({
  ...base,
  key: 'filters',
  default: '',
  unit: '',
  label: { en: 'USB filters', ja: 'USB フィルタ' },
  check: {
    doc: { en: 'hex', ja: '16 進' },
    reason: (v) => (v.includes('x') ? { en: 'no x', ja: 'x は不可' } : undefined),
  },
});

describe('validation messages', () => {
  it('name the setting by its label, give the range with its unit, and say what was typed', () => {
    expect(validateValue(height, -1)).toEqual({
      en: 'Height must be 1.2–2.2 m; got -1',
      ja: '身長は 1.2〜2.2 m にしてください（入力：-1）',
    });
    expect(validateValue(height, 'tall')?.en).toBe('Height must be 1.2–2.2 m; got "tall"');
    expect(validateValue(height, 'tall')?.ja).toBe('身長は 1.2〜2.2 m にしてください（入力："tall"）');
    expect(validateValue(height, '')?.ja).toBe('身長は 1.2〜2.2 m にしてください（入力：空欄）');
    expect(validateValue(steps, 2.5)?.ja).toBe('サンプル数は 1〜9 の整数にしてください（入力：2.5）');
    expect(validateValue(distance, 3)?.ja).toBe('対戦距離は 0.4〜2 m、または空欄（自動）にしてください（入力：3）');
    expect(validateValue(camera, 'top')?.en).toBe('Camera must be one of user, side; got "top"');
    expect(validateValue(shadows, 'yes')?.ja).toBe('影は true か false にしてください（入力："yes"）');
    expect(validateValue(filters, 'x1')).toEqual({
      en: 'USB filters: no x; got "x1"',
      ja: 'USB フィルタ：x は不可（入力："x1"）',
    });
    expect(validateValue(filters, '0483')).toBeUndefined();
  });

  it('report NaN, infinities and odd values as they were, never as null', () => {
    expect(validateValue(height, Number.NaN)?.en).toMatch(/got NaN$/);
    expect(validateValue(height, -Infinity)?.en).toMatch(/got -Infinity$/);
    expect(validateValue(height, undefined)?.en).toMatch(/got undefined$/);
    expect(validateValue(height, () => 1)?.en).toMatch(/got a function$/);
    const loop: Record<string, unknown> = {};
    loop.self = loop;
    expect(validateValue(height, loop)?.en).toMatch(/got an object that is not JSON$/);
  });

  it('name the settings a broken constraint ties together by their labels, and put the keys first for scripts', () => {
    const checks = [{ keys: ['heightM', 'n'] as const, check: () => false, message: { en: 'too tall', ja: '高すぎ' } }];
    const [issue] = crossIssues(checks, { heightM: 2, n: 3 }, [height, steps]);
    expect(issue.message).toEqual({
      en: 'too tall; got Height = 2, Samples = 3',
      ja: '高すぎ（入力：身長 = 2、サンプル数 = 3）',
    });
    expect(issueText(issue, 'ja')).toBe('heightM, n: 高すぎ（入力：身長 = 2、サンプル数 = 3）');
  });

  it('have every message in both languages with the same parameters', () => {
    expect(catalogProblems('schema', PARAM_TEXT)).toEqual([]);
  });
});

import { afterEach, describe, expect, it } from 'vitest';
import { catalogProblems, catalogs, defineCatalog, fill, paramsOf, type Catalog } from './catalog';
import { browserLang, currentLang, onLangChange, resolveLang, setLang } from './lang';

describe('message catalogs', () => {
  it('fill {name}s in both languages, a label parameter in each its own', () => {
    const c = defineCatalog('test catalog', {
      refused: { en: '{name} must be {range}; got {got}', ja: '{name}は {range} にしてください（入力: {got}）' },
    } as const);
    const m = fill(c.refused, { name: { en: 'Height', ja: '身長' }, range: '1.2–2.2 m', got: -1 });
    expect(m).toEqual({ en: 'Height must be 1.2–2.2 m; got -1', ja: '身長は 1.2–2.2 m にしてください（入力: -1）' });
    expect(catalogs().get('test catalog')).toBe(c);
  });

  it('leave an unknown {name} and a brace of plain text as they are', () => {
    const l = { en: 'rvh.punch: retarget must be { atShare, target }, got {got}', ja: '{got}' } as const;
    expect(fill(l, { got: 'null' }).en).toBe('rvh.punch: retarget must be { atShare, target }, got null');
    expect(paramsOf('{a} and {b}, { c }')).toEqual(['a', 'b']);
  });

  it('report a missing or empty text, or parameters that differ between the languages', () => {
    expect(catalogProblems('c', { a: { en: 'x {n}', ja: 'x {n}' } })).toEqual([]);
    expect(catalogProblems('c', { a: { en: 'x {n}', ja: 'x' }, b: { en: 'y', ja: ' ' } })).toEqual([
      'c/a: parameters differ (n / )',
      'c/b: no Japanese',
    ]);
    const oneLanguage = { c: { ja: 'z' }, d: { en: 'w' } } as unknown as Catalog;
    expect(catalogProblems('c', oneLanguage)).toEqual(['c/c: no English', 'c/d: no Japanese']);
  });
});

describe('the page language', () => {
  afterEach(() => setLang('en'));

  it('follows the first browser language the page has, else English', () => {
    expect(browserLang(['ja-JP', 'en-US'])).toBe('ja');
    expect(browserLang(['fr-FR', 'JA'])).toBe('ja');
    expect(browserLang(['en-GB', 'ja'])).toBe('en');
    expect(browserLang(['de'])).toBe('en');
    expect(browserLang([])).toBe('en');
    expect(resolveLang('en', ['ja-JP'])).toBe('en');
    expect(resolveLang('auto', ['ja-JP'])).toBe('ja');
  });

  it('tells every listener once per change', () => {
    const heard: string[] = [];
    const stop = onLangChange((l) => heard.push(l));
    setLang('ja');
    setLang('ja');
    setLang('en');
    stop();
    setLang('ja');
    expect(heard).toEqual(['ja', 'en']);
    expect(currentLang()).toBe('ja');
  });
});

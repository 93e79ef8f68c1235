// The main page in Japanese and English: every catalog complete in both, no key ever shown, the switch re-renders
// every text without a reload, and a refused setting says why next to its field, by label and unit, quoting
// what was typed.
import { expect, type Page } from '@playwright/test';
import { openApp, shareApp, test } from './helpers';
import { DEV_URL } from './servers';

type Lang = 'ja' | 'en';

/** Every catalog the page registered, and the study's strings: the problems found, and every key. */
const catalogReport = (page: Page) =>
  page.evaluate<{
    problems: string[];
    keys: string[];
    names: string[];
  }>(`Promise.all([import('/src/i18n/catalog.ts'), import('/src/study/strings.ts')]).then(([c, s]) => {
    const problems = [];
    const keys = [];
    const names = [];
    for (const [name, catalog] of c.catalogs()) {
      names.push(name);
      problems.push(...c.catalogProblems(name, catalog));
      keys.push(...Object.keys(catalog));
    }
    const ja = Object.keys(s.STRINGS.ja).sort();
    const en = Object.keys(s.STRINGS.en).sort();
    if (ja.join() !== en.join()) problems.push('study strings: ja and en keys differ');
    return { problems, keys, names };
  })`);

/** What a visitor can read: the page's visible text with the help, the panel and every settings group open. */
async function visibleText(page: Page): Promise<string> {
  await page.evaluate(() => {
    (document.getElementById('settings') as HTMLDetailsElement).open = true;
    document.getElementById('help')!.hidden = false;
  });
  return page.evaluate(() => document.body.innerText);
}

const setLanguage = (page: Page, language: 'auto' | Lang) => page.locator('#language').selectOption(language);

/** Type into a setting's field and leave it; returns the message next to that field. */
async function typeInto(page: Page, key: string, typed: string): Promise<string> {
  await page.evaluate(() => {
    (document.getElementById('settings') as HTMLDetailsElement).open = true;
  });
  const field = page.locator(`#settings-form [data-key=${key}] input`);
  await field.fill(typed);
  await field.press('Tab');
  const error = page.locator(`#settings-form [data-key=${key}] .field-error`);
  await expect(error).toBeVisible();
  return error.innerText();
}

// The tests in the browser's default language share a page: the language, the HUD, the help and the form are put
// back before each.
test.describe(() => {
  // The catalogs are read from the page's own modules, which only a dev server serves: these tests run on the
  // tests' dev server, not on the build the others use.
  test.use({ baseURL: DEV_URL });
  const app = shareApp();

  test('every catalog has both languages with the same parameters', async () => {
    const { page } = app;
    const { problems, names } = await catalogReport(page);
    expect(problems).toEqual([]);
    for (const name of ['page', 'hud', 'schema', 'settings', 'settings form', 'setting choices', 'app', 'body'])
      expect(names).toContain(name);
  });

  for (const lang of ['ja', 'en'] as const) {
    test(`in ${lang} the page shows no key names, nothing undefined and no unfilled parameter`, async () => {
      const { page, errors } = app;
      await setLanguage(page, lang);
      expect(await page.evaluate(() => document.documentElement.lang)).toBe(lang);
      const { keys } = await catalogReport(page);
      const settingKeys = await page.evaluate(() => Object.keys(window.rvh.settings));
      // A key that could be an ordinary word ("ready", "left") cannot be told from text; these can.
      const keyLike = [...keys, ...settingKeys].filter((k) => /[.A-Z_]/.test(k) && k.length > 3);
      for (const hud of ['visitor', 'developer'] as const) {
        await page.evaluate((h) => {
          window.rvh.settings.hud = h;
        }, hud);
        await page.evaluate(() => window.rvh.step(5));
        const text = await visibleText(page);
        expect(text.length).toBeGreaterThan(1000);
        expect(keyLike.filter((k) => new RegExp(`(^|[^\\w.])${k.replace(/\./g, '\\.')}($|[^\\w])`).test(text))).toEqual(
          [],
        );
        expect(text).not.toMatch(/undefined|\[object|\{\w+\}/);
        if (lang === 'ja') {
          await expect(page.locator('#help')).toContainText('あなたはアバター');
          await expect(page.locator('#settings-form')).toContainText('身長');
        } else {
          expect(text).not.toMatch(/[\u3040-\u30ff]/);
        }
      }
      await expect(page.locator('#hud')).toContainText(lang === 'ja' ? 'スコア' : 'score');
      expect(errors).toEqual([]);
    });
  }

  test('the switch changes the help, the HUD, the panel and the form at once, without a reload', async () => {
    const { page } = app;
    await setLanguage(page, 'en');
    await page.evaluate(() => {
      (window as unknown as { sameDocument: boolean }).sameDocument = true;
    });
    await page.keyboard.press('?');
    await expect(page.locator('#help')).toContainText('You are the avatar');
    await expect(page.locator('#hud')).toContainText('VH: ready');
    await expect(page.locator('#hud')).toContainText('Score: you landed 0');
    await setLanguage(page, 'ja');
    await expect(page.locator('#help')).toContainText('あなたはアバター');
    await expect(page.locator('#hud')).toContainText('VH：構え');
    await expect(page.locator('#hud')).toContainText('スコア：あなたの命中 0');
    await expect(page.locator('#controls')).toContainText('クリック：カーソルの下の点にパンチ');
    await expect(page.locator('#switch-hand')).toHaveText('操作する手：右');
    await expect(page.locator('#settings-form legend').first()).toHaveText('ページ');
    await expect(page.locator('[data-key=camera] option[value=side]')).toHaveText('横から');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('ja');
    expect(await page.evaluate(() => (window as unknown as { sameDocument?: boolean }).sameDocument)).toBe(true);
    // The choice persists, and the developer HUD speaks it too.
    expect(await page.evaluate(() => window.rvh.settings.language)).toBe('ja');
    await page.evaluate(() => {
      window.rvh.settings.hud = 'developer';
    });
    await expect(page.locator('#hud')).toContainText('Sim α の 1 ステップ');
    await setLanguage(page, 'en');
    await expect(page.locator('#hud')).toContainText('Sim α step');
    await expect(page.locator('#help')).toContainText('You are the avatar');
  });

  test('a refused setting shows its message next to its field: label, range with unit, what was typed', async () => {
    const { page } = app;
    await setLanguage(page, 'en');
    expect(await typeInto(page, 'heightM', 'tall')).toBe('Height must be 1.2–2.2 m; got "tall"');
    expect(await page.evaluate(() => window.rvh.settings.heightM)).toBe(1.7);
    await expect(page.locator('#settings-form [data-key=heightM] input')).toHaveValue('1.7');
    expect(await typeInto(page, 'heightM', '-1')).toBe('Height must be 1.2–2.2 m; got -1');
    expect(await typeInto(page, 'heightM', 'NaN')).toBe('Height must be 1.2–2.2 m; got NaN');
    expect(await typeInto(page, 'weightKg', '')).toBe('Weight must be 30–150 kg; got nothing (an empty field)');
    expect(await typeInto(page, 'spidarBaudRate', '9600.5')).toBe(
      'SPIDAR-H baud rate must be a whole number, 1200–4000000 baud; got 9600.5',
    );
    expect(await typeInto(page, 'distanceM', '5')).toBe('Distance must be 0.4–2 m, or empty for auto (null); got 5');
    expect(await typeInto(page, 'spidarUsbFilters', 'stm32')).toMatch(/^SPIDAR-H USB filters: .*; got "stm32"$/);
    expect(await typeInto(page, 'guardU', '0.9')).toMatch(
      /guard u must be below s .*; got Guard u = 0.9, Guard s = 0\.\d+$/,
    );
    // A value typed the Japanese way is read as the number it is.
    await page.locator('#settings-form [data-key=heightM] input').fill('１．８');
    await page.locator('#settings-form [data-key=heightM] input').press('Tab');
    expect(await page.evaluate(() => window.rvh.settings.heightM)).toBe(1.8);
    await expect(page.locator('#settings-form [data-key=heightM] .field-error')).toBeHidden();

    // rvh.settings reads the same, after the key a script used; NaN and __proto__ say what they are.
    const thrown = await page.evaluate(() =>
      [
        () => (window.rvh.settings.heightM = 'tall' as never),
        () => (window.rvh.settings.heightM = Number.NaN),
        () => (window.rvh.settings = JSON.parse('{"__proto__": 1}') as never),
      ].map((f) => {
        try {
          f();
          return 'accepted';
        } catch (e) {
          return (e as Error).message;
        }
      }),
    );
    expect(thrown).toEqual([
      'heightM: Height must be 1.2–2.2 m; got "tall"',
      'heightM: Height must be 1.2–2.2 m; got NaN',
      '__proto__: there is no setting "__proto__"',
    ]);

    // In Japanese, and a message on screen follows a switch of language.
    expect(await typeInto(page, 'heightM', 'tall')).toBe('Height must be 1.2–2.2 m; got "tall"');
    await setLanguage(page, 'ja');
    await expect(page.locator('#settings-form [data-key=heightM] .field-error')).toHaveText(
      '身長は 1.2〜2.2 m にしてください（入力："tall"）',
    );
    expect(await typeInto(page, 'weightKg', '-5')).toBe('体重は 30〜150 kg にしてください（入力：-5）');
    expect(
      await page.evaluate(() => {
        try {
          window.rvh.settings.weightKg = -5;
          return 'accepted';
        } catch (e) {
          return (e as Error).message;
        }
      }),
    ).toBe('weightKg: 体重は 30〜150 kg にしてください（入力：-5）');
  });
});

// Reads no catalog: on the build, which loads faster than the dev server's modules.
test('the browser’s language is the default, and a choice survives a reload', async ({ browser }) => {
  const context = await browser.newContext({ locale: 'ja-JP' });
  const page = await context.newPage();
  await openApp(page);
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('ja');
  await expect(page.locator('#panel-toggle')).toHaveText('操作と設定');
  await setLanguage(page, 'en');
  await page.reload();
  await page.evaluate(() => window.rvh.ready);
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
  await expect(page.locator('#language')).toHaveValue('en');
  await context.close();
});

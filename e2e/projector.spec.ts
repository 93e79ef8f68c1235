// The projector set-up: the guided calibration and its true-size test pattern, the aspect warning and its fit,
// and the default screen showing the VH's upper body.
import { readFileSync } from 'node:fs';
import { expect, type Page } from '@playwright/test';
import { openApp, shareApp, test } from './helpers';

const SHOWN_KEY = 'rvh.projectorSetup.shown';
const dialog = '#projector-setup';

const settings = (page: Page) => page.evaluate(() => ({ ...window.rvh.settings }));
const barWidth = async (page: Page) => (await page.locator('#projector-bar').boundingBox())!.width;
const innerWidth = (page: Page) => page.evaluate(() => window.innerWidth);

/** Type into one of the set-up's fields and commit it (change fires on Enter/blur). */
async function enter(page: Page, name: string, value: string): Promise<void> {
  const input = page.locator(`${dialog} input[name=${name}]`);
  await input.fill(value);
  await input.press('Enter');
  await input.blur();
}

/** The set-up already seen once, so switching to the projector does not open it. */
async function seen(page: Page): Promise<void> {
  await page.evaluate((key) => localStorage.setItem(key, '1'), SHOWN_KEY);
}

// The tests at the window's own size share a page (the storage, and with it the set-up seen, is emptied before
// each).
test.describe(() => {
  const app = shareApp('clock=manual&seed=7&predict=off');

  test('the set-up opens from its button, draws the 1 m bar at true size and corrects the size from its measure', async () => {
    const { page, errors } = app;
    await expect(page.locator(dialog)).toBeHidden();
    await page.click('#projector-setup-open');
    await expect(page.locator(dialog)).toBeVisible();
    await expect(page.locator(dialog)).toHaveAttribute('data-step', '1');
    // The live preview behind it is the projector view; the HUD and panel step aside.
    expect((await settings(page)).camera).toBe('projector');
    await expect(page.locator('#hud')).toBeHidden();

    const w = await innerWidth(page);
    expect((await settings(page)).screenWidthM).toBe(2);
    expect(await barWidth(page)).toBeCloseTo(w / 2, 0);

    // The tape read 95 cm: the image is 5 % smaller than calibrated, both ways.
    await page.fill(`${dialog} input[name=measuredCm]`, '95');
    await page.click(`${dialog} .measure button`);
    let s = await settings(page);
    expect(s.screenWidthM).toBe(1.9);
    expect(s.screenHeightM).toBe(1.069);
    expect(await barWidth(page)).toBeCloseTo(w / 1.9, 0);
    await expect(page.locator(`${dialog} .measure .field-error`)).toContainText('1.9 × 1.069');

    // A reading that is not a length says what was typed and changes nothing.
    await page.fill(`${dialog} input[name=measuredCm]`, 'tall');
    await page.click(`${dialog} .measure button`);
    await expect(page.locator(`${dialog} .measure .field-error`)).toContainText('“tall”');
    expect((await settings(page)).screenWidthM).toBe(1.9);
    // One that would make the screen too large is refused by the settings, next to the reading, and changes nothing.
    await page.fill(`${dialog} input[name=measuredCm]`, '900');
    await page.click(`${dialog} .measure button`);
    await expect(page.locator(`${dialog} .measure .field-error`)).toContainText('17.1');
    s = await settings(page);
    expect([s.screenWidthM, s.screenHeightM]).toEqual([1.9, 1.069]);

    // Typed values go through the settings' validation: the refusal shows next to its field.
    await enter(page, 'screenWidthM', '50');
    const widthError = page.locator(`${dialog} label:has(input[name=screenWidthM]) .field-error`);
    await expect(widthError).toBeVisible();
    await expect(widthError).toContainText('50');
    expect((await settings(page)).screenWidthM).toBe(1.9);
    await expect(page.locator(`${dialog} input[name=screenWidthM]`)).toHaveValue('1.9');
    await enter(page, 'screenWidthM', 'wide');
    await expect(widthError).toContainText('“wide”');
    await enter(page, 'screenWidthM', '2.4');
    await expect(widthError).toBeHidden();
    expect((await settings(page)).screenWidthM).toBe(2.4);

    await page.click(`${dialog} .nav button:text("Next")`);
    await expect(page.locator(dialog)).toHaveAttribute('data-step', '2');
    await expect(page.locator('#projector-person')).toBeAttached();
    await enter(page, 'screenBottomM', '0.7');
    await page.click(`${dialog} .nav button:text("Next")`);
    await expect(page.locator('#projector-pattern')).toBeHidden();
    await enter(page, 'screenDistanceM', '0.9');
    await page.click(`${dialog} .nav button:text("Next")`);
    await expect(page.locator(`${dialog} .summary`)).toContainText('2.4 × 1.069 m');
    await page.click(`${dialog} .nav button:text("Apply")`);
    await expect(page.locator(dialog)).toBeHidden();
    await expect(page.locator('#hud')).toBeVisible();
    s = await settings(page);
    expect([s.screenWidthM, s.screenHeightM, s.screenBottomM, s.screenDistanceM]).toEqual([2.4, 1.069, 0.7, 0.9]);

    // Kept across a reload, and the set-up, once seen, does not open by itself again.
    await openApp(page, 'clock=manual&seed=7&predict=off');
    s = await settings(page);
    expect([s.screenWidthM, s.screenHeightM, s.screenBottomM, s.screenDistanceM, s.camera]).toEqual([
      2.4,
      1.069,
      0.7,
      0.9,
      'projector',
    ]);
    await expect(page.locator(dialog)).toBeHidden();
    expect(errors).toEqual([]);
  });

  test('Cancel and Esc return to the values and the camera from before', async () => {
    const { page } = app;
    await page.click('#projector-setup-open');
    await enter(page, 'screenWidthM', '3');
    expect((await settings(page)).screenWidthM).toBe(3);
    await page.click(`${dialog} .nav .cancel`);
    await expect(page.locator(dialog)).toBeHidden();
    let s = await settings(page);
    expect([s.screenWidthM, s.camera]).toEqual([2, 'user']);

    await page.click('#projector-setup-open');
    await page.click(`${dialog} .nav button:text("Next")`);
    await enter(page, 'screenBottomM', '1');
    await page.locator(dialog).press('Escape');
    await expect(page.locator(dialog)).toBeHidden();
    s = await settings(page);
    expect([s.screenBottomM, s.camera]).toEqual([0.65, 'user']);
  });

  test('the first switch to the projector view opens the set-up, once', async () => {
    const { page } = app;
    await page.keyboard.press('v');
    await expect(page.locator(dialog)).toBeHidden();
    await page.keyboard.press('v');
    expect((await settings(page)).camera).toBe('projector');
    await expect(page.locator(dialog)).toBeVisible();
    // The page's keys still work from the dialog: V leaves the projector view, which closes it.
    await page.keyboard.press('v');
    await expect(page.locator(dialog)).toBeHidden();
    expect((await settings(page)).camera).toBe('user');
    for (let i = 0; i < 2; i++) await page.keyboard.press('v');
    expect((await settings(page)).camera).toBe('projector');
    await expect(page.locator(dialog)).toBeHidden();
  });

  test('a 4:3 screen on a 16:9 window is warned about; fit keeps the width; presentation hides the warning', async () => {
    const { page } = app;
    await seen(page);
    const warning = page.locator('#aspect-warning');
    await page.evaluate(() => {
      window.rvh.settings = { screenWidthM: 1.6, screenHeightM: 1.2 } as never;
    });
    // Only in the projector view.
    await expect(warning).toBeHidden();
    await page.evaluate(() => {
      window.rvh.settings.camera = 'projector';
    });
    await expect(warning).toBeVisible();
    await expect(warning).toContainText('33 % too wide');
    await page.screenshot({ path: '/tmp/projector-warning-1280.png' });
    await page.keyboard.press('p');
    await expect(warning).toBeHidden();
    await page.keyboard.press('Escape');
    await expect(warning).toBeVisible();

    await page.click('#aspect-warning .fit-height');
    await expect(warning).toBeHidden();
    const s = await settings(page);
    expect([s.screenWidthM, s.screenHeightM]).toEqual([1.6, 0.9]);

    // The other way: keep the height, widen.
    await page.evaluate(() => {
      window.rvh.settings.screenHeightM = 1.2;
    });
    await expect(warning).toContainText('too wide');
    await page.click('#aspect-warning .fit-width');
    await expect(warning).toBeHidden();
    expect((await settings(page)).screenWidthM).toBe(2.133);
    // Within 3 % is no warning: 2 % wider.
    await page.evaluate(() => {
      window.rvh.settings.screenWidthM = 2.176;
    });
    await expect(warning).toBeHidden();
  });

  test('the default screen shows the VH’s upper body in the projector view of a 16:9 window', async () => {
    const { page } = app;
    await seen(page);
    await page.evaluate(() => {
      window.rvh.settings.camera = 'projector';
    });
    await expect(page.locator('#aspect-warning')).toBeHidden();
    // The head's half height, as src/body/layout.ts's halfAxesM has it (the loader here cannot import its JSON).
    const params = JSON.parse(readFileSync(new URL('../models/body-params.json', import.meta.url), 'utf8')) as {
      links: { head: { axesRatio: [number, number, number] } };
    };
    const headHalfHeightM = (params.links.head.axesRatio[1] * (await settings(page)).heightM) / 2;
    for (const steps of [0, 3000]) {
      await page.evaluate((n) => window.rvh.step(n), steps);
      const r = await page.evaluate((half) => {
        const s = window.rvh.state();
        const head = s.vh.head.pos;
        const p = (q: number[]) => window.rvh.screenPoint([q[0], q[1], q[2]]);
        return {
          points: {
            'head top': p([head[0], head[1], head[2] + half]),
            pelvis: p(s.vh.waist.pos),
            'left glove': p(s.vh.left_hand.pos),
            'right glove': p(s.vh.right_hand.pos),
          },
          w: window.innerWidth,
          h: window.innerHeight,
        };
      }, headHalfHeightM);
      // 3 cm of screen inside each edge: 2.0 m over 1280 px is 19 px.
      const margin = 0.03 * (r.w / 2);
      for (const [name, q] of Object.entries(r.points)) {
        expect(q.x, `${name} x after ${steps} steps`).toBeGreaterThan(margin);
        expect(q.x, `${name} x after ${steps} steps`).toBeLessThan(r.w - margin);
        expect(q.y, `${name} y after ${steps} steps`).toBeGreaterThan(margin);
        expect(q.y, `${name} y after ${steps} steps`).toBeLessThan(r.h - margin);
      }
    }
    await page.screenshot({ path: '/tmp/projector-view-1280.png' });
  });
});

for (const viewport of [
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
]) {
  test(`the set-up at ${viewport.width}×${viewport.height}: the dialog stays on screen and clear of the bar`, async ({
    page,
  }) => {
    await page.setViewportSize(viewport);
    await openApp(page, 'clock=manual&seed=7&predict=off');
    // On a phone the set-up opens by itself on the first switch to the projector view (its button is in the sheet).
    await page.evaluate(() => {
      window.rvh.settings.camera = 'projector';
    });
    await expect(page.locator(dialog)).toBeVisible();
    const tag = `${viewport.width}`;
    const box = (await page.locator(dialog).boundingBox())!;
    const bar = (await page.locator('#projector-bar').boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.y).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(viewport.width);
    expect(box.y + box.height).toBeLessThanOrEqual(viewport.height);
    expect(bar.y + bar.height, 'the bar is above the dialog').toBeLessThan(box.y);
    expect(bar.width).toBeCloseTo(viewport.width / 2, 0);
    await page.screenshot({ path: `/tmp/projector-wizard-size-${tag}.png` });
    await page.click(`${dialog} .nav button:text("Next")`);
    await page.screenshot({ path: `/tmp/projector-wizard-bottom-${tag}.png` });
    await page.click(`${dialog} .nav button:text("Next")`);
    await page.click(`${dialog} .nav button:text("Next")`);
    await page.screenshot({ path: `/tmp/projector-wizard-apply-${tag}.png` });
    await page.click(`${dialog} .nav button:text("Apply")`);
    await page.screenshot({ path: `/tmp/projector-after-${tag}.png` });
  });
}

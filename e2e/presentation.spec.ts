// The page for visitors and the projector: presentation mode, fullscreen, help, pause and single step.
import { expect } from '@playwright/test';
import { openApp, shareApp, test } from './helpers';

// The tests of the manual clock's default page share it.
test.describe(() => {
  const app = shareApp('clock=manual&seed=7');

  test('presentation mode hides the HUD and the panel, and Esc restores them', async () => {
    const { page } = app;
    await expect(page.locator('#hud')).toBeVisible();
    await page.keyboard.press('p');
    await expect(page.locator('#hud')).toBeHidden();
    await expect(page.locator('#panel')).toBeHidden();
    await page.keyboard.press('Escape');
    await expect(page.locator('#hud')).toBeVisible();
    await expect(page.locator('#panel')).toBeVisible();
    await page.click('#present');
    await expect(page.locator('#panel')).toBeHidden();
  });

  test('F requests fullscreen, and ? opens the help', async () => {
    const { page } = app;
    await page.evaluate(() => {
      const w = window as unknown as { fullscreenRequests: number };
      w.fullscreenRequests = 0;
      document.documentElement.requestFullscreen = () => {
        w.fullscreenRequests++;
        return Promise.resolve();
      };
    });
    await page.keyboard.press('f');
    expect(await page.evaluate(() => (window as unknown as { fullscreenRequests: number }).fullscreenRequests)).toBe(1);
    await expect(page.locator('#help')).toBeHidden();
    await page.keyboard.press('?');
    await expect(page.locator('#help')).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(page.locator('#help')).toBeHidden();
  });
});

test('pause stops Sim α time, and a single step advances it by one frame', async ({ page }) => {
  await openApp(page, 'seed=7');
  await page.waitForFunction(() => window.rvh.state().time > 0.05);
  await page.keyboard.press(' ');
  await expect(page.locator('#hud')).toContainText('Paused');
  await page.evaluate(() => {
    window.rvh.settings.hud = 'developer';
  });
  await expect(page.locator('#hud')).toContainText('clock paused');
  const t1 = await page.evaluate(() => window.rvh.state().time);
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.rvh.state().time)).toBe(t1);
  await page.keyboard.press('.');
  const t2 = await page.evaluate(() => window.rvh.state().time);
  expect(t2 - t1).toBeCloseTo(Math.round(1000 / 60) * 0.001, 9);
  await page.keyboard.press(' ');
  await page.waitForFunction((t) => window.rvh.state().time > t + 0.02, t2);
});

test('a landed punch counts in the score and fires the hit feedback; a reset of the score clears it', async ({
  page,
}) => {
  await openApp(page, 'clock=manual&seed=7&predict=off');
  await page.evaluate(() => {
    window.rvh.settings.spontaneousAttacks = false;
  });
  const head = await page.evaluate(() => window.rvh.screenPoint(window.rvh.state().vh.head.pos));
  await page.mouse.move(head.x, head.y);
  await page.mouse.down();
  await page.mouse.up();
  await page.evaluate(() => window.rvh.step(900));
  const score = await page.evaluate(() => window.rvh.score());
  expect(score.landed).toBe(1);
  expect(score.feedback).toBeGreaterThan(0);
  await expect(page.locator('#hud')).toContainText('you landed 1');
  await page.click('#reset-score');
  expect((await page.evaluate(() => window.rvh.score())).landed).toBe(0);
});

test('on a phone the HUD and the panel do not overlap, collapsed or open', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openApp(page, 'clock=manual&seed=7');
  const apart = async (legendShown: boolean) => {
    const hud = (await page.locator('#hud').boundingBox())!;
    const panel = (await page.locator('#panel').boundingBox())!;
    expect(hud.y + hud.height, 'the HUD ends above the panel').toBeLessThanOrEqual(panel.y);
    expect(panel.y + panel.height).toBeLessThanOrEqual(844 + 1);
    // The legend sits between them while the sheet is collapsed; the open sheet takes its place.
    await expect(page.locator('#legend')).toBeVisible({ visible: legendShown });
    if (!legendShown) return;
    const legend = (await page.locator('#legend').boundingBox())!;
    expect(hud.y + hud.height, 'the legend is below the HUD').toBeLessThanOrEqual(legend.y);
    expect(legend.y + legend.height, 'and above the panel').toBeLessThanOrEqual(panel.y);
  };
  await expect(page.locator('#switch-hand')).toBeHidden();
  await apart(true);
  await page.click('#panel-toggle');
  await expect(page.locator('#switch-hand')).toBeVisible();
  await apart(false);
});

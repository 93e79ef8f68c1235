import { expect } from '@playwright/test';
import { openApp, test } from './helpers';

type Bodies = Record<'vh' | 'avatar', Record<string, number[]>>;

test('a replay of the last exchange reproduces the recorded body positions exactly, from any camera', async ({
  page,
}) => {
  await openApp(page);
  await page.evaluate(() => {
    window.rvh.settings.spontaneousAttacks = false;
    window.rvh.reset();
  });
  const head = await page.evaluate(() => window.rvh.state().vh.head.pos);
  await page.evaluate((target) => window.rvh.punch({ hand: 'right', target, duration: 0.3 }), head);
  // Live: the bodies after every 17 steps (one 1/60 s frame of Sim α at Δt0 = 1 ms, as the replay keeps them), 60
  // times, in one round trip.
  const live = new Map<string, Bodies>();
  const snapshots = await page.evaluate(async () => {
    const out: { t: number; bodies: Bodies }[] = [];
    for (let i = 0; i < 60; i++) {
      await window.rvh.step(17);
      const st = window.rvh.state();
      const pick = (h: 'vh' | 'avatar') => Object.fromEntries(Object.entries(st[h]).map(([r, b]) => [r, b.pos]));
      out.push({ t: st.time, bodies: { vh: pick('vh'), avatar: pick('avatar') } });
    }
    return out;
  });
  for (const s of snapshots) live.set(s.t.toFixed(6), s.bodies);
  expect((await page.evaluate(() => window.rvh.events())).some((e) => e.kind === 'prediction')).toBe(true);

  await page.keyboard.press('l');
  await expect(page.locator('body')).toHaveClass(/replaying/);
  await expect(page.locator('#replay-banner')).toBeVisible();
  const frames = await page.evaluate(() => window.rvh.replay.start());
  expect(frames).toBeGreaterThan(40);
  let matched = 0;
  for (const camera of ['user', 'side'] as const) {
    await page.evaluate((c) => (window.rvh.settings.camera = c), camera);
    // Every frame held and drawn in turn, in one round trip.
    const shown = await page.evaluate((n) => Array.from({ length: n }, (_, k) => window.rvh.replay.show(k)), frames);
    for (const f of shown) {
      // three.js poses meshes in float32: the drawn geoms are the recorded ones to float32 precision.
      expect(f.drawnErrorM).toBeLessThan(1e-5);
      const recorded = live.get(f.t.toFixed(6));
      if (!recorded) continue;
      expect(f.bodies).toEqual(recorded);
      matched++;
    }
  }
  expect(matched).toBeGreaterThan(2 * 40);
  const t = await page.evaluate(() => window.rvh.state().time);
  await page.keyboard.press('Escape');
  await expect(page.locator('body')).not.toHaveClass(/replaying/);
  await expect(page.locator('#replay-banner')).toBeHidden();
  await page.evaluate(() => window.rvh.step(17));
  expect(await page.evaluate(() => window.rvh.state().time)).toBeCloseTo(t + 0.017, 9);
});

test('a replay in real time plays once and returns to live', async ({ page }) => {
  await openApp(page, 'seed=7');
  await page.waitForFunction(() => window.rvh.state().time > 1);
  await page.click('#replay');
  await expect(page.locator('body')).toHaveClass(/replaying/);
  const t = await page.evaluate(() => window.rvh.state().time);
  await page.waitForTimeout(200);
  // Sim α stands still while the replay plays.
  expect(await page.evaluate(() => window.rvh.state().time)).toBe(t);
  await expect(page.locator('body')).not.toHaveClass(/replaying/, { timeout: 60_000 });
  await page.waitForFunction((t0) => window.rvh.state().time > t0 + 0.05, t);
});

test.describe('touch', () => {
  test.use({ hasTouch: true });

  test('a drag moves the hand without punching, and a tap punches at the point tapped', async ({ page }) => {
    await openApp(page, 'clock=manual&seed=7&predict=off');
    await page.evaluate(() => {
      window.rvh.settings.spontaneousAttacks = false;
    });
    const hand0 = await page.evaluate(() => window.rvh.state().avatar.right_hand.pos);
    const head = await page.evaluate(() => window.rvh.screenPoint(window.rvh.state().vh.head.pos));
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
      cdp.send('Input.dispatchTouchEvent', {
        type,
        touchPoints: type === 'touchEnd' ? [] : [{ x, y }],
      });
    // A slow drag from the head's point to 120 px lower: the hand follows; it is not a tap.
    await touch('touchStart', head.x, head.y);
    for (let k = 1; k <= 6; k++) {
      await page.evaluate(() => window.rvh.step(60));
      await touch('touchMove', head.x, head.y + 20 * k);
    }
    await page.evaluate(() => window.rvh.step(400));
    const dragged = await page.evaluate(() => window.rvh.state().avatar.right_hand.pos);
    await touch('touchEnd', head.x, head.y + 120);
    await page.evaluate(() => window.rvh.step(600));
    expect(Math.hypot(dragged[0] - hand0[0], dragged[1] - hand0[1], dragged[2] - hand0[2])).toBeGreaterThan(0.05);
    expect((await page.evaluate(() => window.rvh.score())).landed).toBe(0);

    await page.touchscreen.tap(head.x, head.y);
    await page.evaluate(() => window.rvh.step(900));
    expect((await page.evaluate(() => window.rvh.score())).landed).toBe(1);
  });
});

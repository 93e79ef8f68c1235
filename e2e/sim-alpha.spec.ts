import { expect } from '@playwright/test';
import { PRESET_IDS, PRESET_KEYS, PRESETS } from '../src/settings/presets';
import { distance, openApp, shareApp, test } from './helpers';

// Sim α alone: the VH's mind is off (predict=off), so nothing but the controllers moves the humans.
const STILL = 'clock=manual&seed=7&predict=off';

// The tests of the default query share a page.
test.describe(() => {
  const app = shareApp();

  test('loads with no console errors and draws the scene', async () => {
    const { page, errors } = app;
    const pairs = await page.evaluate(() => window.rvh.step(10));
    await expect(page.locator('#hud')).toContainText('VH: ready');
    await page.evaluate(() => {
      window.rvh.settings.hud = 'developer';
    });
    await expect(page.locator('#hud')).toContainText('VH body wait');
    expect(pairs).toEqual([]);
    const s = await page.evaluate(() => window.rvh.state());
    expect(Object.keys(s.vh)).toHaveLength(17);
    expect(Object.keys(s.avatar)).toHaveLength(17);
    await expect(page.locator('#hud')).toContainText('Sim α step');
    await expect(page.locator('#controls')).toContainText('Click: punch');
    expect(errors).toEqual([]);
  });

  test('each opponent preset applies its bundle; a bundle key set on its own shows as own settings', async () => {
    const { page, errors } = app;
    await expect(page.locator('#preset')).toHaveValue('master');
    for (const id of PRESET_IDS) {
      await page.selectOption('#preset', id);
      const s = await page.evaluate(() => ({ ...window.rvh.settings }));
      for (const k of PRESET_KEYS) expect(s[k], `${id}: ${k}`).toBe(PRESETS[id][k]);
      await expect(page.locator('#preset')).toHaveValue(id);
    }
    await page.evaluate(() => {
      window.rvh.settings.reactionDelayS = 0.05;
    });
    await expect(page.locator('#preset')).toHaveValue('custom');
    await page.selectOption('#preset', 'master');
    expect(await page.evaluate(() => window.rvh.settings.reactionDelayS)).toBe(PRESETS.master.reactionDelayS);
    expect(errors).toEqual([]);
  });

  test('settings are validated, regenerate the model and persist across a reload', async () => {
    const { page } = app;
    const refused = await page.evaluate(() => {
      try {
        window.rvh.settings.weightKg = -5;
        return 'accepted';
      } catch (e) {
        return (e as Error).message;
      }
    });
    expect(refused).toMatch(/weightKg/);
    const heights = await page.evaluate(() => {
      const before = window.rvh.state().vh.head.pos[2];
      window.rvh.settings.heightM = 1.85;
      return { before, after: window.rvh.state().vh.head.pos[2], setting: window.rvh.settings.heightM };
    });
    expect(heights.setting).toBe(1.85);
    expect(heights.after - heights.before).toBeGreaterThan(0.1);
    await page.evaluate(() => sessionStorage.setItem('keep-settings', '1'));
    await page.reload();
    await page.evaluate(() => window.rvh.ready);
    expect(await page.evaluate(() => window.rvh.settings.heightM)).toBe(1.85);
    const upper = await page.evaluate(async () => {
      window.rvh.settings.upperBody = true;
      await window.rvh.step(1000);
      return Object.keys(window.rvh.state().vh).length;
    });
    expect(upper).toBe(9);
  });
});

// And those of Sim α alone: each starts from the humans reset, Sim α time 0.
test.describe(() => {
  const app = shareApp(STILL);

  test('both humans stand in guard for 10 s of simulated time', async () => {
    const { page } = app;
    const result = await page.evaluate(async () => {
      const start = window.rvh.state();
      let worst = 0;
      for (let i = 0; i < 20; i++) {
        await window.rvh.step(500);
        const s = window.rvh.state();
        for (const h of ['vh', 'avatar'] as const)
          worst = Math.max(worst, Math.abs(s[h].head.pos[2] - start[h].head.pos[2]));
      }
      const end = window.rvh.state();
      return {
        worst,
        time: end.time,
        vhHand: end.vh.right_hand.pos[2],
        avHand: end.avatar.left_hand.pos[2],
        chest: end.vh.chest.pos[2],
      };
    });
    expect(result.time).toBeCloseTo(10, 6);
    expect(result.worst).toBeLessThan(0.05);
    // Arms up in guard: the hands stay above the chest's centre.
    expect(result.vhHand).toBeGreaterThan(result.chest);
    expect(result.avHand).toBeGreaterThan(result.chest);
  });

  test('a mouse move brings the avatar’s active hand towards the pointer', async () => {
    const { page } = app;
    const aim = await page.evaluate(() => {
      const s = window.rvh.state();
      const depth = window.rvh.settings.mouseDepthM;
      const p: [number, number, number] = [
        s.avatar.waist.pos[0] - depth,
        s.avatar.right_hand.pos[1] - 0.12,
        s.avatar.right_hand.pos[2] + 0.12,
      ];
      return { p, screen: window.rvh.screenPoint(p), before: s.avatar.right_hand.pos };
    });
    await page.mouse.move(aim.screen.x, aim.screen.y);
    const after = await page.evaluate(async () => {
      await window.rvh.step(600);
      return window.rvh.state().avatar.right_hand.pos;
    });
    const d0 = distance(aim.before, aim.p);
    const d1 = distance(after, aim.p);
    expect(d0).toBeGreaterThan(0.1);
    expect(d1).toBeLessThan(0.03);
  });

  test('rvh.punch arrives at its target within 3 cm at the set time', async () => {
    const { page } = app;
    for (const [hand, duration] of [
      ['left', 0.25],
      ['right', 0.15],
    ] as const) {
      const r = await page.evaluate(
        async ({ hand, duration }) => {
          window.rvh.reset();
          await window.rvh.step(200);
          const s = window.rvh.state();
          const h = s.avatar[`${hand}_hand`].pos;
          // Out and up past the VH's guard, clear of it: a fist that meets the VH stops there (input/punch.ts).
          const target: [number, number, number] = [h[0] - 0.1, h[1] * 2.5, h[2] + 0.1];
          const { arriveS } = window.rvh.punch({ hand, target, duration });
          await window.rvh.step(Math.round(duration * 1000));
          const at = window.rvh.state();
          return { target, arriveS, time: at.time, pos: at.avatar[`${hand}_hand`].pos, start: h };
        },
        { hand, duration },
      );
      expect(r.time).toBeCloseTo(r.arriveS, 6);
      expect(distance(r.start, r.target)).toBeGreaterThan(0.2);
      expect(distance(r.pos, r.target)).toBeLessThan(0.03);
    }
  });

  test('a click-punch from the mouse lands on the VH', async () => {
    const { page } = app;
    const head = await page.evaluate(() => {
      const s = window.rvh.state();
      return window.rvh.screenPoint(s.vh.head.pos);
    });
    await page.mouse.move(head.x, head.y);
    await page.mouse.down();
    await page.mouse.up();
    const pairs = await page.evaluate(() => window.rvh.step(400));
    const onVh = pairs.filter((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === 'right_hand');
    expect(onVh.length).toBeGreaterThan(0);
    expect(onVh[0].peakNormalForceN).toBeGreaterThan(1);
  });

  test('the projector view is life-size: the calibrated screen’s corners fall on the canvas corners', async () => {
    const { page } = app;
    const r = await page.evaluate(() => {
      window.rvh.settings = {
        camera: 'projector',
        screenWidthM: 1.6,
        screenHeightM: 1.2,
        screenBottomM: 0.6,
        screenDistanceM: 1.1,
      } as never;
      const head = window.rvh.state().avatar.head.pos;
      // The eye: 6 cm in front of and 3 cm above the avatar's head centre (docs/automation.md); it faces −x.
      const x = head[0] - 0.06 - 1.1;
      return {
        topLeft: window.rvh.screenPoint([x, -0.8, 1.8]),
        bottomRight: window.rvh.screenPoint([x, 0.8, 0.6]),
        farther: window.rvh.screenPoint([x - 2, -0.8 * ((2 + 1.1) / 1.1), 1.8]),
        w: window.innerWidth,
        h: window.innerHeight,
      };
    });
    expect(r.topLeft.x).toBeCloseTo(0, 0);
    expect(r.topLeft.y).toBeCloseTo(0, 0);
    expect(r.bottomRight.x).toBeCloseTo(r.w, 0);
    expect(r.bottomRight.y).toBeCloseTo(r.h, 0);
    // Farther away along the same line of sight: the same pixel column.
    expect(r.farther.x).toBeCloseTo(0, 0);
  });

  test('a fixed world point is drawn at the same pixel after cycling the views and returning', async () => {
    const { page } = app;
    const point = () => page.evaluate(() => window.rvh.screenPoint([0.2, 0.1, 1.4]));
    expect(await page.evaluate(() => window.rvh.settings.camera)).toBe('user');
    const before = await point();
    for (let i = 0; i < 3; i++) await page.keyboard.press('v');
    expect(await page.evaluate(() => window.rvh.settings.camera)).toBe('user');
    const after = await point();
    expect(after.x).toBeCloseTo(before.x, 1);
    expect(after.y).toBeCloseTo(before.y, 1);
  });
});

test.describe(() => {
  test.beforeEach(async ({ page }) => {
    await page.addInitScript(() => {
      if (!sessionStorage.getItem('keep-settings')) localStorage.clear();
    });
  });

  test('under the real-time clock Sim α follows the wall clock and the HUD reports it', async ({ page }) => {
    const errors = await openApp(page, 'seed=7');
    await page.evaluate(() => {
      window.rvh.settings.hud = 'developer';
    });
    await expect.poll(() => page.evaluate(() => window.rvh.state().time), { timeout: 60_000 }).toBeGreaterThan(0.3);
    await expect(page.locator('#hud')).toContainText('clock real time');
    await expect(page.locator('#hud')).toContainText('real-time factor');
    expect(errors).toEqual([]);
  });

  test('a physics engine that fails to load shows an error on the page', async ({ page }) => {
    // The engine binary itself (mujoco-<hash>.wasm in the build; not Vite's `?import&url` module that names it).
    await page.route(
      (url) => /\/mujoco(-[\w-]+)?\.wasm$/.test(url.pathname) && !url.search.includes('import'),
      (route) => route.fulfill({ status: 404, body: 'missing' }),
    );
    await page.goto('/?clock=manual');
    await expect(page.locator('#error')).toBeVisible();
    await expect(page.locator('#error')).toContainText('could not start');
    await expect(page.locator('#error')).toContainText('404');
  });
});

test('a click off the VH punches towards the point under the cursor at its distance, with no page error', async ({
  page,
}) => {
  const errors = await openApp(page, STILL);
  const at = await page.evaluate(() => {
    const s = window.rvh.state();
    const head = window.rvh.screenPoint(s.vh.head.pos);
    return { head, handX: s.avatar.right_hand.pos[0], vhX: s.vh.chest.pos[0] };
  });
  // Well to the side of the VH's head: the pick finds no VH there.
  await page.mouse.move(at.head.x + 260, at.head.y - 40);
  await page.mouse.down();
  await page.mouse.up();
  const reached = await page.evaluate(async () => {
    let nearestX = Infinity;
    for (let i = 0; i < 30; i++) {
      await window.rvh.step(10);
      nearestX = Math.min(nearestX, window.rvh.state().avatar.right_hand.pos[0]);
    }
    return nearestX;
  });
  const refused = await page.locator('#messages').textContent();
  // It punched (the fist went at least 15 cm towards the VH), or it said why not.
  expect(reached < at.handX - 0.15 || /click on the VH|VH（またはその近く）/.test(refused ?? '')).toBe(true);
  expect(reached).toBeGreaterThan(at.vhX - 0.05);
  expect(errors).toEqual([]);
});

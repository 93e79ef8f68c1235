// The humans drawn as figures: read from the page's own pixels under the manual clock.
import { expect, type Page } from '@playwright/test';
import { openApp, shareApp, test } from './helpers';

type Rgb = [number, number, number];
type Point = { x: number; y: number };

/** The screenshot's colour at each point (CSS px), decoded in the page from the PNG Playwright took of a frame drawn now. */
async function colours(page: Page, points: Point[]): Promise<Rgb[]> {
  await page.evaluate(() => window.rvh.draw());
  const png = (await page.screenshot()).toString('base64');
  // A string, not a function: the test runner's transform would name inner functions.
  return page.evaluate(`(async () => {
    const img = new Image();
    img.src = 'data:image/png;base64,${png}';
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    return ${JSON.stringify(points)}.map((p) => Array.from(g.getImageData(Math.round(p.x), Math.round(p.y), 1, 1).data.slice(0, 3)));
  })()`);
}

/** The page (manual clock, the VH quiet) set for steady drawing: no adaptive quality, no shadows. */
async function open(page: Page, settings: Record<string, unknown> = {}): Promise<void> {
  await page.evaluate((s) => {
    Object.assign(window.rvh.settings, { spontaneousAttacks: false, adaptiveQuality: false, shadows: false, ...s });
  }, settings);
  await page.evaluate(() => window.rvh.step(30));
  // Two frames drawn since the settings changed (new materials compile), so the first screenshot shows them.
  await page.evaluate(async () => {
    await window.rvh.draw();
    await window.rvh.draw();
  });
}

/** Screen points of named bodies (`vh.head`), and of the VH's neck (between its chest and head). */
async function points(page: Page, names: string[]): Promise<Record<string, Point>> {
  return page.evaluate((names) => {
    const s = window.rvh.state() as unknown as Record<string, Record<string, { pos: [number, number, number] }>>;
    const at = (n: string) => {
      const [human, role] = n.split('.');
      return s[human][role].pos;
    };
    const out: Record<string, { x: number; y: number }> = {};
    for (const n of names) out[n] = window.rvh.screenPoint(at(n));
    const [c, h] = [at('vh.chest'), at('vh.head')];
    out.neck = window.rvh.screenPoint([0, 1, 2].map((i) => c[i] + 0.57 * (h[i] - c[i])) as [number, number, number]);
    return out;
  }, names);
}

const skin = ([r, , b]: Rgb) => r > 90 && r - b > 40;
const red = ([r, g]: Rgb) => r > 60 && r > 2.2 * g;
const blue = ([r, , b]: Rgb) => b > r + 40;

// The figures under the manual clock with the VH quiet: these tests share a page (open() sets it for drawing).
test.describe(() => {
  const app = shareApp('clock=manual&seed=7&predict=off');

  test('the VH is drawn as a figure: a neck joins head and chest, and red gloves; display=physics draws the ellipsoids', async () => {
    const { page } = app;
    await open(page);
    let p = await points(page, ['vh.head']);
    let [neck, face] = await colours(page, [p.neck, p['vh.head']]);
    expect(skin(neck), `the neck is drawn (${neck.join(',')})`).toBe(true);
    expect(skin(face), `the face is drawn (${face.join(',')})`).toBe(true);

    await page.evaluate(() => {
      window.rvh.settings.camera = 'side';
    });
    p = await points(page, ['vh.right_hand', 'avatar.chest', 'avatar.head']);
    const [sideGlove, avatarShirt, avatarHead] = await colours(page, [
      p['vh.right_hand'],
      p['avatar.chest'],
      p['avatar.head'],
    ]);
    expect(red(sideGlove), `the VH's glove is red (${sideGlove.join(',')})`).toBe(true);
    expect(blue(avatarShirt), `the side view shows the whole avatar: its blue shirt (${avatarShirt.join(',')})`).toBe(
      true,
    );
    expect(
      avatarHead.some((v) => v > 60),
      'and its head',
    ).toBe(true);

    // The physics display: today's ellipsoids, with the gap between chest and head and skin-coloured hands.
    await page.evaluate(() => {
      window.rvh.settings.display = 'physics';
    });
    await page.evaluate(() => window.rvh.step(1));
    const [hand] = await colours(page, [p['vh.right_hand']]);
    expect(red(hand), `the ellipsoid hand is not a glove (${hand.join(',')})`).toBe(false);
    await page.evaluate(() => {
      window.rvh.settings.camera = 'user';
    });
    p = await points(page, ['vh.head']);
    [neck, face] = await colours(page, [p.neck, p['vh.head']]);
    expect(skin(neck), `no neck between the ellipsoids (${neck.join(',')})`).toBe(false);
    expect(Math.max(...face), `the head ellipsoid is drawn (${face.join(',')})`).toBeGreaterThan(90);
  });

  test('the user view shows the avatar’s gloves and forearms only, and a glove on the line of sight fades', async () => {
    const { page } = app;
    await open(page);
    const p = await points(page, ['vh.head', 'avatar.right_hand', 'avatar.right_forearm']);
    const [face, glove, forearm] = await colours(page, [
      p['vh.head'],
      p['avatar.right_hand'],
      p['avatar.right_forearm'],
    ]);
    expect(blue(glove), `the avatar's glove is drawn, blue (${glove.join(',')})`).toBe(true);
    expect(skin(forearm), `and its forearm (${forearm.join(',')})`).toBe(true);
    // The avatar's own head sits between the camera and the VH: drawn, it would hide the VH's face.
    expect(skin(face), `the VH's face is seen past the avatar's head (${face.join(',')})`).toBe(true);

    // A punch at the VH's face: while the glove is over the face's outline, the face still shows through it there.
    await page.evaluate(() => {
      window.rvh.punch({ hand: 'right', target: window.rvh.state().vh.head.pos, duration: 0.4 });
    });
    let crossed = 0;
    // Up to 40 times 10 steps; where the glove is over the face's outline (within 30 px of it), a look at the pixels.
    for (let i = 0; i < 40 && crossed < 2; i++) {
      // The steps to the next such point, in the page: one round trip, not two a step.
      const near = await page.evaluate(async (from) => {
        for (let k = from; k < 40; k++) {
          await window.rvh.step(10);
          const s = window.rvh.state();
          const h = s.vh.head.pos;
          const [head, glove, top] = [
            h,
            s.avatar.right_hand.pos,
            [h[0], h[1], h[2] + 0.1] as [number, number, number],
          ].map((p) => window.rvh.screenPoint(p));
          const q = { head, glove, radiusPx: Math.hypot(top.x - head.x, top.y - head.y) };
          if (Math.hypot(q.glove.x - q.head.x, q.glove.y - q.head.y) <= q.radiusPx + 30) return { i: k, q };
        }
        return { i: 40, q: undefined };
      }, i);
      i = near.i;
      if (!near.q) break;
      const q = near.q;
      const d = Math.hypot(q.glove.x - q.head.x, q.glove.y - q.head.y);
      crossed++;
      // The face's point nearest the glove, well inside its outline (the jaw is narrower than the head is tall, and
      // in shadow under the chin).
      const k = Math.min(1, (0.3 * q.radiusPx) / d);
      const at = { x: q.head.x + k * (q.glove.x - q.head.x), y: q.head.y + k * (q.glove.y - q.head.y) };
      const [seen] = await colours(page, [at]);
      expect(blue(seen), `the glove over the face is faded (${seen.join(',')})`).toBe(false);
      expect(seen[0] - seen[2], `the face shows through (${seen.join(',')})`).toBeGreaterThan(20);
    }
    expect(crossed, 'the glove crossed the line of sight').toBeGreaterThan(0);
  });
});

test('a legend says which figure is which, and presentation mode hides it', async ({ page }) => {
  await openApp(page, 'clock=manual&seed=7');
  const legend = page.locator('#legend');
  await expect(legend).toBeVisible();
  await expect(legend).toContainText(/VH|バーチャルヒューマン/);
  await expect(legend).toContainText(/avatar|アバター/);
  await page.keyboard.press('p');
  await expect(legend).toBeHidden();
  await page.keyboard.press('Escape');
  await expect(legend).toBeVisible();
});

// Mouse click-punches through the page, as a person throws them: the default settings and the default user view,
// a real mouse (Playwright's) moved onto a point of the VH's head or chest and clicked, under the manual clock.
// Both hands, a grid of points on each region, with and without reaction. Figures are printed, never asserted.
import type { RvhApi } from '../src/app/automation';
import { withChromium } from './chromium';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

/** Offsets of the clicked points from the region's centre (VH frame: y left, z up), m. */
const GRID: readonly [number, number][] = [
  [0, 0],
  [0.04, 0],
  [-0.04, 0],
  [0, 0.04],
  [0, -0.04],
];

export interface MouseFigure {
  reactive: boolean;
  clicks: number;
  landed: number;
}

export async function mouseClickPunches(): Promise<MouseFigure[]> {
  return withChromium(5192, async (browser, url) => {
    const out: MouseFigure[] = [];
    for (const reactive of [true, false]) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
      await page.goto(`${url}?clock=manual&seed=11${reactive ? '' : '&predict=off'}`);
      await page.evaluate(() => window.rvh.ready);
      const figure: MouseFigure = { reactive, clicks: 0, landed: 0 };
      for (const hand of ['right', 'left'] as const) {
        for (const region of ['head', 'chest'] as const) {
          for (const [dy, dz] of GRID) {
            const point = await page.evaluate(
              async ({ hand, region, dy, dz }) => {
                const rvh = window.rvh;
                rvh.settings.spontaneousAttacks = false;
                rvh.settings.activeHand = hand;
                rvh.reset();
                await rvh.step(300);
                const c = rvh.state().vh[region].pos;
                return rvh.screenPoint([c[0], c[1] + dy, c[2] + dz]);
              },
              { hand, region, dy, dz },
            );
            await page.mouse.move(point.x, point.y);
            await page.evaluate(() => window.rvh.step(20));
            await page.mouse.down();
            await page.mouse.up();
            const landed = await page.evaluate(async (hand) => {
              const pairs = await window.rvh.step(800);
              return pairs.some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === `${hand}_hand`);
            }, hand);
            figure.clicks++;
            if (landed) figure.landed++;
          }
        }
      }
      out.push(figure);
      await page.close();
    }
    return out;
  });
}

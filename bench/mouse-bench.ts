// Mouse click-punches through the page, as a person throws them: the default settings and the default user view,
// a real mouse (Playwright's) moved onto a point of the VH's head or chest and clicked. Both hands, a grid of
// points on each region, with and without reaction, under the manual clock and live at real time (with the page
// drawing as it does for a user). Figures are printed, never asserted.
import type { Page } from '@playwright/test';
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
/** Simulated time from the mouse move to the click (the hand is still on its way), then to the verdict, s. */
const MOVE_TO_CLICK_S = 0.02;
const CLICK_TO_VERDICT_S = 0.8;
/** Settling after a reset, s. */
const SETTLE_S = 0.3;

export type MouseClock = 'manual' | 'live';

export interface MouseFigure {
  clock: MouseClock;
  reactive: boolean;
  clicks: number;
  landed: number;
  /** Landed clicks by region. */
  landedOn: { head: number; chest: number };
}

/** Let `seconds` of Sim α time pass: rvh.step under the manual clock, else wait for the real-time loop. */
async function pass(page: Page, clock: MouseClock, seconds: number): Promise<void> {
  if (clock === 'manual') {
    await page.evaluate((n) => window.rvh.step(n).then(() => undefined), Math.round(seconds / 0.001));
    return;
  }
  await page.evaluate(async (s) => {
    const until = window.rvh.state().time + s;
    while (window.rvh.state().time < until) await new Promise((r) => setTimeout(r, 5));
  }, seconds);
}

export async function mouseClickPunches(clocks: readonly MouseClock[] = ['manual', 'live']): Promise<MouseFigure[]> {
  return withChromium(5192, async (browser, url) => {
    const out: MouseFigure[] = [];
    for (const clock of clocks) {
      for (const reactive of [true, false]) {
        const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
        const query = [`seed=11`, clock === 'manual' ? 'clock=manual' : '', reactive ? '' : 'predict=off'];
        await page.goto(`${url}?${query.filter(Boolean).join('&')}`);
        await page.evaluate(() => window.rvh.ready);
        const figure: MouseFigure = { clock, reactive, clicks: 0, landed: 0, landedOn: { head: 0, chest: 0 } };
        for (const hand of ['right', 'left'] as const) {
          for (const region of ['head', 'chest'] as const) {
            for (const [dy, dz] of GRID) {
              await page.evaluate((hand) => {
                window.rvh.settings.spontaneousAttacks = false;
                window.rvh.settings.activeHand = hand;
                window.rvh.reset();
              }, hand);
              await pass(page, clock, SETTLE_S);
              const point = await page.evaluate(
                ({ region, dy, dz }) => {
                  const c = window.rvh.state().vh[region].pos;
                  return window.rvh.screenPoint([c[0], c[1] + dy, c[2] + dz]);
                },
                { region, dy, dz },
              );
              await page.mouse.move(point.x, point.y);
              await pass(page, clock, MOVE_TO_CLICK_S);
              await page.mouse.down();
              await page.mouse.up();
              await pass(page, clock, CLICK_TO_VERDICT_S);
              const landed = await page.evaluate(
                (hand) =>
                  window.rvh
                    .touched()
                    .some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === `${hand}_hand`),
                hand,
              );
              figure.clicks++;
              if (landed) {
                figure.landed++;
                figure.landedOn[region]++;
              }
            }
          }
        }
        out.push(figure);
        await page.close();
      }
    }
    return out;
  });
}

// The VH answers the punches people really throw (default settings, manual clock, seeded): slow punches, hooks,
// uppercuts, feints, punches that change target, and a real mouse click-punch.
import { expect, type Page } from '@playwright/test';
import type { RvhPunch } from '../src/app/automation';
import { PUNCH_STOP_CONTACT_N } from '../src/input/punch';
import type { MindEvent } from '../src/mind/events';
import { shareApp, test } from './helpers';

interface Outcome {
  landed: { vh: string; peakNormalForceN: number }[];
  /** The fist's peak contact force on the VH's arms (a block), N. */
  blockedPeakN: number;
  events: MindEvent[];
  stopS: number;
}

type Region = 'head' | 'chest';

/**
 * Settle, throw one punch at a region point (5 cm in front of its centre, to one side), step it out. With
 * `retargetTo` the punch switches half-way to a point of that region.
 */
async function throwAt(
  page: Page,
  region: Region,
  punch: Omit<RvhPunch, 'target' | 'retarget'>,
  retargetTo?: Region,
): Promise<Outcome> {
  return page.evaluate(
    async ({ region, punch, retargetTo }) => {
      const rvh = window.rvh;
      rvh.reset();
      await rvh.step(300);
      const point = (r: Region, dy: number): [number, number, number] => {
        const c = rvh.state().vh[r].pos;
        return [c[0] + 0.05, c[1] + dy, c[2] + (r === 'head' ? 0 : -0.03)];
      };
      const target = point(region, -0.04);
      const retarget = retargetTo ? { atShare: 0.5, target: point(retargetTo, 0.06) } : undefined;
      const { arriveS } = rvh.punch({ ...punch, target, retarget });
      const pairs = await rvh.step(1400);
      const fist = `${punch.hand}_hand`;
      const mine = pairs.filter((p) => p.avatar === fist);
      return {
        landed: mine.filter((p) => p.vh === 'head' || p.vh === 'chest'),
        blockedPeakN: Math.max(
          0,
          ...mine.filter((p) => p.vh !== 'head' && p.vh !== 'chest').map((p) => p.peakNormalForceN),
        ),
        events: rvh.events(),
        stopS: arriveS,
      };
    },
    { region, punch, retargetTo },
  );
}

const reactions = (o: Outcome) => o.events.filter((e) => e.kind === 'reaction');

// Every test resets the humans before it throws (throwAt), so they share one page.
const app = shareApp('clock=manual&seed=11');

test.describe('with the default settings', () => {
  test.beforeEach(async () => {
    await app.page.evaluate(() => {
      window.rvh.settings.spontaneousAttacks = false;
    });
  });

  test('a slow (1 m/s) straight punch is answered and does not land', async () => {
    const { page } = app;
    const o = await throwAt(page, 'head', { hand: 'right', peakSpeedMps: 1 });
    expect(reactions(o).length).toBeGreaterThan(0);
    expect(o.landed).toEqual([]);
  });

  for (const shape of ['hook', 'uppercut'] as const) {
    test(`a ${shape} is answered and does not land`, async () => {
      const { page } = app;
      const o = await throwAt(page, 'head', { hand: 'right', shape, peakSpeedMps: 4 });
      expect(reactions(o).length).toBeGreaterThan(0);
      expect(o.landed).toEqual([]);
    });
  }

  test('a feint that stops short has its reaction called off', async () => {
    const { page } = app;
    const o = await throwAt(page, 'head', { hand: 'right', feintShare: 0.6, peakSpeedMps: 4 });
    expect(reactions(o).length).toBeGreaterThan(0);
    const over = o.events.find((e) => e.kind === 'revised' && e.why === 'threat over');
    expect(over, 'the reaction was revised').toBeDefined();
    expect(over!.t).toBeLessThan(o.stopS + 0.1);
    expect(o.landed).toEqual([]);
  });

  test('a punch that changes target half-way gets its new region guarded, or meets the guard on its way', async () => {
    const { page } = app;
    const o = await throwAt(page, 'head', { hand: 'right', peakSpeedMps: 2 }, 'chest');
    const answered = reactions(o).map((e) => (e.kind === 'reaction' ? e.region : ''));
    expect(answered).toContain('head');
    // The head's parrying hand may stand in the new line: the fist stops on it (input/punch.ts) before the chest.
    if (!answered.includes('chest')) expect(o.blockedPeakN).toBeGreaterThanOrEqual(PUNCH_STOP_CONTACT_N);
    expect(o.landed).toEqual([]);
  });

  test('a straight punch at the head is parried, one at the chest met by a step back', async () => {
    const { page } = app;
    const head = await throwAt(page, 'head', { hand: 'right', peakSpeedMps: 2 });
    expect(reactions(head).map((e) => e.kind === 'reaction' && e.reaction)).toContain('parry');
    expect(head.landed).toEqual([]);
    const chest = await throwAt(page, 'chest', { hand: 'right', peakSpeedMps: 4 });
    expect(reactions(chest).map((e) => e.kind === 'reaction' && e.reaction)).toContain('step back');
    expect(chest.landed).toEqual([]);
  });

  test('a blocked punch’s peak force stays below a landed one’s', async () => {
    const { page } = app;
    const blocked = await throwAt(page, 'chest', { hand: 'right', peakSpeedMps: 4 });
    expect(blocked.landed).toEqual([]);
    expect(blocked.blockedPeakN).toBeGreaterThan(0);
    await page.evaluate(() => {
      window.rvh.settings.predictionEnabled = false;
    });
    const landed = await throwAt(page, 'chest', { hand: 'right', peakSpeedMps: 4 });
    expect(landed.landed.length).toBeGreaterThan(0);
    expect(blocked.blockedPeakN).toBeLessThan(landed.landed[0].peakNormalForceN);
  });
});

test('real mouse click-punches at the VH’s head, then its chest, are answered and do not land', async () => {
  const { page } = app;
  await page.evaluate(() => {
    window.rvh.settings.spontaneousAttacks = false;
  });
  // The mouse goes from the head to the chest, as a person's would: the second click comes while the hand is
  // still on its way down (the case where the chest was hit before the step back).
  for (const region of ['head', 'chest'] as const) {
    const point = await page.evaluate(async (region) => {
      window.rvh.reset();
      await window.rvh.step(300);
      return window.rvh.screenPoint(window.rvh.state().vh[region].pos);
    }, region);
    await page.mouse.move(point.x, point.y);
    await page.evaluate(() => window.rvh.step(20));
    await page.mouse.down();
    await page.mouse.up();
    const out = await page.evaluate(async () => {
      const pairs = await window.rvh.step(800);
      return { pairs, events: window.rvh.events() };
    });
    const answered = out.events.filter((e) => e.kind === 'reaction').map((e) => e.region);
    expect(answered, `the ${region} click was answered`).toContain(region);
    const onVh = out.pairs.filter((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === 'right_hand');
    expect(onVh, `the ${region} click`).toEqual([]);
  }
});

import { expect, type Page } from '@playwright/test';
import { simBetaWorkers, WORKER_FAULT } from './chaos';
import { messagesGone, openApp, shareApp, test } from './helpers';

/** The 8 attacks of the paper's section 4.3: left/right head, left/right chest, each with either hand. */
const ATTACKS = (['head', 'chest'] as const).flatMap((region) =>
  (['left', 'right'] as const).flatMap((side) => (['left', 'right'] as const).map((hand) => ({ region, side, hand }))),
);

interface AttackOutcome {
  arriveS: number;
  landed: { vh: string; avatar: string; firstContactS: number }[];
  /** Every VH body the fist touched. */
  touched: string[];
  firstHigh?: {
    t: number;
    predictedTimeS: number;
    vh: string;
    avatar: string;
    to: { body: string; left: string; right: string };
  };
  reacted: boolean;
}

async function attack(page: Page, a: (typeof ATTACKS)[number]): Promise<AttackOutcome> {
  return page.evaluate(async ({ region, side, hand }) => {
    const rvh = window.rvh;
    rvh.reset();
    await rvh.step(300);
    const s = rvh.state();
    const c = s.vh[region].pos;
    // The VH's left is +y. The point lies inside the region, so an unanswered punch lands.
    const dy = (side === 'left' ? 1 : -1) * (region === 'head' ? 0.04 : 0.06);
    const target: [number, number, number] = [c[0] + 0.05, c[1] + dy, c[2] + (region === 'head' ? 0 : -0.03)];
    const { arriveS } = rvh.punch({ hand, target, duration: 0.3 });
    const pairs = await rvh.step(600);
    const fist = `${hand}_hand`;
    const landed = pairs.filter((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === fist);
    const decisions = rvh.events().filter((e) => e.kind === 'decision');
    const high = decisions.find((e) => e.kind === 'decision' && e.pattern === 1);
    const reacted = decisions.some(
      (e) => e.kind === 'decision' && (e.to.body === 'dodge' || e.to.left === 'guard' || e.to.right === 'guard'),
    );
    return {
      arriveS,
      landed,
      touched: pairs.filter((p) => p.avatar === fist).map((p) => p.vh),
      firstHigh:
        high && high.kind === 'decision'
          ? { t: high.t, predictedTimeS: high.predictedTimeS, vh: high.vh, avatar: high.avatar, to: high.to }
          : undefined,
      reacted,
    };
  }, a);
}

/** Reset, then a left straight at the head under the manual clock: the mind's event kinds. */
const punchHead = (page: Page) =>
  page.evaluate(async () => {
    window.rvh.reset();
    await window.rvh.step(300);
    const h = window.rvh.state().vh.head.pos;
    window.rvh.punch({ hand: 'left', target: [h[0] + 0.05, h[1] + 0.04, h[2]], duration: 0.3 });
    await window.rvh.step(600);
    return window.rvh.events().map((e) => e.kind);
  });

// The manual-clock tests of seed 11 share a page: each resets the humans before it punches.
test.describe(() => {
  const app = shareApp('clock=manual&seed=11');

  test.describe('in paper mode the VH reacts to the 8 attacks of section 4.3', () => {
    test.beforeEach(async () => {
      await app.page.evaluate(() => {
        // The paper's model (PAPER_MODE, src/mind/params.ts): the speed trigger, the degree-1 fit, one rollout.
        Object.assign(window.rvh.settings, {
          spontaneousAttacks: false,
          triggerMode: 'speed',
          extrapolation: 'polynomial',
          ensembleSize: 1,
          repredictIntervalS: 0.04,
          braceOnBlock: false,
        });
      });
    });
    test('each is predicted ① and answered, or stopped by the guard in its way; none lands', async () => {
      const { page } = app;
      let answered = 0;
      for (const a of ATTACKS) {
        const out = await attack(page, a);
        const what = `${a.side} ${a.region} with the ${a.hand} hand`;
        expect(out.landed, what).toEqual([]);
        if (!out.firstHigh) {
          // A cross to the chest meets the guarding hand before the speed trigger fires, and stops there.
          expect(out.touched.length, `${what}: not predicted, so stopped by the guard`).toBeGreaterThan(0);
          expect(
            out.touched.every((vh) => /forearm|hand|upper_arm/.test(vh)),
            `${what}: ${out.touched.join(', ')}`,
          ).toBe(true);
          continue;
        }
        expect(out.firstHigh.avatar, what).toBe(`${a.hand}_hand`);
        expect(['head', 'chest'], what).toContain(out.firstHigh.vh);
        expect(out.firstHigh.t, what).toBeLessThan(out.arriveS);
        expect(out.reacted, what).toBe(true);
        answered++;
      }
      expect(answered).toBeGreaterThanOrEqual(6);
    });
  });

  test('the HUD shows the mind and rvh.state() carries it', async () => {
    const { page } = app;
    const s = await page.evaluate(async () => {
      // The developer HUD names the states and the decision contact as rvh.state() does.
      window.rvh.settings.hud = 'developer';
      window.rvh.settings.spontaneousAttacks = false;
      window.rvh.reset();
      await window.rvh.step(300);
      const st = window.rvh.state();
      window.rvh.punch({
        hand: 'right',
        target: [st.vh.head.pos[0] + 0.05, st.vh.head.pos[1], st.vh.head.pos[2]],
        duration: 0.3,
      });
      // Step until the first ① decision is in (the mind re-predicts every 10 ms, so later ones follow).
      for (let i = 0; i < 60 && window.rvh.state().mind?.decision?.glyph !== '①'; i++) await window.rvh.step(5);
      return window.rvh.state().mind;
    });
    expect(s?.state.body).toBe('dodge');
    expect(s?.decision?.glyph).toBe('①');
    expect(s?.lastLookAheadS).toBeGreaterThan(0);
    await expect(page.locator('#hud')).toContainText('VH body dodge');
    await expect(page.locator('#hud')).toContainText('decision ①');
  });

  // Between the two silent workers the invalid result's test runs, so the first's message has mostly expired.
  for (const [fault, message] of [
    ['close', 'silent'],
    ['nan', 'invalid result'],
    ['hang', 'silent'],
  ] as const) {
    test(`a Sim β worker that fails (${fault}) is found, replaced at once, and the next prediction works`, async () => {
      const { page } = app;
      // A message is logged once while it is shown: a test before's like it must have gone before this one counts.
      await messagesGone(page, message);
      // Each message shown is also logged once: the console keeps it after the message expires.
      const shown: string[] = [];
      page.on('console', (m) => shown.push(m.text()));
      await page.evaluate(() => {
        window.rvh.settings.spontaneousAttacks = false;
      });
      const workers = await simBetaWorkers(page);
      expect(workers).toHaveLength(1);
      await workers[0].evaluate(WORKER_FAULT[`worker ${fault}`]);
      const first = await punchHead(page);
      expect(first).toContain('error');
      expect(shown.filter((t) => t.startsWith('[rvh]') && t.includes(message))).toHaveLength(1);
      const second = await punchHead(page);
      expect(second).toContain('decision');
      expect(second).not.toContain('error');
    });
  }
});

// And those of seed 11 with predict=off.
test.describe(() => {
  const app = shareApp('clock=manual&seed=11&predict=off');

  test('with predict=off the VH makes no move: the 8 punches land, or meet its still guard', async () => {
    const { page } = app;
    await expect(page.locator('#hud')).toContainText('no reaction');
    let landed = 0;
    for (const a of ATTACKS) {
      const out = await attack(page, a);
      const what = `${a.side} ${a.region} with the ${a.hand} hand`;
      expect(out.firstHigh, what).toBeUndefined();
      expect(out.reacted, what).toBe(false);
      expect(out.touched.length, `${what} touched the VH`).toBeGreaterThan(0);
      // A fist that meets the guard stops there (input/punch.ts); one that gets past it lands on its region.
      if (out.landed.length) {
        expect(out.landed[0].vh, what).toBe(a.region);
        landed++;
      } else
        expect(
          out.touched.every((vh) => /forearm|hand|upper_arm/.test(vh)),
          `${what}: ${out.touched.join(', ')}`,
        ).toBe(true);
    }
    expect(landed).toBeGreaterThanOrEqual(4);
  });

  test('the Sim β worker reproduces Sim α’s own trajectory under the same controls', async () => {
    const { page } = app;
    const r = await page.evaluate(async () => {
      window.rvh.settings.simBetaTimestepS = 0.001;
      await window.rvh.step(200);
      const h = window.rvh.state().vh.head.pos;
      // Short of the VH, so no contact ends the prediction early; the punch makes the check non-trivial.
      window.rvh.punch({ hand: 'left', target: [h[0] + 0.25, h[1] + 0.1, h[2] - 0.05], duration: 0.3 });
      const before = window.rvh.state().avatar.left_hand.pos;
      const check = await window.rvh.compareSimBeta(400);
      const after = window.rvh.state().avatar.left_hand.pos;
      return { ...check, moved: Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]) };
    });
    expect(r.betaTimestepS).toBe(0.001);
    expect(r.steps).toBe(400);
    expect(r.moved).toBeGreaterThan(0.1);
    expect(r.maxDifferenceM).toBeLessThan(1e-9);
  });
});

test('the VH attacks on its own, with one arm at a time, and the score counts each attack once', async ({ page }) => {
  await openApp(page, 'clock=manual&seed=3');
  const out = await page.evaluate(async () => {
    let bothAttacking = false;
    let fistOnYouSteps = 0;
    for (let i = 0; i < 600; i++) {
      const pairs = await window.rvh.step(10);
      if (pairs.some((p) => p.vh.endsWith('_hand') && (p.avatar === 'head' || p.avatar === 'chest'))) fistOnYouSteps++;
      const m = window.rvh.state().mind!;
      if (m.state.left === 'attack' && m.state.right === 'attack') bothAttacking = true;
    }
    return {
      attacks: window.rvh.events().filter((e) => e.kind === 'attack').length,
      bothAttacking,
      fistOnYouSteps,
      score: window.rvh.score(),
    };
  });
  expect(out.attacks).toBeGreaterThan(0);
  expect(out.bothAttacking).toBe(false);
  expect(out.score.vhAttacks).toBe(out.attacks);
  // The passive avatar is hit; a fist resting on it for many steps is one landing per attack.
  expect(out.fistOnYouSteps).toBeGreaterThan(out.score.landedOnYou);
  expect(out.score.landedOnYou).toBeGreaterThan(0);
  expect(out.score.landedOnYou).toBeLessThanOrEqual(out.score.vhAttacks);
});

test('a decision delayed 150 ms by the modelled clock does not throw the VH', async ({ page }) => {
  await openApp(page, 'clock=manual&seed=5');
  const out = await page.evaluate(async () => {
    const rvh = window.rvh;
    // 2 ms a Sim β step: a rollout of 75 steps (0.3 s at Δt1 = 4 ms) is due 152 ms after its request.
    rvh.settings.spontaneousAttacks = false;
    rvh.settings.modelledStepCostUs = 2000;
    const runs = [];
    for (const [hand, region] of [
      ['left', 'head'],
      ['right', 'chest'],
      ['right', 'head'],
      ['left', 'chest'],
    ] as const) {
      rvh.reset();
      await rvh.step(300);
      const c = rvh.state().vh[region].pos;
      rvh.punch({ hand, target: [c[0] + 0.05, c[1], c[2]], duration: 0.6 });
      let lowestWaistM = Infinity;
      for (let i = 0; i < 20; i++) {
        await rvh.step(100);
        lowestWaistM = Math.min(lowestWaistM, rvh.state().vh.waist.pos[2]);
      }
      const events = rvh.events();
      const first = events.find((e) => e.kind === 'result');
      runs.push({
        lowestWaistM,
        tookMs: first?.kind === 'result' ? first.tookMs : 0,
        reacted: events.some((e) => e.kind === 'decision'),
        falls: rvh.clock().falls,
      });
    }
    return runs;
  });
  // Decisions 150 ms late were answered (the VH reacted), and none threw it.
  const answered = out.filter((r) => r.reacted);
  expect(answered.length).toBeGreaterThanOrEqual(2);
  for (const r of answered) expect(r.tookMs).toBeGreaterThanOrEqual(150);
  for (const r of out) {
    // Standing: the waist stays near its 0.88 m (a fallen VH lies at 0.2–0.4 m).
    expect(r.lowestWaistM).toBeGreaterThan(0.7);
  }
  expect(out.at(-1)?.falls).toBe(0);
});

test('in real time a silent Sim β worker is replaced and the VH answers again', async ({ page }) => {
  await openApp(page, 'seed=11');
  await page.evaluate(() => {
    window.rvh.settings.spontaneousAttacks = false;
  });
  const workers = await simBetaWorkers(page);
  expect(workers).toHaveLength(1);
  await workers[0].evaluate(WORKER_FAULT['worker hang']);
  const punch = () =>
    page.evaluate(() => {
      const h = window.rvh.state().vh.head.pos;
      window.rvh.punch({ hand: 'left', target: [h[0] + 0.05, h[1] + 0.04, h[2]], duration: 0.3 });
    });
  // Each message shown is also logged once: the console keeps it after the message expires.
  const shown: string[] = [];
  page.on('console', (m) => shown.push(m.text()));
  await punch();
  await expect.poll(() => shown.some((t) => t.startsWith('[rvh]') && t.includes('silent'))).toBe(true);
  await page.waitForFunction(() => window.rvh.events().some((e) => e.kind === 'error'));
  const results = () => page.evaluate(() => window.rvh.events().filter((e) => e.kind === 'result').length);
  const before = await results();
  await page.waitForTimeout(1500);
  await punch();
  await expect.poll(results, { timeout: 30_000 }).toBeGreaterThan(before);
});

// The live bench (issue 23): what a visitor does, at real time with the default settings. A real mouse
// (Playwright's) moves onto a point of the VH's head or chest, arrives 150 ms before the click, and clicks, one
// click every ~3 s, for a set time; once on an idle machine and once with a CPU hog (a second process spinning one
// core, as on a weak laptop). Figures are printed, never asserted.
import { spawn, type ChildProcess } from 'node:child_process';
import type { Page } from '@playwright/test';
import type { RvhApi, RvhClock } from '../src/app/automation';
import type { Score } from '../src/game/score';
import { seededRandom } from '../src/math/random';
import { quantile } from '../src/math/rolling-stats';
import { withChromium } from './chromium';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

/** Between clicks, and from the pointer's arrival to the click, ms. */
export const CLICK_EVERY_MS = 3000;
const ARRIVE_BEFORE_MS = 150;
/** Clicked points scatter this far around the region's centre (VH frame: y left, z up), m. */
export const SCATTER_M = 0.04;

export interface VisitorFigures {
  hog: boolean;
  wallS: number;
  clicks: number;
  score: Score;
  clock: RvhClock;
  /** Sim α seconds per wall second over the run. */
  realTimeFactor: number;
  /** Wall time held per click, ms. */
  heldPerClickMs: number;
  latencyMs: { p50: number; p95: number; max: number; n: number };
  budget: { results: number; late: number; stale: number; stepUs: number } | undefined;
  pageErrors: string[];
  /** Messages a visitor saw (the on-page notices), by text. */
  notices: Record<string, number>;
  /** Each click's story, from the mind's events in the 3 s after it (what a landed click lacked). */
  clickStories: ClickStory[];
}

/** What the mind did about one click, and whether it landed. */
export interface ClickStory {
  /** Wall seconds into the run. */
  atS: number;
  landed: boolean;
  /** Predictions asked for, results late, and the first reaction's Sim α time after the first prediction, ms. */
  predictions: number;
  late: number;
  reactionAfterMs: number | undefined;
  /** The VH's chest from where it stood at the start, m. */
  offSpotM: number;
  /** The decision contacts' patterns (① … ⑤), in order, and the results that found no contact. */
  decisions: number[];
  emptyResults: number;
  /** Results that found a contact (a later one may still have been dropped as stale). */
  contactResults: number;
}

/** A process spinning one core until killed. */
const cpuHog = (): ChildProcess => spawn(process.execPath, ['-e', 'for(;;){}'], { stdio: 'ignore' });

async function clickAt(page: Page, region: 'head' | 'chest', dy: number, dz: number): Promise<void> {
  const point = await page.evaluate(
    ({ region, dy, dz }) => {
      const c = window.rvh.state().vh[region].pos;
      return window.rvh.screenPoint([c[0], c[1] + dy, c[2] + dz]);
    },
    { region, dy, dz },
  );
  await page.mouse.move(point.x, point.y, { steps: 4 });
  await page.waitForTimeout(ARRIVE_BEFORE_MS);
  await page.mouse.down();
  await page.mouse.up();
}

/** The mind's events since a click (Sim α time `at.t`), the score's landings since, and the VH's distance from its spot. */
async function clickStory(
  page: Page,
  at: { t: number; landed: number },
  spot: readonly number[],
): Promise<Omit<ClickStory, 'atS'>> {
  const now = await page.evaluate(
    (t0) => ({
      events: window.rvh.events().filter((e) => e.t >= t0),
      landed: window.rvh.score().landed,
      chest: window.rvh.state().vh.chest.pos,
    }),
    at.t,
  );
  const predictions = now.events.filter((e) => e.kind === 'prediction');
  const reaction = now.events.find((e) => e.kind === 'reaction');
  return {
    landed: now.landed > at.landed,
    predictions: predictions.length,
    late: now.events.filter((e) => e.kind === 'result' && e.late).length,
    reactionAfterMs: reaction && predictions.length ? (reaction.t - predictions[0].t) * 1000 : undefined,
    offSpotM: Math.hypot(now.chest[0] - spot[0], now.chest[1] - spot[1]),
    decisions: now.events.flatMap((e) => (e.kind === 'decision' ? [e.pattern] : [])),
    emptyResults: now.events.filter((e) => e.kind === 'result' && e.contacts === 0).length,
    contactResults: now.events.filter((e) => e.kind === 'result' && e.contacts > 0).length,
  };
}

/** Landed clicks by what the mind did, and the landing share in each quarter of the run. */
function storySummary(stories: readonly ClickStory[]): string[] {
  const landed = stories.filter((c) => c.landed);
  const unpredicted = landed.filter((c) => c.predictions === 0).length;
  const unanswered = landed.filter((c) => c.predictions > 0 && c.reactionAfterMs === undefined).length;
  const answered = landed.filter((c) => c.reactionAfterMs !== undefined);
  const quarters = [0, 1, 2, 3].map((q) => {
    const part = stories.filter((_, i) => Math.floor((4 * i) / stories.length) === q);
    return `${part.filter((c) => c.landed).length}/${part.length}`;
  });
  const unansweredStories = landed.filter((c) => c.predictions > 0 && c.reactionAfterMs === undefined);
  const patterns: Record<string, number> = {};
  for (const c of unansweredStories) {
    const key = c.decisions.length
      ? [...new Set(c.decisions)].join('+')
      : c.contactResults
        ? 'contacts found, none decided (stale)'
        : c.emptyResults
          ? 'no contact found'
          : 'no result';
    patterns[key] = (patterns[key] ?? 0) + 1;
  }
  const off = (xs: readonly ClickStory[]) =>
    quantile(
      xs.map((c) => c.offSpotM),
      0.5,
    ).toFixed(2);
  return [
    `  landed clicks: ${unpredicted} never predicted, ${unanswered} predicted but not answered, ${answered.length} answered (first reaction ${quantile(
      answered.map((c) => c.reactionAfterMs!),
      0.5,
    ).toFixed(0)} ms median after the first prediction)`,
    `  the unanswered landed clicks by their decisions' patterns: ${JSON.stringify(patterns)}`,
    `  landed by quarter of the run: ${quarters.join(', ')}; VH off its spot (median) ${off(landed)} m when landed, ${off(stories.filter((c) => !c.landed))} m when not`,
  ];
}

export async function benchVisitor(seconds: number, hog: boolean): Promise<VisitorFigures> {
  const hogProcess = hog ? cpuHog() : undefined;
  try {
    return await withChromium(5193, async (browser, url) => {
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
      const pageErrors: string[] = [];
      const notices: Record<string, number> = {};
      page.on('pageerror', (e) => pageErrors.push(String(e)));
      page.on('console', (m) => {
        if (m.type() === 'error') pageErrors.push(m.text());
      });
      await page.goto(url);
      await page.evaluate(() => window.rvh.ready);
      await page.exposeFunction('rvhNotice', (text: string) => (notices[text] = (notices[text] ?? 0) + 1));
      await page.evaluate(() => {
        const box = document.getElementById('messages');
        if (!box) return;
        new MutationObserver((records) => {
          for (const r of records)
            for (const n of r.addedNodes)
              (window as unknown as { rvhNotice(t: string): void }).rvhNotice(n.textContent ?? '');
        }).observe(box, { childList: true });
      });
      await page.waitForTimeout(2000);
      const random = seededRandom(23);
      const before = await page.evaluate(() => ({ score: window.rvh.score(), clock: window.rvh.clock() }));
      const spot = await page.evaluate(() => window.rvh.state().vh.chest.pos);
      const startMs = Date.now();
      let clicks = 0;
      const clickStories: ClickStory[] = [];
      while (Date.now() - startMs < seconds * 1000) {
        const clickStartMs = Date.now();
        const region = clicks % 2 ? 'chest' : 'head';
        const at = await page.evaluate(() => ({ t: window.rvh.state().time, landed: window.rvh.score().landed }));
        await clickAt(page, region, (2 * random() - 1) * SCATTER_M, (2 * random() - 1) * SCATTER_M);
        clicks++;
        await page.waitForTimeout(Math.max(0, CLICK_EVERY_MS - (Date.now() - clickStartMs)));
        clickStories.push({ atS: (clickStartMs - startMs) / 1000, ...(await clickStory(page, at, spot)) });
      }
      await page.waitForTimeout(1000);
      const wallS = (Date.now() - startMs) / 1000;
      const after = await page.evaluate(() => ({
        score: window.rvh.score(),
        clock: window.rvh.clock(),
        budget: window.rvh.state().mind?.budget,
      }));
      await page.close();
      const score = Object.fromEntries(
        Object.entries(after.score).map(([k, v]) => [k, v - before.score[k as keyof Score]]),
      ) as unknown as Score;
      const lat = after.clock.decisionLatenciesMs.slice(before.clock.decisionLatenciesMs.length);
      return {
        hog,
        wallS,
        clicks,
        score,
        clock: after.clock,
        realTimeFactor: (after.clock.ranS - before.clock.ranS) / wallS,
        heldPerClickMs: ((after.clock.heldS - before.clock.heldS) * 1000) / Math.max(1, clicks),
        latencyMs: { p50: quantile(lat, 0.5), p95: quantile(lat, 0.95), max: Math.max(...lat), n: lat.length },
        budget: after.budget && {
          results: after.budget.results,
          late: after.budget.late,
          stale: after.budget.stale,
          stepUs: after.budget.stepUs,
        },
        pageErrors,
        notices,
        clickStories,
      };
    });
  } finally {
    hogProcess?.kill();
  }
}

export function formatVisitor(f: VisitorFigures): string {
  const s = f.score;
  const pct = (n: number) => `${((100 * n) / Math.max(1, f.clicks)).toFixed(0)} %`;
  return [
    `${f.hog ? 'with a CPU hog' : 'idle'}: ${f.wallS.toFixed(0)} s, ${f.clicks} clicks`,
    `  clicks landed ${s.landed} (${pct(s.landed)}), blocked ${s.blocked}, dodged ${s.dodged}`,
    `  VH attacks ${s.vhAttacks}, landed on you ${s.landedOnYou}`,
    `  falls ${f.clock.falls}, worker restarts ${f.clock.workerRestarts}, page errors ${f.pageErrors.length}`,
    `  real-time factor ${f.realTimeFactor.toFixed(2)}, held ${f.heldPerClickMs.toFixed(1)} ms per click (${f.clock.holds} holds), dropped ${f.clock.droppedS.toFixed(1)} s`,
    `  decision latency p50 ${f.latencyMs.p50.toFixed(0)} / p95 ${f.latencyMs.p95.toFixed(0)} / max ${f.latencyMs.max.toFixed(0)} ms (${f.latencyMs.n} reactions)`,
    `  results ${f.budget?.results ?? 0}, late ${f.budget?.late ?? 0}, stale ${f.budget?.stale ?? 0}, step ${(f.budget?.stepUs ?? 0).toFixed(0)} µs`,
    ...storySummary(f.clickStories),
    `  notices: ${JSON.stringify(f.notices)}`,
    ...f.pageErrors.slice(0, 5).map((e) => `  page error: ${e}`),
  ].join('\n');
}

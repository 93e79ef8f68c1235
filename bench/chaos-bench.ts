// The long run of the chaos suite (`npm run bench -- chaos`, issue 11): e2e/chaos.ts's seeded faults between
// punches under the manual clock with the emulated SPIDAR-H, RVH_CHAOS_ROUNDS rounds (default 90: ten of each
// fault kind). A round that fails its checks is counted with its error and the run goes on; one that hangs past
// ROUND_TIMEOUT_MS, or crashes the page, fails too and the page is opened afresh. Reports per fault kind: injected,
// recovered (predictions resumed and every check passed), messages shown. Printed, never asserted.
import type { BrowserContext } from '@playwright/test';
import { seededRandom } from '../src/math/random';
import { chaosRound, chaosRun, FAULTS, faultOrder, openChaos, type ChaosRun, type Fault } from '../e2e/chaos';
import { withChromium } from './chromium';

const PORT = 5195;
const SEED = 3;
const ROUNDS = Number(process.env.RVH_CHAOS_ROUNDS ?? 10 * FAULTS.length);
/** A round that takes longer than this (wall ms) has hung: it fails and the page is opened again. */
const ROUND_TIMEOUT_MS = 180_000;
/**
 * e2e/chaos.ts is written for Playwright's test runner; under tsx (esbuild, keepNames) the functions it hands to
 * page.evaluate call esbuild's __name helper, which the page lacks. This is that helper, doing nothing.
 */
const NAME_HELPER = 'globalThis.__name = (f) => f;';

export interface ChaosKindFigures {
  fault: Fault;
  injected: number;
  recovered: number;
  /** Messages the page showed in this kind's rounds. */
  messages: number;
}

export interface ChaosFailure {
  round: number;
  fault: Fault;
  error: string;
  messages: string[];
}

export interface ChaosFigures {
  seed: number;
  rounds: number;
  wallS: number;
  perFault: ChaosKindFigures[];
  totals: { injected: number; recovered: number; messages: number; failed: number };
  failures: ChaosFailure[];
  /** Times the page was opened again after a hung round. */
  reopened: number;
  /** Console errors of the pages (the app's own reports included). */
  consoleErrors: number;
  /** Each distinct message shown, with how often. */
  messageCounts: Record<string, number>;
  linkAtEnd: string;
}

// eslint-disable-next-line no-control-regex
const ANSI_COLOUR = /\u001b\[[0-9;]*m/g;

/** Playwright's words for a page that crashed or went away: later rounds need a fresh one. */
const PAGE_LOST = /Target crashed|has been closed/;

class RoundTimeout extends Error {}

function withTimeout<T>(p: Promise<T>, ms: number): Promise<T> {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const timeout = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new RoundTimeout(`the round took longer than ${ms / 1000} s`)), ms);
  });
  return Promise.race([p, timeout]).finally(() => clearTimeout(timer));
}

/** The first line of an assertion's message, without the terminal colours of Playwright's expect. */
function firstLine(e: unknown): string {
  const text = (e instanceof Error ? e.message : String(e)).replace(ANSI_COLOUR, '');
  return text.split('\n').find((l) => l.trim()) ?? text;
}

function progress(text: string): void {
  process.stderr.write(`  chaos: ${text}\n`);
}

export async function benchChaos(): Promise<ChaosFigures> {
  return withChromium(PORT, async (browser, url) => {
    const random = seededRandom(SEED);
    const order = faultOrder(ROUNDS, random);
    const errorLists: string[][] = [];
    const open = async (): Promise<{ context: BrowserContext; run: ChaosRun }> => {
      const context = await browser.newContext({ baseURL: url });
      await context.addInitScript(NAME_HELPER);
      const page = await context.newPage();
      errorLists.push(await openChaos(page, SEED));
      return { context, run: await chaosRun(page, random) };
    };
    const started = Date.now();
    let { context, run } = await open();
    const failures: ChaosFailure[] = [];
    const recovered = new Map<Fault, number>();
    const messages = new Map<Fault, number>();
    const messageCounts: Record<string, number> = {};
    let reopened = 0;
    for (const [i, fault] of order.entries()) {
      const from = run.shown.length;
      let shown: string[];
      try {
        shown = (await withTimeout(chaosRound(run, fault), ROUND_TIMEOUT_MS)).messages;
        recovered.set(fault, (recovered.get(fault) ?? 0) + 1);
      } catch (e) {
        shown = run.shown.slice(from);
        failures.push({ round: i + 1, fault, error: firstLine(e), messages: shown });
        progress(`round ${i + 1} (${fault}) failed: ${firstLine(e)}`);
        if (e instanceof RoundTimeout || run.page.isClosed() || PAGE_LOST.test(firstLine(e))) {
          await context.close();
          ({ context, run } = await open());
          reopened++;
        }
      }
      messages.set(fault, (messages.get(fault) ?? 0) + shown.length);
      for (const m of shown) messageCounts[m] = (messageCounts[m] ?? 0) + 1;
      progress(`round ${i + 1} / ${ROUNDS}: ${fault}`);
    }
    const linkAtEnd = await run.page.evaluate(() => window.rvh.spidar.status().link).catch(() => 'page gone');
    await context.close();
    const perFault = FAULTS.map((fault) => ({
      fault,
      injected: order.filter((f) => f === fault).length,
      recovered: recovered.get(fault) ?? 0,
      messages: messages.get(fault) ?? 0,
    }));
    const sum = (k: 'injected' | 'recovered' | 'messages') => perFault.reduce((s, f) => s + f[k], 0);
    return {
      seed: SEED,
      rounds: ROUNDS,
      wallS: (Date.now() - started) / 1000,
      perFault,
      totals: {
        injected: sum('injected'),
        recovered: sum('recovered'),
        messages: sum('messages'),
        failed: failures.length,
      },
      failures,
      reopened,
      consoleErrors: errorLists.reduce((n, l) => n + l.length, 0),
      messageCounts,
      linkAtEnd,
    };
  });
}

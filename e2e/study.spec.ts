// The legibility study (paper 4.3) as a participant does it: the keyboard, real replays in Chromium, the answers
// exported and kept across a reload; and a recorded clip replayed exactly, with the avatar not drawn.
import { readFileSync } from 'node:fs';
import { expect, type Page } from '@playwright/test';
import { test } from './helpers';
import type { StudyApi } from '../src/study/page';
import { REGIONS } from '../src/study/regions';
import { fromCsv, toCsv, type Answer } from '../src/study/results';
import { STRINGS } from '../src/study/strings';

declare global {
  interface Window {
    study: StudyApi;
  }
}

async function openStudy(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  await page.goto('/study.html');
  await page.evaluate(() => window.study.ready);
  await expect(page.locator('#setup')).toBeVisible();
  return errors;
}

/** A short design: 8 clips per condition (each attack once), both conditions, in English. */
async function setUp(page: Page, participant: string): Promise<void> {
  await page.selectOption('#lang', 'en');
  await page.fill('#participant', participant);
  await page.fill('#seed', '3');
  await page.fill('#clips', '8');
  await page.click('#start');
}

/** The scripted participant's answer to trial i (keys 1–4): not always right, so the matrix has off-diagonals. */
const keyFor = (i: number) => String((i % 4) + 1);

// One test, so that the 16 clips are recorded once (real Sim α runs, the longest part of it).
test('a scripted participant does a short study with the keyboard; export, matrix and reload agree; a recorded clip replayed is the recording, frame by frame, and the avatar is not drawn', async ({
  page,
}) => {
  const errors = await openStudy(page);
  await setUp(page, 'p, "1"');
  const trials = 16;
  // The first clip waits for the set-up's recordings (real Sim α runs; slow on a busy machine).
  await expect(page.locator('#answers button').first()).toBeEnabled({ timeout: 90_000 });
  expect(await page.evaluate(() => window.study.clipCount())).toBe(trials);
  for (const i of [0, trials - 1]) {
    const r = await page.evaluate((i) => window.study.replayCheck(i), i);
    expect(r.frames).toBeGreaterThan(30);
    expect(r.maxDifference).toBeLessThan(1e-6);
    expect(r.avatarMeshesDrawn).toBe(0);
  }
  for (let i = 0; i < trials; i++) {
    await expect(page.locator('#trial-count')).toHaveText(`Clip ${i + 1} of ${trials}`);
    await expect(page.locator('#answers button').first()).toBeEnabled({ timeout: 60_000 });
    await page.keyboard.press(keyFor(i));
  }
  await expect(page.locator('#results')).toBeVisible();
  const stored = await page.evaluate(() => window.study.answers());
  expect(stored).toHaveLength(trials);
  stored.forEach((a) => expect(a.answer).toBe(REGIONS[Number(keyFor(a.trial)) - 1]));

  const download = page.waitForEvent('download');
  await page.click('#export-csv');
  const csv = readFileSync(await (await download).path(), 'utf8');
  expect(csv.split(/\r?\n/)[0]).toBe('participant,trial,attack,condition,occlusion,answer,correct,response_time_ms');
  const exported = fromCsv(csv);
  const key = (a: Answer) => [a.participant, a.trial, a.attack.region, a.attack.arm, a.condition, a.answer, a.correct];
  expect(exported.map(key)).toEqual(stored.map(key));

  const readMatrix = (condition: string) =>
    page.$$eval(`table.confusion[data-kind="ours"][data-condition="${condition}"] tbody tr`, (rows) =>
      rows.map((r) => [...r.querySelectorAll('td')].map((td) => Number(td.textContent))),
    );
  for (const condition of ['reaction', 'none'] as const) {
    const mine = stored.filter((a) => a.condition === condition);
    const expected = REGIONS.map((truth) => {
      const row = mine.filter((a) => a.attack.region === truth);
      return REGIONS.map((r) => +(row.filter((a) => a.answer === r).length / row.length).toFixed(3));
    });
    expect(await readMatrix(condition)).toEqual(expected);
  }

  // Importing the export again merges nothing new.
  await page.setInputFiles('#import', { name: 'again.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
  await expect(page.locator('#results-message')).toHaveText(`Imported 0 answers (${trials} were already here).`);
  expect(await page.evaluate(() => window.study.answers())).toHaveLength(trials);

  await page.reload();
  await page.evaluate(() => window.study.ready);
  await page.click('#show-results');
  // The answers come back from IndexedDB after the reload: wait for the table they fill.
  await expect(page.locator('table.confusion[data-kind="ours"][data-condition="reaction"] tbody tr')).toHaveCount(4);
  expect(await readMatrix('reaction')).toHaveLength(4);
  expect(await page.evaluate(() => window.study.answers())).toEqual(stored);
  expect(errors).toEqual([]);
});

test('a session shows its clips’ recording progress, and one stopped part-way keeps the answers given', async ({
  page,
}) => {
  const errors = await openStudy(page);
  await page.selectOption('#lang', 'en');
  await page.fill('#participant', 'stops early');
  await page.fill('#clips', '8');
  await page.uncheck('#cond-none');
  await page.click('#start');
  await expect(page.locator('#loading')).toBeVisible();
  await expect(page.locator('#loading-text')).toHaveText(/^Recording the clips: \d of 8$/);
  for (let i = 0; i < 3; i++) {
    await expect(page.locator('#trial-count')).toHaveText(`Clip ${i + 1} of 8`);
    await expect(page.locator('#answers button').first()).toBeEnabled({ timeout: 90_000 });
    await page.keyboard.press(keyFor(i));
  }
  await expect(page.locator('#trial-count')).toHaveText('Clip 4 of 8');
  await page.click('#stop-session');
  await expect(page.locator('#results')).toBeVisible();
  await expect(page.locator('#results-message')).toHaveText(
    'The session was stopped after 3 of 8 clips. Its answers are kept.',
  );
  const kept = await page.evaluate(() => window.study.answers());
  expect(kept.map((a) => a.trial)).toEqual([0, 1, 2]);
  await page.reload();
  await page.evaluate(() => window.study.ready);
  expect(await page.evaluate(() => window.study.answers())).toEqual(kept);
  expect(errors).toEqual([]);
});

test('the study screens have every string in Japanese and English', async ({ page }) => {
  const html = readFileSync(new URL('../study.html', import.meta.url), 'utf8');
  const keys = [...html.matchAll(/data-t="([^"]+)"/g)].map((m) => m[1]);
  for (const key of keys) expect(Object.keys(STRINGS.en), key).toContain(key);
  await openStudy(page);
  for (const lang of ['ja', 'en'] as const) {
    await page.selectOption('#lang', lang);
    const texts = await page.$$eval('[data-t]', (nodes) => nodes.map((n) => n.textContent ?? ''));
    expect(texts.length).toBe(keys.length);
    for (const [i, text] of texts.entries()) expect(text, keys[i]).toBe(STRINGS[lang][keys[i] as 'setup.title']);
  }
});

test('an attacked region with no answers is an empty row of the matrix, not a row of 0.000', async ({ page }) => {
  const errors = await openStudy(page);
  await page.selectOption('#lang', 'en');
  await page.click('#show-results');
  // The screen is shown (and its import handler set) once the store has been read.
  await expect(page.locator('#matrices')).toHaveText('No answers yet.');
  // Two answers, both to head-left attacks: the other three rows have none.
  const answers: Answer[] = [0, 1].map((trial) => ({
    participant: 'p',
    trial,
    attack: { region: 'head-left', arm: 'right' },
    condition: 'reaction',
    occlusion: 1,
    answer: trial ? 'head-right' : 'head-left',
    correct: !trial,
    responseMs: 900,
    training: false,
  }));
  await page.setInputFiles('#import', {
    name: 'two.csv',
    mimeType: 'text/csv',
    buffer: Buffer.from(toCsv(answers)),
  });
  const rows = page.locator('table.confusion[data-kind="ours"][data-condition="reaction"] tbody tr');
  await expect(rows).toHaveCount(4);
  const cells = await rows.evaluateAll((trs) =>
    trs.map((r) => [...r.querySelectorAll('td')].map((td) => td.textContent)),
  );
  expect(cells).toEqual([['0.500', '0.500', '0.000', '0.000'], ...[1, 2, 3].map(() => ['', '', '', ''])]);
  expect(errors).toEqual([]);
});

// The security headers (tools/headers.ts, docs/hosting.md): the built app (`vite build`, then `vite preview`) and the
// dev server send them, and the app, its Sim β worker, the SPIDAR-H core and the study page run under that
// Content-Security-Policy with no violation. And the tests run beside `npm start`.
import { expect, test, type Page, type Response } from '@playwright/test';
import { securityHeaders, type ServedBy } from '../tools/headers';
import { DEV_URL, E2E_PORT, viteServer, type ViteServer } from './servers';

/** The test server is `vite preview` of the build (playwright.config.ts); a dev server of the tests' own (their
 * cache dir) and one as `npm start` runs it (Vite's default cache dir) get ports of their own beside it. */
const preview = { url: `http://127.0.0.1:${E2E_PORT}/` };
const APP_PORT = E2E_PORT + 2000;

/** Every CSP violation and console error of the page and its workers (a violation in a worker is logged there). */
async function watch(page: Page): Promise<{ violations: () => Promise<string[]>; errors: string[] }> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('worker', (w) =>
    w.on('console', (m) => {
      if (m.type() === 'error') errors.push(`worker: ${m.text()}`);
    }),
  );
  await page.addInitScript(`
    window.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.cspViolations.push(e.violatedDirective + ' blocked ' + e.blockedURI + ' at ' + e.sourceFile + ':' + e.lineNumber),
    );`);
  return { violations: () => page.evaluate<string[]>('window.cspViolations'), errors };
}

/** The headers of tools/headers.ts, each as sent (Playwright gives header names in lower case). */
function expectSecurityHeaders(res: Response | undefined, by: ServedBy, what: string): void {
  expect(res, what).toBeDefined();
  const sent = res!.headers();
  for (const [name, value] of Object.entries(securityHeaders(by)))
    expect(sent[name.toLowerCase()], `${what}: ${name}`).toBe(value);
}

test('the built app runs under the CSP: it starts, Sim β predicts in its worker, the SPIDAR-H core links', async ({
  page,
}) => {
  const seen = await watch(page);
  const responses: Response[] = [];
  page.on('response', (r) => responses.push(r));
  const doc = await page.goto(`${preview.url}?clock=manual&seed=7&device=emulated`);
  expectSecurityHeaders(doc ?? undefined, 'build', 'the page');
  await page.evaluate(() => window.rvh.ready);
  await expect(page.locator('#loading')).toBeHidden();

  // A punch at the VH's head: the Sim β worker (MuJoCo's bindings under the CSP) predicts it.
  const mind = await page.evaluate(async () => {
    const rvh = window.rvh;
    await rvh.step(300);
    rvh.punch({ hand: 'right', target: rvh.state().vh.head.pos, duration: 0.3 });
    await rvh.step(600);
    const events = rvh.events();
    return {
      results: events.filter((e) => e.kind === 'result').length,
      failures: events.filter((e) => e.kind === 'error'),
    };
  });
  expect(mind.failures).toEqual([]);
  expect(mind.results).toBeGreaterThan(0);
  expectSecurityHeaders(
    responses.find((r) => /sim-beta\.worker-[\w-]+\.js$/.test(r.url())),
    'build',
    'the Sim β worker',
  );

  // The emulated SPIDAR-H: the standalone core (public/wasm/spidar_core.wasm) compiled under the CSP.
  await page.click('#spidar-connect');
  await expect.poll(() => page.evaluate(() => window.rvh.spidar.status().link)).toBe('hello');
  await page.evaluate(() => window.rvh.step(10));
  expect(await page.evaluate(() => window.rvh.spidar.status())).toMatchObject({ link: 'armed', armed: true });
  expectSecurityHeaders(
    responses.find((r) => r.url().endsWith('/wasm/spidar_core.wasm')),
    'build',
    'the SPIDAR-H core',
  );

  expect(await seen.violations()).toEqual([]);
  expect(seen.errors).toEqual([]);
});

test('the built study page runs under the CSP: a participant starts and sees the first clip', async ({ page }) => {
  const seen = await watch(page);
  const doc = await page.goto(`${preview.url}study.html`);
  expectSecurityHeaders(doc ?? undefined, 'build', 'the study page');
  await page.evaluate('window.study.ready');
  await expect(page.locator('#setup')).toBeVisible();
  await page.selectOption('#lang', 'en');
  await page.fill('#participant', 'csp');
  // The fewest clips: 8 (each attack once), with reaction only; recording them takes 5–20 s here.
  await page.fill('#clips', '8');
  await page.uncheck('#cond-none');
  await page.click('#start');
  await expect(page.locator('#trial-count')).toHaveText('Clip 1 of 8', { timeout: 90_000 });
  await expect(page.locator('#answers button').first()).toBeEnabled({ timeout: 60_000 });
  expect(await seen.violations()).toEqual([]);
  expect(seen.errors).toEqual([]);
});

test('under the CSP, a page whose code cannot load says so (boot-error.js, not an inline script)', async ({ page }) => {
  const seen = await watch(page);
  await page.route(/\/assets\/main-[\w-]+\.js$/, (route) => route.fulfill({ status: 404, body: 'missing' }));
  await page.goto(preview.url);
  await expect(page.locator('#error')).toContainText('its code failed to load');
  await expect(page.locator('#error')).toContainText('/assets/main-');
  await expect(page.locator('#loading')).toBeHidden();
  expect(await seen.violations()).toEqual([]);
});

test('the dev server sends the headers (with inline <style> elements, for Vite’s CSS injection), and the app runs under them', async ({
  page,
}) => {
  const seen = await watch(page);
  const doc = await page.goto(`${DEV_URL}?clock=manual&seed=7`);
  expectSecurityHeaders(doc ?? undefined, 'dev', 'the dev page');
  await page.evaluate(() => window.rvh.ready);
  await expect(page.locator('#loading')).toBeHidden();
  await page.evaluate(() => window.rvh.step(10));
  expect(await seen.violations()).toEqual([]);
  expect(seen.errors).toEqual([]);
});

test('the tests run beside the app: a dev server with Vite’s default cache dir (as npm start runs it) serves while the tests’ own dev server does', async ({
  request,
}) => {
  const appEnv = { ...process.env };
  delete appEnv.RVH_VITE_CACHE_DIR;
  let app: ViteServer | undefined;
  let appUrl: string;
  try {
    app = await viteServer(['--host', '127.0.0.1', '--port', String(APP_PORT), '--strictPort'], appEnv);
    appUrl = app.url;
  } catch (e) {
    // `npm start` (or another server with the default cache dir) is running already: that is the case to test.
    const running = /Found another Vite dev process for this project at (\S+) /.exec(String(e));
    if (!running) throw e;
    appUrl = running[1];
  }
  const testUrl = DEV_URL;
  expect(appUrl, 'the tests’ dev server must not hold the lock of Vite’s default cache dir').not.toBe(testUrl);
  try {
    for (const url of [appUrl, testUrl]) {
      const page = await request.get(url);
      expect(page.status(), url).toBe(200);
      expect(await page.text(), url).toContain('/@vite/client');
      expect((await request.get(`${url}src/app/main.ts`)).status(), url).toBe(200);
    }
  } finally {
    await app?.stop();
  }
});

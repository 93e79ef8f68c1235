import { test as base, expect, type BrowserContext, type Page } from '@playwright/test';
import type { RvhApi } from '../src/app/automation';
import type { Settings } from '../src/settings/settings';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

/** Collect the page's console errors and uncaught exceptions into the array `into()` gives at the time. */
function collectErrors(page: Page, into: () => string[]): void {
  page.on('console', (m) => {
    if (m.type() === 'error') into().push(m.text());
  });
  page.on('pageerror', (e) => into().push(String(e)));
}

/** Load the app at `/?query` and wait until rvh is ready and the loading screen is gone. */
async function load(page: Page, query: string): Promise<void> {
  await page.goto(`/?${query}`);
  await page.evaluate(() => window.rvh.ready);
  await expect(page.locator('#loading')).toBeHidden();
}

/** Open the app under the manual clock with a fixed seed and wait until rvh is ready; collects console errors. */
export async function openApp(page: Page, query = 'clock=manual&seed=7'): Promise<string[]> {
  const errors: string[] = [];
  collectErrors(page, () => errors);
  await load(page, query);
  return errors;
}

/**
 * Playwright Test's `test`, with each test's `page` a new page in one browser context per worker rather than in a
 * new context: the page, its scripts and the app origin's storage (emptied first) are new, and the HTTP cache (the
 * app's bundle, MuJoCo's WASM and the code compiled from it) is kept, so the app loads a second faster. The context
 * has the config's options; a test that asks for touch (`test.use({ hasTouch: true })`) or another server
 * (`test.use({ baseURL })`) gets a context of its own (a test.use of another context option would need the same).
 */
export const test = base.extend<object, { warmContext: BrowserContext }>({
  warmContext: [
    async ({ browser }, use, workerInfo) => {
      // Options not given here are the current test's (whichever first needs the context), so name those a test may
      // change.
      const context = await browser.newContext({ hasTouch: false, baseURL: workerInfo.project.use.baseURL });
      await use(context);
      await context.close();
    },
    { scope: 'worker' },
  ],
  page: async ({ warmContext, browser, hasTouch, baseURL }, use, testInfo) => {
    const own = hasTouch || baseURL !== testInfo.project.use.baseURL ? await browser.newContext() : undefined;
    const page = own ? await own.newPage() : await newPage(warmContext, baseURL);
    await use(page);
    await page.close();
    await own?.close();
  },
});

/** A new page in `context` with the storage of the app's origin emptied (the HTTP cache is kept). */
async function newPage(context: BrowserContext, baseURL: string | undefined): Promise<Page> {
  const page = await context.newPage();
  if (baseURL) {
    const cdp = await context.newCDPSession(page);
    await cdp.send('Storage.clearDataForOrigin', {
      origin: new URL(baseURL).origin,
      storageTypes: 'cookies,local_storage,indexeddb,service_workers,cache_storage,file_systems,websql',
    });
    await cdp.detach();
  }
  return page;
}

export const distance = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** What a freshly loaded page looked like: its settings and the page state a test may change. */
interface FreshState {
  settings: Settings;
  panelClass: string;
  panelExpanded: string | null;
  settingsOpen: boolean;
  viewport: { width: number; height: number } | null;
}

/** A page shared by several tests (shareApp): the page, and the console errors of the test that runs now. */
export interface SharedApp {
  readonly page: Page;
  /**
   * This test's console errors and uncaught exceptions (from its reset on; the first test's from the page's load on),
   * not those of the tests before it.
   */
  readonly errors: string[];
}

/**
 * One loaded app for the tests of the enclosing file or `test.describe` (MuJoCo, the model and Sim β load once, not
 * once a test): opened on `/?query` (the manual clock) in beforeAll, in a new page as `test`'s are, put back before
 * each test (resetApp), closed in afterAll so that no idle page draws while other tests run.
 *
 * Only for tests whose assertions do not need a fresh page. Each starts with Sim α time 0, the settings, the score,
 * the storage and the page's controls as loaded, and its own console errors; but the seeded random draws go on from
 * the tests before, the page's messages stay until they expire (messagesGone), globals a test set stay, and the
 * URL's parameters are the shared page's. A test that fails restarts Playwright's worker, and the page with it
 * (beforeAll runs again for the tests after it).
 *
 * Call it where the tests that share the page are declared; the tests outside that scope keep their own `page`.
 */
export function shareApp(query = 'clock=manual&seed=7'): SharedApp {
  let page: Page | undefined;
  let fresh: FreshState | undefined;
  let errors: string[] = [];
  let tests = 0;
  let own: BrowserContext | undefined;
  test.beforeAll(async ({ warmContext, browser, baseURL }, testInfo) => {
    errors = [];
    tests = 0;
    // Another server than the config's (test.use({ baseURL })): a context of its own, as `test`'s page gets.
    own = baseURL !== testInfo.project.use.baseURL ? await browser.newContext() : undefined;
    page = own ? await own.newPage() : await newPage(warmContext, baseURL);
    collectErrors(page, () => errors);
    await load(page, query);
    expect(await page.evaluate(() => window.rvh.manualClock), `shareApp needs the manual clock: ${query}`).toBe(true);
    const loaded = await page.evaluate(() => {
      const panel = document.getElementById('panel')!;
      return {
        settings: { ...window.rvh.settings },
        panelClass: panel.className,
        panelExpanded: document.getElementById('panel-toggle')!.getAttribute('aria-expanded'),
        settingsOpen: (document.getElementById('settings') as HTMLDetailsElement).open,
      };
    });
    fresh = { ...loaded, viewport: page.viewportSize() };
  });
  test.beforeEach(async () => {
    if (tests++ > 0) errors = [];
    await resetApp(page!, fresh!);
  });
  test.afterAll(async () => {
    await page?.close();
    await own?.close();
    page = fresh = own = undefined;
  });
  return {
    get page() {
      if (!page) throw new Error('shareApp: the shared page is opened in beforeAll; use it inside a test');
      return page;
    },
    get errors() {
      return errors;
    },
  };
}

/**
 * Put a shared page back as loaded: the replay, the projector set-up, presentation and the help closed, no focus,
 * the settings as loaded (a model setting rebuilds Sim α), the storage empty, both humans reset (Sim α time 0, the
 * mind waiting with an empty log), the score cleared, the mouse's hand targets released, the panel and the viewport as
 * loaded, and two frames drawn so the HUD shows it.
 */
async function resetApp(page: Page, fresh: FreshState): Promise<void> {
  const size = page.viewportSize();
  if (fresh.viewport && (size?.width !== fresh.viewport.width || size.height !== fresh.viewport.height))
    await page.setViewportSize(fresh.viewport);
  await page.evaluate(async (fresh) => {
    const rvh = window.rvh;
    rvh.replay.stop();
    // The projector set-up's Cancel puts back the settings and the camera it changed.
    const setup = document.getElementById('projector-setup');
    if (setup && !setup.hidden) setup.querySelector<HTMLButtonElement>('.nav .cancel')?.click();
    // Esc: presentation and the help end (src/app/page-input.ts).
    window.dispatchEvent(new KeyboardEvent('keydown', { key: 'Escape' }));
    (document.activeElement as HTMLElement | null)?.blur?.();
    const now = rvh.settings as unknown as Record<string, unknown>;
    const changed = Object.entries(fresh.settings).filter(([k, v]) => JSON.stringify(now[k]) !== JSON.stringify(v));
    if (changed.length) rvh.settings = Object.fromEntries(changed) as unknown as Settings;
    localStorage.clear();
    sessionStorage.clear();
    rvh.reset();
    document.getElementById('reset-score')!.click();
    document.getElementById('view')!.dispatchEvent(new PointerEvent('pointerleave'));
    const panel = document.getElementById('panel')!;
    panel.className = fresh.panelClass;
    const toggle = document.getElementById('panel-toggle')!;
    if (fresh.panelExpanded === null) toggle.removeAttribute('aria-expanded');
    else toggle.setAttribute('aria-expanded', fresh.panelExpanded);
    (document.getElementById('settings') as HTMLDetailsElement).open = fresh.settingsOpen;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, fresh);
}

/** How long the page shows a message (src/ui/messages.ts: notify), ms. */
const MESSAGE_MS = 6000;

/**
 * Wait until the page shows no message (with `text`, none with it): a message is logged to the console once, when it
 * first shows, and a repeat while it is shown only counts up. On a shared page, a test that counts the messages it
 * caused waits for those of the tests before it to expire first.
 */
export async function messagesGone(page: Page, text?: string): Promise<void> {
  await expect(page.locator('#messages .msg').filter({ hasText: text })).toHaveCount(0, {
    timeout: MESSAGE_MS + 5000,
  });
}

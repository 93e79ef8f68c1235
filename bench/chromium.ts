// The benches' headless Chromium: Debian's (or RVH_CHROMIUM; never a downloaded one) behind a Vite server of the
// project, with no file watching or HMR, so an edit elsewhere in the tree cannot reload a page mid-measurement.
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser } from '@playwright/test';
import { createServer } from 'vite';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const CHROMIUM = [process.env.RVH_CHROMIUM, '/usr/bin/chromium'].find((p) => p && existsSync(p));
const ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/** Run `use` with a browser and the server's base URL (ending in /); both are closed after. */
export async function withChromium<T>(
  port: number,
  use: (browser: Browser, baseUrl: string) => Promise<T>,
): Promise<T> {
  const server = await createServer({
    root: ROOT,
    logLevel: 'error',
    server: { port, strictPort: false, hmr: false, watch: null },
  });
  await server.listen();
  const url = server.resolvedUrls?.local[0] ?? `http://localhost:${port}/`;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  try {
    return await use(browser, url);
  } finally {
    await browser.close();
    await server.close();
  }
}

import { existsSync } from 'node:fs';
import { defineConfig } from '@playwright/test';
import { DEV_PORT, DEV_URL, E2E_PORT, ROOT, testCacheDir, testDistDir } from './servers';

// Never download a browser: RVH_CHROMIUM (or CHROMIUM_PATH), else Debian's /usr/bin/chromium, else a
// Playwright browser the user installed themselves.
const chromium = [process.env.RVH_CHROMIUM, process.env.CHROMIUM_PATH, '/usr/bin/chromium'].find(
  (p) => p && existsSync(p),
);

export default defineConfig({
  testDir: '.',
  timeout: 120_000,
  expect: { timeout: 30_000 },
  // One per core: the specs share only the servers, each worker its own browser.
  workers: 2,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${E2E_PORT}`,
    viewport: { width: 1280, height: 720 },
    launchOptions: {
      executablePath: chromium,
      args: [
        '--no-sandbox',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
      ],
    },
  },
  projects: [
    { name: 'shared', testIgnore: /haptic-worker\.spec\.ts/ },
    // Its stalls time the main thread against the device worker: run alone, after the rest.
    { name: 'alone', testMatch: /haptic-worker\.spec\.ts/, dependencies: ['shared'] },
  ],
  webServer: [
    {
      // The app as it ships: built once (a few seconds), then served by `vite preview`. A page loads in a third of
      // the dev server's time (one bundle, not hundreds of modules), and no edit in the tree reloads a page mid-test.
      command: `npx vite build --outDir ${testDistDir(E2E_PORT)} --emptyOutDir && npx vite preview --outDir ${testDistDir(E2E_PORT)} --host 127.0.0.1 --port ${E2E_PORT} --strictPort`,
      // Its own cache dir, so it runs beside `npm start` (e2e/servers.ts).
      env: { RVH_VITE_CACHE_DIR: testCacheDir(E2E_PORT) },
      cwd: ROOT,
      url: `http://127.0.0.1:${E2E_PORT}`,
      reuseExistingServer: !process.env.CI,
      timeout: 120_000,
    },
    {
      // The tests' own dev server (e2e/servers.ts), for the specs that read src/ modules or test the dev server.
      command: `npx vite --host 127.0.0.1 --port ${DEV_PORT} --strictPort`,
      env: { RVH_VITE_CACHE_DIR: testCacheDir(E2E_PORT) },
      cwd: ROOT,
      url: DEV_URL,
      reuseExistingServer: !process.env.CI,
      timeout: 120_000,
    },
  ],
});

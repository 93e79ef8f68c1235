/// <reference types="vitest/config" />
import { defineConfig } from 'vite';

// Cross-origin isolation lets the page use SharedArrayBuffer (MuJoCo's /mt build, precise timers);
// every asset is served by the project itself, so the lab PC works offline.
const isolation = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

export default defineConfig({
  server: { headers: isolation, strictPort: true },
  preview: { headers: isolation },
  optimizeDeps: { exclude: ['@mujoco/mujoco'] },
  // The app and the legibility study are pages of their own.
  build: { target: 'es2022', rolldownOptions: { input: { main: 'index.html', study: 'study.html' } } },
  worker: { format: 'es' },
  test: {
    include: ['src/**/*.test.ts', 'models/**/*.test.ts'],
    testTimeout: 60_000,
    pool: 'forks',
  },
});

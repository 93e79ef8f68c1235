/// <reference types="vitest/config" />
import { availableParallelism } from 'node:os';
import { defineConfig } from 'vite';
// '.js' names tools/headers.ts (TypeScript's resolution), as Vite's coming native config loader needs an extension.
import { securityHeaders } from './tools/headers.js';

// Every asset is served by the project itself, so the lab PC works offline; the headers (CSP, hardening,
// cross-origin isolation) are defined once in tools/headers.ts.
export default defineConfig({
  // The e2e tests give their servers a cache dir of their own (RVH_VITE_CACHE_DIR): Vite keeps its dependency
  // cache and its one-server-per-project lock there, so `npm test` runs while `npm start` does.
  cacheDir: process.env.RVH_VITE_CACHE_DIR ?? 'node_modules/.vite',
  server: { headers: securityHeaders('dev'), strictPort: true },
  preview: { headers: securityHeaders('build') },
  optimizeDeps: { exclude: ['@mujoco/mujoco'] },
  // The app and the legibility study are pages of their own.
  build: { target: 'es2022', rolldownOptions: { input: { main: 'index.html', study: 'study.html' } } },
  worker: { format: 'es' },
  test: {
    include: ['src/**/*.test.ts', 'models/**/*.test.ts', 'tools/**/*.test.ts'],
    testTimeout: 60_000,
    pool: 'forks',
    // Vitest's default leaves a core idle (CPUs − 1: one worker on a 2-core machine); the tests never read the wall
    // clock, so a worker per core halves the run.
    maxWorkers: Math.max(2, availableParallelism()),
  },
});

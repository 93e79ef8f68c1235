// The e2e tests' Vite processes: the test server's port, its cache dir and its build's dir, the tests' own dev
// server's port, and Vite servers run from a test (one as `npm start` runs it).
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));
export const E2E_PORT = Number(process.env.RVH_E2E_PORT ?? 5174);

/** The test server's own Vite cache dir, one per port. Vite keeps its dependency cache and its lock (one dev server
 * per project and cache dir) there, so the tests run while `npm start` (node_modules/.vite) does, and beside
 * test runs on other ports. vite.config.ts reads it from RVH_VITE_CACHE_DIR. */
export const testCacheDir = (port: number): string => `node_modules/.vite-e2e-${port}`;
/** Where the test server's build goes, one per port (outside the tree's own dist/). */
export const testDistDir = (port: number): string => `node_modules/.e2e-dist-${port}`;

export interface ViteServer {
  url: string;
  stop(): Promise<void>;
}

/** Vite's CLI in a process of its own (node, not npx, so that stopping it stops Vite itself). */
function vite(args: string[], env: NodeJS.ProcessEnv) {
  const child = spawn(process.execPath, [`${ROOT}node_modules/vite/bin/vite.js`, ...args], {
    cwd: ROOT,
    env: { ...env, NO_COLOR: '1' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let output = '';
  child.stdout.on('data', (d: Buffer) => (output += d.toString()));
  child.stderr.on('data', (d: Buffer) => (output += d.toString()));
  const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
  return { child, exited, output: () => output };
}

/** A Vite server (`vite` or `vite preview` with these arguments), resolved once it listens; rejects with Vite's
 * output when it exits first. */
export async function viteServer(args: string[], env: NodeJS.ProcessEnv): Promise<ViteServer> {
  const run = vite(args, env);
  const url = await new Promise<string>((resolve, reject) => {
    const poll = setInterval(() => {
      const local = /Local:\s+(http\S+)/.exec(run.output());
      if (local) {
        clearInterval(poll);
        resolve(local[1]);
      }
    }, 50);
    void run.exited.then((code) => {
      clearInterval(poll);
      reject(new Error(`vite ${args.join(' ')} exited with ${code}:\n${run.output()}`));
    });
  });
  return {
    url,
    stop: async () => {
      // SIGINT: Vite releases its lock file on it.
      run.child.kill('SIGINT');
      await run.exited;
    },
  };
}

/** The tests' own dev server (their cache dir), for specs that need what only a dev server serves (src/ modules).
 * Playwright starts it beside the test server (playwright.config.ts), once for the run: Vite allows one dev server
 * per cache dir, so specs in parallel workers could not each start their own. */
export const DEV_PORT = E2E_PORT + 1000;
export const DEV_URL = `http://127.0.0.1:${DEV_PORT}/`;

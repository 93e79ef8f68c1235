// The page's security headers, defined once: vite.config.ts sends them from the dev server and `vite preview`,
// public/_headers (static hosting, Netlify / Cloudflare Pages format) is written from them by
// `npx tsx tools/write-headers.ts`, and a unit test fails when that file, or docs/hosting.md, disagrees.
// Every directive's reason: docs/hosting.md.
import { fileURLToPath } from 'node:url';

export const HEADERS_FILE_PATH = fileURLToPath(new URL('../public/_headers', import.meta.url));

/** Where the headers are sent from: the Vite dev server, or the built app (`vite preview`, static hosting). */
export type ServedBy = 'dev' | 'build';

/** The built app's Content-Security-Policy, directive by directive. Vite's HMR websocket in dev is same-origin,
 * which 'self' allows. */
const CSP: readonly (readonly [string, ...string[]])[] = [
  ['default-src', "'self'"],
  // MuJoCo's Embind bindings build their call wrappers with `new Function` (in the page, the study page and the
  // Sim β worker); 'unsafe-eval' also covers compiling WebAssembly (MuJoCo, the SPIDAR-H core).
  ['script-src', "'self'", "'unsafe-eval'"],
  ['worker-src', "'self'"],
  ['style-src', "'self'"],
  // data: the pages' empty favicon (`<link rel="icon" href="data:,">`).
  ['img-src', "'self'", 'data:'],
  ['font-src', "'self'"],
  ['connect-src', "'self'"],
  ['object-src', "'none'"],
  ['base-uri', "'self'"],
  ['form-action', "'self'"],
  ['frame-ancestors', "'none'"],
];

/** The dev server's addition: Vite injects the CSS a module imports as <style> elements (the build links files).
 * Style attributes stay forbidden. */
const CSP_DEV_ONLY: typeof CSP = [['style-src-elem', "'self'", "'unsafe-inline'"]];

/** The Content-Security-Policy header's value. */
export const contentSecurityPolicy = (by: ServedBy): string =>
  [...CSP, ...(by === 'dev' ? CSP_DEV_ONLY : [])].map((directive) => directive.join(' ')).join('; ');

/** Every header the app is served with: the CSP, hardening, and the cross-origin isolation that lets the page
 * use SharedArrayBuffer and precise timers. */
export function securityHeaders(by: ServedBy): Record<string, string> {
  return {
    'Content-Security-Policy': contentSecurityPolicy(by),
    'X-Content-Type-Options': 'nosniff',
    'X-Frame-Options': 'DENY',
    'Referrer-Policy': 'no-referrer',
    'Permissions-Policy': 'camera=(), microphone=(), geolocation=(), serial=(self)',
    'Cross-Origin-Opener-Policy': 'same-origin',
    'Cross-Origin-Embedder-Policy': 'require-corp',
    'Cross-Origin-Resource-Policy': 'same-origin',
  };
}

/** The whole of public/_headers: the built app's headers on every path. */
export function headersFile(): string {
  const lines = Object.entries(securityHeaders('build')).map(([name, value]) => `  ${name}: ${value}`);
  return [
    '# Written by `npx tsx tools/write-headers.ts` from tools/headers.ts; do not edit. See docs/hosting.md.',
    '/*',
    ...lines,
    '',
  ].join('\n');
}

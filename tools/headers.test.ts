import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { contentSecurityPolicy, HEADERS_FILE_PATH, headersFile, securityHeaders } from './headers';

const HOSTING_DOC = readFileSync(new URL('../docs/hosting.md', import.meta.url), 'utf8');
const directives = (csp: string) => new Map(csp.split('; ').map((d) => [d.split(' ')[0], d.split(' ').slice(1)]));

describe('the security headers', () => {
  it('public/_headers is written from tools/headers.ts (npx tsx tools/write-headers.ts)', () => {
    expect(readFileSync(HEADERS_FILE_PATH, 'utf8')).toBe(headersFile());
  });

  it('docs/hosting.md gives nginx and Apache the same headers', () => {
    for (const [name, value] of Object.entries(securityHeaders('build'))) {
      expect(HOSTING_DOC).toContain(`add_header ${name} "${value}" always;`);
      expect(HOSTING_DOC).toContain(`Header always set ${name} "${value}"`);
    }
  });

  it('the built app allows no inline code, no plugins, no framing and nothing from another origin', () => {
    const csp = contentSecurityPolicy('build');
    expect(csp).not.toContain('unsafe-inline');
    expect(csp).not.toMatch(/https?:|\*/);
    const d = directives(csp);
    expect(d.get('default-src')).toEqual(["'self'"]);
    expect(d.get('object-src')).toEqual(["'none'"]);
    expect(d.get('frame-ancestors')).toEqual(["'none'"]);
    expect(securityHeaders('build')['X-Content-Type-Options']).toBe('nosniff');
  });

  it('the dev server adds only inline <style> elements (Vite injects imported CSS so), not style attributes', () => {
    const build = directives(contentSecurityPolicy('build'));
    const dev = directives(contentSecurityPolicy('dev'));
    expect(dev.get('style-src-elem')).toEqual(["'self'", "'unsafe-inline'"]);
    dev.delete('style-src-elem');
    expect(dev).toEqual(build);
  });
});

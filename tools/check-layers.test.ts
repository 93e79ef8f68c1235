import { describe, expect, it } from 'vitest';
import { urlReferences } from './check-layers';

describe('the layer check’s URL references', () => {
  it('finds a worker’s entry point, which the import scanner does not report', () => {
    const text = `
      const w = new Worker(new URL('../workers/sim-beta.worker.ts', import.meta.url), { type: 'module' });
      export const CORE = new URL(\`./core.wasm\`, import.meta.url);`;
    expect(urlReferences('x.ts', text)).toEqual(['../workers/sim-beta.worker.ts', './core.wasm']);
  });

  it('ignores URLs that name no file beside this one', () => {
    const text = `
      new URL('https://example.org/a', import.meta.url);
      new URL(\`../models/\${file}\`, import.meta.url);
      new URL('./a.ts', location.href);
      new URL('./a.ts');
      new URL('./a.ts', import.meta.env);`;
    expect(urlReferences('x.ts', text)).toEqual([]);
  });
});

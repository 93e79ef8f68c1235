// `npm run check:layers`: the import graph of src/ must point down the layer order of docs/architecture.md,
// with no loops. Reads every import with the TypeScript scanner (type-only imports count: they couple too), and
// every `new URL('./x', import.meta.url)` (a worker's entry point: a bundled dependency the scanner cannot see).
// Tests obey the rule of the folder they live in: a test that reaches up a layer tests the wrong folder.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

/** Lowest first. A folder may import itself and any folder of a lower rank; folders of one rank are peers that do not import each other. */
export const LAYERS: readonly (readonly string[])[] = [
  ['i18n'],
  ['math', 'schema'],
  ['body'],
  ['physics'],
  ['control'],
  ['world'],
  ['input'],
  ['mind'],
  ['game'],
  ['devices'],
  ['settings'],
  ['render'],
  ['ui'],
  ['workers'],
  ['app', 'study'],
];

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const SRC = join(ROOT, 'src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) return sourceFiles(p);
    return /\.ts$/.test(name) ? [p] : [];
  });
}

function resolveImport(from: string, spec: string): string | undefined {
  if (!spec.startsWith('.')) return undefined;
  const base = resolve(dirname(from), spec.replace(/\?.*$/, ''));
  for (const p of [base, `${base}.ts`, join(base, 'index.ts')]) {
    try {
      if (statSync(p).isFile()) return p;
    } catch {
      // try the next candidate
    }
  }
  return undefined;
}

/** The relative paths of `new URL('<relative path>', import.meta.url)` in `text`; other URLs are not files of src/. */
export function urlReferences(fileName: string, text: string): string[] {
  const out: string[] = [];
  const visit = (node: ts.Node): void => {
    if (
      ts.isNewExpression(node) &&
      ts.isIdentifier(node.expression) &&
      node.expression.text === 'URL' &&
      node.arguments?.length === 2
    ) {
      const [spec, base] = node.arguments;
      if (
        ts.isStringLiteralLike(spec) &&
        spec.text.startsWith('.') &&
        ts.isPropertyAccessExpression(base) &&
        ts.isMetaProperty(base.expression) &&
        base.expression.keywordToken === ts.SyntaxKind.ImportKeyword &&
        base.name.text === 'url'
      )
        out.push(spec.text);
    }
    ts.forEachChild(node, visit);
  };
  visit(ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, false, ts.ScriptKind.TS));
  return out;
}

const folderOf = (file: string): string => relative(SRC, file).split('/')[0];
const rankOf = (folder: string): number => LAYERS.findIndex((l) => l.includes(folder));

export interface LayerReport {
  files: number;
  edges: number;
  upward: string[];
  unknownFolders: string[];
  cycles: string[][];
}

export function checkLayers(): LayerReport {
  const files = sourceFiles(SRC);
  const graph = new Map<string, string[]>();
  const upward: string[] = [];
  const unknown = new Set<string>();
  let edges = 0;
  for (const file of files) {
    const text = readFileSync(file, 'utf8');
    const inSrc = (specs: string[]): string[] =>
      specs.flatMap((s) => resolveImport(file, s) ?? []).filter((t) => t.startsWith(SRC + '/'));
    const imports = inSrc(ts.preProcessFile(text, true, true).importedFiles.map((f) => f.fileName));
    const urls = inSrc(urlReferences(file, text));
    graph.set(file, [...imports, ...urls]);
    for (const [targets, how] of [
      [imports, ''],
      [urls, ' (new URL(…, import.meta.url))'],
    ] as const) {
      for (const t of targets) {
        edges++;
        const [a, b] = [folderOf(file), folderOf(t)];
        if (rankOf(a) < 0) unknown.add(a);
        if (rankOf(b) < 0) unknown.add(b);
        if (a !== b && rankOf(a) <= rankOf(b)) upward.push(`${relative(ROOT, file)} → ${relative(ROOT, t)}${how}`);
      }
    }
  }
  return {
    files: files.length,
    edges,
    upward,
    unknownFolders: [...unknown],
    cycles: cyclesOf(graph).map((c) => c.map((f) => relative(ROOT, f))),
  };
}

/** Strongly connected components with more than one file (Tarjan). */
function cyclesOf(graph: Map<string, string[]>): string[][] {
  let index = 0;
  const idx = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const on = new Set<string>();
  const out: string[][] = [];
  const visit = (v: string): void => {
    idx.set(v, index);
    low.set(v, index++);
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, idx.get(w)!));
    }
    if (low.get(v) === idx.get(v)) {
      const scc: string[] = [];
      let w: string;
      do {
        w = stack.pop()!;
        on.delete(w);
        scc.push(w);
      } while (w !== v);
      if (scc.length > 1) out.push(scc);
    }
  };
  for (const v of graph.keys()) if (!idx.has(v)) visit(v);
  return out;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const r = checkLayers();
  for (const u of r.upward) console.error(`upward import: ${u}`);
  for (const c of r.cycles) console.error(`import loop: ${c.join(' → ')}`);
  for (const f of r.unknownFolders) console.error(`src/${f}/ is in no layer of tools/check-layers.ts`);
  console.log(`layers: ${r.files} files, ${r.edges} imports, ${r.upward.length} upward, ${r.cycles.length} loops`);
  if (r.upward.length || r.cycles.length || r.unknownFolders.length) process.exit(1);
}

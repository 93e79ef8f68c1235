// Message catalogs: key → { en, ja }, a template's parameters written {name} in both. A catalog is declared with
// defineCatalog next to its concern and registered by name, so a test can check every catalog of the page (both
// languages present and non-empty, the same parameters) and that no key is ever shown.
import { tr, type Label, type Lang } from './lang';

export type Catalog = Readonly<Record<string, Label>>;

/** The {name}s of a template literal type (a brace holding a space or comma is text, as for the runtime's \w+). */
type Placeholders<S extends string> = S extends `${string}{${infer P}}${infer R}`
  ? (P extends `${string}${' ' | ','}${string}` ? never : P) | Placeholders<R>
  : never;

/** A parameter's value: the same in both languages (a number, a name), or a label (each language its own). */
export type Param = string | number | Label;

/** The parameters a label's templates need (none: an empty object). */
export type ParamsOf<L extends Label> = Readonly<Record<Placeholders<L['en']> | Placeholders<L['ja']>, Param>>;

const registry = new Map<string, Catalog>();

/** Declare (and register) a catalog; `as const` keeps the templates' literal types, so parameters are checked. */
export function defineCatalog<const C extends Catalog>(name: string, entries: C): C {
  registry.set(name, entries);
  return entries;
}

/** Every catalog declared so far, by name. */
export const catalogs = (): ReadonlyMap<string, Catalog> => registry;

/** The {name}s of one template, in order of appearance. */
export const paramsOf = (template: string): string[] => [...template.matchAll(/\{(\w+)\}/g)].map((m) => m[1]);

function fillOne(template: string, params: Readonly<Record<string, Param>>, lang: Lang): string {
  return template.replace(/\{(\w+)\}/g, (whole, name: string) => {
    if (!(name in params)) return whole;
    const v = params[name];
    return typeof v === 'object' ? v[lang] : String(v);
  });
}

/** A label with its parameters filled in, both languages. */
export function fill<const L extends Label>(label: L, params: ParamsOf<L>): Label {
  const p = params as Readonly<Record<string, Param>>;
  return { en: fillOne(label.en, p, 'en'), ja: fillOne(label.ja, p, 'ja') };
}

/** The arguments after a key: its template's parameters, or none for a plain text. */
export type ParamArgs<L extends Label> = [keyof ParamsOf<L>] extends [never] ? [] : [ParamsOf<L>];

/** A catalog's texts by key in the page's current language, each template's parameters filled (and type-checked). */
export const translator =
  <C extends Catalog>(catalog: C) =>
  <K extends keyof C & string>(key: K, ...params: ParamArgs<C[K]>): string =>
    tr(fill<Label>(catalog[key], params[0] ?? {}));

/** What is wrong with a catalog: a missing or empty text, or templates whose parameters differ between the languages. */
export function catalogProblems(name: string, c: Catalog): string[] {
  return Object.entries(c).flatMap(([key, l]) => {
    const problems: string[] = [];
    if (typeof l.en !== 'string' || !l.en.trim()) problems.push(`${name}/${key}: no English`);
    if (typeof l.ja !== 'string' || !l.ja.trim()) problems.push(`${name}/${key}: no Japanese`);
    if (problems.length) return problems;
    if (paramsOf(l.en).sort().join() !== paramsOf(l.ja).sort().join())
      problems.push(`${name}/${key}: parameters differ (${paramsOf(l.en).join(', ')} / ${paramsOf(l.ja).join(', ')})`);
    return problems;
  });
}

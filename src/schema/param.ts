// A parameter declared once: its key, default, unit, range or choices, label (ja and en), group, what a change
// rebuilds, and where its value comes from. Value types, defaults, validation, the settings form and the docs
// table are all derived from these specs, so a parameter is never described in two places.

export type Lang = 'ja' | 'en';
export interface Label {
  ja: string;
  en: string;
}

/** What a change rebuilds: the MuJoCo model (Sim α, Sim β and the mind), the mind, the SPIDAR-H link, the view. */
export type Rebuilds = 'model' | 'mind' | 'device' | 'view' | 'nothing';

interface BaseSpec<K extends string, V> {
  key: K;
  default: V;
  /** SI-style unit ('m/s', 'N·s/m'); '' if the value has none. */
  unit: string;
  label: Label;
  group: string;
  rebuilds: Rebuilds;
  /** Where the value comes from: paper (section), original (the 2005 implementation) or ours (and why). */
  source: string;
  /** A check beyond kind and range: `doc` describes it, `reason` says why a value fails (undefined = passes). */
  check?: { doc: string; reason(v: V): string | undefined };
}

export interface NumberSpec<K extends string = string> extends BaseSpec<K, number> {
  kind: 'number' | 'integer';
  /** Inclusive and finite: every number has both bounds. */
  range: readonly [number, number];
  /** The form's step. */
  step: number;
}

export interface NullableNumberSpec<K extends string = string> extends BaseSpec<K, number | null> {
  kind: 'nullable number';
  range: readonly [number, number];
  step: number;
  /** What null means (the form shows it for an empty field). */
  nullMeans: Label;
}

export interface BooleanSpec<K extends string = string> extends BaseSpec<K, boolean> {
  kind: 'boolean';
}

export interface ChoiceSpec<K extends string = string, C extends string = string> extends BaseSpec<K, C> {
  kind: 'choice';
  choices: readonly C[];
}

export interface TextSpec<K extends string = string> extends BaseSpec<K, string> {
  kind: 'text';
}

export type ParamSpec = NumberSpec | NullableNumberSpec | BooleanSpec | ChoiceSpec | TextSpec;

type Args<S> = Omit<S, 'kind'>;
export const num = <K extends string>(s: Args<NumberSpec<K>>): NumberSpec<K> => ({ ...s, kind: 'number' });
export const int = <K extends string>(s: Args<NumberSpec<K>>): NumberSpec<K> => ({ ...s, kind: 'integer' });
export const bool = <K extends string>(s: Args<BooleanSpec<K>>): BooleanSpec<K> => ({ ...s, kind: 'boolean' });
export const text = <K extends string>(s: Args<TextSpec<K>>): TextSpec<K> => ({ ...s, kind: 'text' });
export const nullableNum = <K extends string>(s: Args<NullableNumberSpec<K>>): NullableNumberSpec<K> => ({
  ...s,
  kind: 'nullable number',
});
export const choice = <K extends string, const C extends string>(s: Args<ChoiceSpec<K, C>>): ChoiceSpec<K, C> => ({
  ...s,
  kind: 'choice',
});

/** The value object a list of specs describes: one property per key, of the type of its default. */
export type ValuesOf<S extends readonly ParamSpec[]> = { -readonly [P in S[number] as P['key']]: P['default'] };

export function defaultsOf<const S extends readonly ParamSpec[]>(specs: S): ValuesOf<S> {
  return Object.fromEntries(specs.map((s) => [s.key, s.default])) as ValuesOf<S>;
}

/** A constraint between parameters (e.g. guard 0 < u < s), checked on the whole set after each value passed. */
export interface CrossCheck<V> {
  keys: readonly (keyof V & string)[];
  check(v: V): boolean;
  message: string;
}

/** One refused value or broken constraint, with the keys it concerns. */
export interface Issue {
  keys: readonly string[];
  message: string;
}

/** "Height (身長)": both languages, so a message is understood whatever the page's language. */
const nameOf = (spec: ParamSpec): string => `${spec.label.en} (${spec.label.ja})`;

/** What was typed, as typed: -1, NaN, "tall", null. */
function shown(v: unknown): string {
  if (typeof v === 'function' || typeof v === 'symbol') return `a ${typeof v}`;
  if (v === undefined || typeof v === 'number' || typeof v === 'boolean' || typeof v === 'bigint') return String(v);
  try {
    return JSON.stringify(v);
  } catch {
    return 'an object that is not JSON';
  }
}

const withUnit = (x: number, unit: string): string => (unit ? `${x} ${unit}` : String(x));

/** The range or choices in words: "from 1.2 to 2.2 m", "one of user, side, projector". */
export function constraintOf(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `from ${spec.range[0]} to ${withUnit(spec.range[1], spec.unit)}`;
    case 'integer':
      return `a whole number from ${spec.range[0]} to ${withUnit(spec.range[1], spec.unit)}`;
    case 'nullable number':
      return `from ${spec.range[0]} to ${withUnit(spec.range[1], spec.unit)}, or null (${spec.nullMeans.en})`;
    case 'boolean':
      return 'true or false';
    case 'choice':
      return `one of ${spec.choices.join(', ')}`;
    case 'text':
      return spec.check ? `text: ${spec.check.doc}` : 'text';
  }
}

function kindFits(spec: ParamSpec, v: unknown): boolean {
  switch (spec.kind) {
    case 'number':
      return typeof v === 'number' && v >= spec.range[0] && v <= spec.range[1];
    case 'integer':
      return Number.isInteger(v) && (v as number) >= spec.range[0] && (v as number) <= spec.range[1];
    case 'nullable number':
      return v === null || (typeof v === 'number' && v >= spec.range[0] && v <= spec.range[1]);
    case 'boolean':
      return typeof v === 'boolean';
    case 'choice':
      return (spec.choices as readonly unknown[]).includes(v);
    case 'text':
      return typeof v === 'string';
  }
}

/** Why a value is refused (naming the label, the unit and what was typed), or undefined if it is valid. */
export function validateValue(spec: ParamSpec, v: unknown): string | undefined {
  // NaN fails every comparison, so the range test refuses it too.
  if (!kindFits(spec, v)) return `${nameOf(spec)} must be ${constraintOf(spec)}; got ${shown(v)}`;
  const reason = (spec.check as { reason(x: unknown): string | undefined } | undefined)?.reason(v);
  return reason === undefined ? undefined : `${nameOf(spec)}: ${reason}; got ${shown(v)}`;
}

/** A broken cross check, with the values of the keys it ties together. */
export function crossIssues<V>(checks: readonly CrossCheck<V>[], values: V): Issue[] {
  const got = (c: CrossCheck<V>): string => c.keys.map((k) => `${k} = ${shown(values[k])}`).join(', ');
  return checks.filter((c) => !c.check(values)).map((c) => ({ keys: c.keys, message: `${c.message}; got ${got(c)}` }));
}

/** Every refused value of a complete set, then (if none) every broken cross check. */
export function validateValues<V>(specs: readonly ParamSpec[], checks: readonly CrossCheck<V>[], values: V): Issue[] {
  const issues = specs.flatMap((s) => {
    const message = validateValue(s, (values as Record<string, unknown>)[s.key]);
    return message === undefined ? [] : [{ keys: [s.key], message }];
  });
  return issues.length ? issues : crossIssues(checks, values);
}

/** "guardU: Guard u (…) must be …": the keys first, for scripts that set values by key. */
export const formatIssue = (i: Issue): string => (i.keys.length ? `${i.keys.join(', ')}: ${i.message}` : i.message);

/** The values a list of specs describes, picked out of a larger set (e.g. the mind's out of all settings). */
export function pickValues<const S extends readonly ParamSpec[]>(specs: S, values: ValuesOf<S>): ValuesOf<S> {
  return Object.fromEntries(specs.map((s) => [s.key, (values as Record<string, unknown>)[s.key]])) as ValuesOf<S>;
}

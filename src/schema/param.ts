// A parameter declared once: its key, default, unit, range or choices, label (ja and en), group, what a change
// rebuilds, and where its value comes from. Value types, defaults, validation, the settings form and the docs
// table are all derived from these specs, so a parameter is never described in two places.

import { defineCatalog, fill } from '../i18n/catalog';
import type { Label, Lang } from '../i18n/lang';

export type { Label, Lang } from '../i18n/lang';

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
  check?: { doc: string | Label; reason(v: V): string | Label | undefined };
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
  message: string | Label;
}

/** One refused value or broken constraint, with the keys it concerns. */
export interface Issue {
  keys: readonly string[];
  message: Label;
}

/** The validation messages: a setting is named by its label, its range carries the unit, `got` is what was typed. */
export const PARAM_TEXT = defineCatalog('schema', {
  range: { en: '{lo}–{hi}{unit}', ja: '{lo}〜{hi}{unit}' },
  integer: { en: 'a whole number, {range}', ja: '{range} の整数' },
  nullable: { en: '{range}, or empty for {nullMeans} (null)', ja: '{range}、または空欄（{nullMeans}）' },
  boolean: { en: 'true or false', ja: 'true か false' },
  choice: { en: 'one of {choices}', ja: '{choices} のいずれか' },
  text: { en: 'text', ja: '文字列' },
  checkedText: { en: 'text: {doc}', ja: '文字列：{doc}' },
  refused: {
    en: '{name} must be {constraint}{gap}; got {got}',
    ja: '{name}は {constraint}{gap}にしてください（入力：{got}）',
  },
  failedCheck: { en: '{name}: {reason}; got {got}', ja: '{name}：{reason}（入力：{got}）' },
  crossed: { en: '{message}; got {values}', ja: '{message}（入力：{values}）' },
  value: { en: '{name} = {value}', ja: '{name} = {value}' },
  empty: { en: 'nothing (an empty field)', ja: '空欄' },
  notJson: { en: 'an object that is not JSON', ja: 'JSON にできないオブジェクト' },
  other: { en: 'a {type}', ja: '{type}' },
} as const);

/** Plain text (a name, a message not yet translated) as the same label in both languages. */
const both = (text: string): Label => ({ en: text, ja: text });
const labelOf = (text: string | Label): Label => (typeof text === 'string' ? both(text) : text);

/** What was typed, as typed: -1, NaN, "tall", null, nothing. */
function shown(v: unknown): Label {
  if (v === '') return PARAM_TEXT.empty;
  if (typeof v === 'function' || typeof v === 'symbol') return fill(PARAM_TEXT.other, { type: typeof v });
  if (v === undefined || typeof v === 'number' || typeof v === 'boolean' || typeof v === 'bigint')
    return both(String(v));
  try {
    return both(JSON.stringify(v));
  } catch {
    return PARAM_TEXT.notJson;
  }
}

const rangeOf = (spec: NumberSpec | NullableNumberSpec): Label =>
  fill(PARAM_TEXT.range, { lo: spec.range[0], hi: spec.range[1], unit: spec.unit ? ` ${spec.unit}` : '' });

/** The range or choices in words: "1.2–2.2 m", "one of user, side, projector". */
export function constraintLabel(spec: ParamSpec): Label {
  switch (spec.kind) {
    case 'number':
      return rangeOf(spec);
    case 'integer':
      return fill(PARAM_TEXT.integer, { range: rangeOf(spec) });
    case 'nullable number':
      return fill(PARAM_TEXT.nullable, { range: rangeOf(spec), nullMeans: spec.nullMeans });
    case 'boolean':
      return PARAM_TEXT.boolean;
    case 'choice':
      return fill(PARAM_TEXT.choice, { choices: spec.choices.join(', ') });
    case 'text':
      return spec.check ? fill(PARAM_TEXT.checkedText, { doc: labelOf(spec.check.doc) }) : PARAM_TEXT.text;
  }
}

/** The constraint in one language (English for the docs table). */
export const constraintOf = (spec: ParamSpec, lang: Lang = 'en'): string => constraintLabel(spec)[lang];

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

/** Why a value is refused (naming the label, the range with its unit, and what was typed), or undefined if valid. */
export function validateValue(spec: ParamSpec, v: unknown): Label | undefined {
  // NaN fails every comparison, so the range test refuses it too.
  if (!kindFits(spec, v)) {
    const constraint = constraintLabel(spec);
    // Japanese spaces a number or unit off the particle, not a Japanese word.
    const gap = { en: '', ja: /[\x21-\x7e]$/.test(constraint.ja) ? ' ' : '' };
    return fill(PARAM_TEXT.refused, { name: spec.label, constraint, gap, got: shown(v) });
  }
  const reason = (spec.check as { reason(x: unknown): string | Label | undefined } | undefined)?.reason(v);
  return reason === undefined
    ? undefined
    : fill(PARAM_TEXT.failedCheck, { name: spec.label, reason: labelOf(reason), got: shown(v) });
}

/** A broken cross check, with the values of the keys it ties together (named by their labels where known). */
export function crossIssues<V>(checks: readonly CrossCheck<V>[], values: V, specs: readonly ParamSpec[] = []): Issue[] {
  const nameOf = (k: string): Label => specs.find((s) => s.key === k)?.label ?? both(k);
  const got = (c: CrossCheck<V>): Label => {
    const parts = c.keys.map((k) => fill(PARAM_TEXT.value, { name: nameOf(k), value: shown(values[k]) }));
    return { en: parts.map((p) => p.en).join(', '), ja: parts.map((p) => p.ja).join('、') };
  };
  return checks
    .filter((c) => !c.check(values))
    .map((c) => ({ keys: c.keys, message: fill(PARAM_TEXT.crossed, { message: labelOf(c.message), values: got(c) }) }));
}

/** Every refused value of a complete set, then (if none) every broken cross check. */
export function validateValues<V>(specs: readonly ParamSpec[], checks: readonly CrossCheck<V>[], values: V): Issue[] {
  const issues = specs.flatMap((s) => {
    const message = validateValue(s, (values as Record<string, unknown>)[s.key]);
    return message === undefined ? [] : [{ keys: [s.key], message }];
  });
  return issues.length ? issues : crossIssues(checks, values, specs);
}

/** "heightM: Height must be …": the keys first, for scripts that set values by key. */
export const issueText = (i: Issue, lang: Lang): string =>
  i.keys.length ? `${i.keys.join(', ')}: ${i.message[lang]}` : i.message[lang];

/** An issue in English (logs, the mind's parameter check). */
export const formatIssue = (i: Issue): string => issueText(i, 'en');

/** The values a list of specs describes, picked out of a larger set (e.g. the mind's out of all settings). */
export function pickValues<const S extends readonly ParamSpec[]>(specs: S, values: ValuesOf<S>): ValuesOf<S> {
  return Object.fromEntries(specs.map((s) => [s.key, (values as Record<string, unknown>)[s.key]])) as ValuesOf<S>;
}

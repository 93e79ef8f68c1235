// The SPIDAR-H host's user-visible text is bilingual (the page picks the language): an error that carries its
// sentence in both, and the one way to turn any caught error into such a sentence.
import { asLabel, type Label } from '../../i18n/lang';

/** An error whose message the page shows as it is, in English and Japanese. */
export class LabelledError extends Error {
  constructor(readonly label: Label) {
    super(label.en);
  }
}

/** The sentence of a caught error: its own label, or the browser's (English) message in both languages. */
export function labelOf(e: unknown): Label {
  if (e instanceof LabelledError) return e.label;
  return asLabel(e instanceof Error ? e.message : String(e));
}

/** What a message says a field got: numbers as written (NaN and Infinity by name, never "null"), vectors as lists. */
export function shownValue(v: unknown): string {
  if (typeof v === 'number') return String(v);
  if (Array.isArray(v)) return `[${v.map(shownValue).join(', ')}]`;
  // undefined and functions have no JSON.
  const json: string | undefined = JSON.stringify(v);
  return json ?? String(v);
}

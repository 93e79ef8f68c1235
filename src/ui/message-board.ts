// The on-page messages' bookkeeping, apart from the DOM: a message repeated while it is still shown is merged into
// one line with a count (a stalled device once stacked 17 copies of one error), and every message expires. A
// message carries both languages, so a line re-renders when the page's language changes.
import type { Label, Lang } from '../i18n/lang';

export type Level = 'info' | 'error';

export interface Shown {
  text: Label;
  level: Level;
  count: number;
  expiresAtMs: number;
}

export class MessageBoard {
  private readonly shown = new Map<string, Shown>();

  /** Add a message at nowMs, kept for ms; returns its entry (merged into an equal one still shown). */
  add(text: Label, level: Level, nowMs: number, ms: number): Shown {
    this.expire(nowMs);
    const key = `${level}|${text.en}|${text.ja}`;
    const seen = this.shown.get(key);
    if (seen) {
      seen.count++;
      seen.expiresAtMs = nowMs + ms;
      return seen;
    }
    const entry: Shown = { text, level, count: 1, expiresAtMs: nowMs + ms };
    this.shown.set(key, entry);
    return entry;
  }

  /** Drop what has expired by nowMs; returns what is left, oldest first. */
  expire(nowMs: number): Shown[] {
    for (const [k, e] of this.shown) if (e.expiresAtMs <= nowMs) this.shown.delete(k);
    return [...this.shown.values()];
  }
}

/** A message's line in a language: its text, and how many times it came when more than once. */
export const lineOf = (e: Shown, lang: Lang): string => (e.count > 1 ? `${e.text[lang]} (×${e.count})` : e.text[lang]);

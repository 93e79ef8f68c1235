// The page's language: ja or en, from the browser unless the user chose one. One current language for the whole
// page, so every text (static markup, HUD, form, messages) switches at once without a reload.
export type Lang = 'ja' | 'en';
export const LANGS: readonly Lang[] = ['ja', 'en'];

/** User-visible text in both languages. */
export interface Label {
  ja: string;
  en: string;
}

/** The language setting: the browser's, or a fixed one. */
export type LanguageChoice = 'auto' | Lang;

/** The first of the browser's preferred languages the page has (ja-JP → ja); English when it has none. */
export function browserLang(languages: readonly string[]): Lang {
  for (const tag of languages) {
    const primary = tag.toLowerCase().split('-')[0];
    if (primary === 'ja' || primary === 'en') return primary;
  }
  return 'en';
}

export const resolveLang = (choice: LanguageChoice, languages: readonly string[]): Lang =>
  choice === 'auto' ? browserLang(languages) : choice;

let current: Lang = 'en';
const listeners = new Set<(lang: Lang) => void>();

export const currentLang = (): Lang => current;

/** Set the page's language; every listener re-renders its text. */
export function setLang(lang: Lang): void {
  if (lang === current) return;
  current = lang;
  for (const f of listeners) f(lang);
}

/** Call f on every change of language; returns the function that stops it. */
export function onLangChange(f: (lang: Lang) => void): () => void {
  listeners.add(f);
  return () => listeners.delete(f);
}

/** A label in the given (default: the current) language. */
export const tr = (label: Label, lang: Lang = current): string => label[lang];

/** Plain text from a caller not yet converted: the same in both languages. */
export const untranslated = (text: string): Label => ({ en: text, ja: text });

/** A label, or plain text, as a label. */
export const asLabel = (text: string | Label): Label => (typeof text === 'string' ? untranslated(text) : text);

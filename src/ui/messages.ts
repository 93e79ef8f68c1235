// On-page messages: transient notices (a repeat merged into one line with a count), the blocking error box for a
// failure the app cannot run past, and the loading screen's progress. Each takes bilingual text (plain strings
// still pass, shown as they are) and is shown, and re-shown on a change, in the page's language.
import { asLabel, currentLang, onLangChange, type Label } from '../i18n/lang';
import { lineOf, MessageBoard, type Level, type Shown } from './message-board';

const board = new MessageBoard();
const lines = new Map<Shown, HTMLElement>();
/** The texts on screen outside the board, kept to re-render them in another language. */
const shownText = new Map<string, Label>();

function show(id: string, text: Label): void {
  const el = document.getElementById(id);
  if (!el) return;
  shownText.set(id, text);
  el.textContent = text[currentLang()];
}

onLangChange((lang) => {
  for (const [entry, el] of lines) el.textContent = lineOf(entry, lang);
  for (const [id, text] of shownText) show(id, text);
});

/** For developers only (the console, in English, as notify logs it): a visitor is not shown it. */
export function logForDevelopers(text: string | Label): void {
  console.warn(`[rvh] ${asLabel(text).en}`);
}

export function notify(text: string | Label, level: Level = 'info', ms = 6000): void {
  const box = document.getElementById('messages');
  if (!box) return;
  const entry = board.add(asLabel(text), level, performance.now(), ms);
  let el = lines.get(entry);
  if (!el) {
    el = document.createElement('div');
    el.className = `msg ${level}`;
    box.appendChild(el);
    lines.set(entry, el);
    // The console hears a message once, not at every repeat, in English (logs are read by developers).
    (level === 'error' ? console.warn : console.info)(`[rvh] ${entry.text.en}`);
  }
  el.textContent = lineOf(entry, currentLang());
  setTimeout(() => {
    const left = new Set(board.expire(performance.now()));
    for (const [e, line] of lines) {
      if (left.has(e)) continue;
      line.remove();
      lines.delete(e);
    }
  }, ms + 10);
}

export function showFatal(text: string | Label): void {
  show('error', asLabel(text));
  const el = document.getElementById('error');
  if (el) el.hidden = false;
  document.getElementById('loading')?.setAttribute('hidden', '');
}

/** Show the loading overlay (again, once loadingDone hid it: the study's clip recording) with its progress. */
export function loadingProgress(text: string | Label, fraction?: number): void {
  document.getElementById('loading')?.removeAttribute('hidden');
  show('loading-text', asLabel(text));
  const bar = document.getElementById('loading-bar') as HTMLProgressElement | null;
  if (bar) {
    if (fraction === undefined) bar.removeAttribute('value');
    else bar.value = fraction;
  }
}

export function loadingDone(): void {
  document.getElementById('loading')?.setAttribute('hidden', '');
}

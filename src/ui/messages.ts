// On-page messages: transient notices (a repeat merged into one line with a count), and the blocking error box
// for a failure the app cannot run past.
import { lineOf, MessageBoard, type Level, type Shown } from './message-board';

const board = new MessageBoard();
const lines = new Map<Shown, HTMLElement>();

export function notify(text: string, level: Level = 'info', ms = 6000): void {
  const box = document.getElementById('messages');
  if (!box) return;
  const entry = board.add(text, level, performance.now(), ms);
  let el = lines.get(entry);
  if (!el) {
    el = document.createElement('div');
    el.className = `msg ${level}`;
    box.appendChild(el);
    lines.set(entry, el);
    // The console hears a message once, not at every repeat.
    (level === 'error' ? console.warn : console.info)(`[rvh] ${text}`);
  }
  el.textContent = lineOf(entry);
  setTimeout(() => {
    const left = new Set(board.expire(performance.now()));
    for (const [e, line] of lines) {
      if (left.has(e)) continue;
      line.remove();
      lines.delete(e);
    }
  }, ms + 10);
}

export function showFatal(text: string): void {
  const el = document.getElementById('error');
  if (el) {
    el.textContent = text;
    el.hidden = false;
  }
  document.getElementById('loading')?.setAttribute('hidden', '');
}

export function loadingProgress(text: string, fraction?: number): void {
  const t = document.getElementById('loading-text');
  const bar = document.getElementById('loading-bar') as HTMLProgressElement | null;
  if (t) t.textContent = text;
  if (bar) {
    if (fraction === undefined) bar.removeAttribute('value');
    else bar.value = fraction;
  }
}

export function loadingDone(): void {
  document.getElementById('loading')?.setAttribute('hidden', '');
}

// On-page messages: transient notices, and the blocking error box for a failure the app cannot run past.
export type Level = 'info' | 'error';

export function notify(text: string, level: Level = 'info', ms = 6000): void {
  const box = document.getElementById('messages');
  if (!box) return;
  const el = document.createElement('div');
  el.className = `msg ${level}`;
  el.textContent = text;
  box.appendChild(el);
  setTimeout(() => el.remove(), ms);
  (level === 'error' ? console.warn : console.info)(`[rvh] ${text}`);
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

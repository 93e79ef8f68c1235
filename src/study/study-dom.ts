// The study page's elements (study.html): by id, which screen shows, and the small text elements its screens build.
export const el = (id: string): HTMLElement => document.getElementById(id) as HTMLElement;
export const input = (id: string): HTMLInputElement => el(id) as HTMLInputElement;

/** 'none': every screen hidden, while the clips are recorded. */
export type Screen = 'setup' | 'trial' | 'results' | 'none';

export function showScreen(screen: Screen): void {
  for (const id of ['setup', 'trial', 'results']) el(id).hidden = id !== screen;
}

export function textSpan(text: string): HTMLElement {
  const s = document.createElement('span');
  s.textContent = text;
  return s;
}

/** A paragraph of text; bold for a heading. */
export function paragraph(text: string, style: 'plain' | 'bold' = 'plain'): HTMLElement {
  const p = document.createElement('p');
  if (style === 'bold') p.style.fontWeight = '600';
  p.textContent = text;
  return p;
}

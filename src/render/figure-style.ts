// How the two figures look apart (the VH in red-brown, the avatar in blue) and the page's legend that says so.
import type { HumanId } from '../body/roles';
import type { Label, Lang } from '../schema/param';

/** Colours of one figure (sRGB hex). */
export interface FigureStyle {
  skin: number;
  shirt: number;
  shorts: number;
  glove: number;
  cuff: number;
  hair: number;
  iris: number;
  lips: number;
  shoe: number;
}

export const FIGURE_STYLES: Record<HumanId, FigureStyle> = {
  vh: {
    skin: 0xc8946e,
    shirt: 0x8e2f22,
    shorts: 0x4a1712,
    glove: 0xa3261a,
    cuff: 0xf2efe8,
    hair: 0x2b1b12,
    iris: 0x1c120c,
    lips: 0x8a4a3c,
    shoe: 0x222222,
  },
  avatar: {
    skin: 0xd9b49a,
    shirt: 0x2f62b0,
    shorts: 0x1b2c58,
    glove: 0x2b62d9,
    cuff: 0xf2efe8,
    hair: 0x6b4a2a,
    iris: 0x1d2a3a,
    lips: 0x9a5a4c,
    shoe: 0x222222,
  },
};

/** What the legend says for each figure. */
const LEGEND: Record<HumanId, Label> = {
  vh: { en: 'VH: the virtual human (red)', ja: 'VH：バーチャルヒューマン（赤）' },
  avatar: { en: 'You: the avatar (blue)', ja: 'あなた：アバター（青）' },
};

const css = (c: number) => `#${c.toString(16).padStart(6, '0')}`;

/** Fill the page's legend (a swatch of each figure's glove colour and its name) in the page's language. */
export function fillLegend(el: HTMLElement | null, lang: Lang): void {
  if (!el) return;
  el.replaceChildren(
    ...(['vh', 'avatar'] as const).map((human) => {
      const row = el.ownerDocument.createElement('div');
      const swatch = el.ownerDocument.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = css(FIGURE_STYLES[human].glove);
      row.append(swatch, LEGEND[human][lang]);
      return row;
    }),
  );
}

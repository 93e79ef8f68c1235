// The projector set-up: a guided calibration of the life-size view in four steps (the screen's size, typed or
// measured on a test pattern drawn at true size; its bottom edge above the floor; the viewer's distance; apply),
// with the projector view live behind the dialog, and the warning that the screen's aspect does not match the
// window's, with one click to fit. Every value goes through the settings' own validation: a refused one is shown
// next to its field and changes nothing.
import {
  aspectMatches,
  correctedSize,
  fitAspect,
  pixelsPerMetre,
  roundToMm,
  testBarM,
  TICK_M,
  type WindowPx,
} from '../render/screen-fit';
import { defineCatalog, translator } from '../i18n/catalog';
import { asLabel, onLangChange, tr, type Label } from '../i18n/lang';
import { SettingsError, type Settings } from '../settings/settings';
import './projector-setup.css';

/** Every text of the set-up, both languages. */
export const PROJECTOR_SETUP_TEXT = defineCatalog('projector set-up', {
  title: { en: 'Projector set-up', ja: 'プロジェクターの設定' },
  stepOf: { en: 'Step {n} of {total}: {title}', ja: 'ステップ {n}/{total}：{title}' },
  sizeTitle: { en: 'screen size', ja: 'スクリーンの大きさ' },
  sizeHelp: {
    en: 'Type the projected image’s width and height, or measure the bar: it is drawn {bar} cm long on the current calibration. Measure it on the screen with a tape and enter what it measured.',
    ja: '投影された映像の幅と高さを入力するか、バーを測ってください。バーはいまの設定で {bar} cm に描かれています。スクリーン上のバーをメジャーで測り、その長さを入力してください。',
  },
  withUnit: { en: '{name} ({unit})', ja: '{name}（{unit}）' },
  width: { en: 'Width', ja: '幅' },
  height: { en: 'Height', ja: '高さ' },
  measured: { en: 'The bar measured', ja: 'バーの実測' },
  correct: { en: 'Correct the size', ja: '大きさを補正' },
  corrected: { en: 'Corrected to {w} × {h} m.', ja: '{w} × {h} m に補正しました。' },
  badMeasure: {
    en: 'The bar’s length must be a number of cm above 0; got “{got}”',
    ja: 'バーの長さは 0 より大きい数（cm）で入力してください（入力：「{got}」）',
  },
  notNumber: { en: '{name} must be a number; got “{got}”', ja: '{name}は数で入力してください（入力：「{got}」）' },
  stretchedWide: {
    en: 'The screen ({screen}) does not have the window’s shape ({window}): the VH is drawn {pct} % too wide.',
    ja: 'スクリーン（{screen}）とウィンドウ（{window}）の縦横比が違うため、VH が {pct} % 横に伸びて描かれています。',
  },
  stretchedTall: {
    en: 'The screen ({screen}) does not have the window’s shape ({window}): the VH is drawn {pct} % too tall.',
    ja: 'スクリーン（{screen}）とウィンドウ（{window}）の縦横比が違うため、VH が {pct} % 縦に伸びて描かれています。',
  },
  fitHeight: { en: 'Keep the width, height {h} m', ja: '幅はそのまま、高さ {h} m' },
  fitWidth: { en: 'Keep the height, width {w} m', ja: '高さはそのまま、幅 {w} m' },
  bottomTitle: { en: 'bottom edge', ja: '映像の下端' },
  bottomHelp: {
    en: 'Measure from the floor up to the image’s bottom edge. The ruler then reads heights above the floor: its {person} m mark, the VH’s height, should be {person} m above the floor.',
    ja: '床から映像の下端までの高さを測ってください。するとものさしの目盛りは床からの高さになります。{person} m（VH の身長）の印が床から {person} m の高さに来ていれば正しい設定です。',
  },
  bottom: { en: 'Bottom edge above the floor', ja: '床から下端までの高さ' },
  distanceTitle: { en: 'viewer’s distance', ja: '見る人までの距離' },
  distanceHelp: {
    en: 'From the screen to the eyes of the person boxing, where they stand. A little beyond the reach of a straight punch keeps fists off the screen.',
    ja: 'スクリーンから、ボクシングをする人の立つ位置での目までの距離です。まっすぐ突いた拳が届かない少し先に立つと、スクリーンを叩きません。',
  },
  distance: { en: 'Eyes to screen', ja: '目からスクリーンまで' },
  applyTitle: { en: 'apply', ja: '適用' },
  summary: {
    en: 'A {w} × {h} m image, its bottom edge {b} m above the floor, the eyes {d} m away.',
    ja: '映像は {w} × {h} m、下端は床から {b} m、目からの距離は {d} m です。',
  },
  applyHelp: {
    en: 'Behind this box is the VH through this calibration. Apply keeps it (saved in this browser); Cancel returns to the values you had.',
    ja: 'この枠の後ろに、この設定で VH が表示されています。「適用」で確定します（このブラウザーに保存）。「キャンセル」で元の値に戻ります。',
  },
  back: { en: 'Back', ja: '戻る' },
  next: { en: 'Next', ja: '次へ' },
  apply: { en: 'Apply', ja: '適用' },
  cancel: { en: 'Cancel', ja: 'キャンセル' },
  close: { en: 'Close (cancel)', ja: '閉じる（キャンセル）' },
  barCaption: { en: '{bar} cm as calibrated now', ja: 'いまの設定での {bar} cm' },
  barMeasure: { en: 'measure it on the screen with a tape', ja: 'スクリーン上でメジャーで測ってください' },
  rulerBottom: { en: '{b} m: the bottom edge', ja: '{b} m：下端' },
  person: { en: '{h} m: the VH’s height', ja: '{h} m：VH の身長' },
  personAbove: { en: '↑ {h} m (the VH’s height) is above the image', ja: '↑ {h} m（VH の身長）は映像より上です' },
  personBelow: { en: '↓ {h} m (the VH’s height) is below the image', ja: '↓ {h} m（VH の身長）は映像より下です' },
} as const);

const say = translator(PROJECTOR_SETUP_TEXT);
type ScreenKey = 'screenWidthM' | 'screenHeightM' | 'screenBottomM' | 'screenDistanceM';
const SCREEN_KEYS: readonly ScreenKey[] = ['screenWidthM', 'screenHeightM', 'screenBottomM', 'screenDistanceM'];

/** Set once the set-up has been shown in this browser: it opens by itself only the first time. */
const SHOWN_STORAGE_KEY = 'rvh.projectorSetup.shown';
const CM_PER_M = 100;
/** Ruler labels closer than this are thinned to every half metre, px. */
const MIN_LABEL_GAP_PX = 18;
/** The bar's labels (up to "100") closer than this are thinned to every 50 cm, px. */
const MIN_BAR_LABEL_GAP_PX = 30;
const SVG_NS = 'http://www.w3.org/2000/svg';
/** The bar's height on the window, from the top: clear of the dialog below it (the stylesheet's max-height). */
const BAR_HEIGHT_SHARE = 0.25;

export interface ProjectorSetupOptions {
  get: () => Settings;
  /** Applies a patch; throws (a SettingsError or any Error) to refuse it, changing nothing. */
  apply: (patch: Partial<Settings>) => void;
  storage: Pick<Storage, 'getItem' | 'setItem'> | undefined;
}

const windowOf = (doc: Document): WindowPx => ({
  widthPx: doc.defaultView?.innerWidth ?? 1,
  heightPx: doc.defaultView?.innerHeight ?? 1,
});
const screenOf = (s: Settings) => ({
  widthM: s.screenWidthM,
  heightM: s.screenHeightM,
  bottomM: s.screenBottomM,
  distanceM: s.screenDistanceM,
});
const metres = (m: number): string => String(roundToMm(m));
const aspectText = (a: number): string => `${a.toFixed(2)}:1`;

/** A typed number, or undefined for text that is not one (the message then quotes what was typed). */
function parseNumber(raw: string): number | undefined {
  const v = Number(raw.trim().replace(',', '.'));
  return raw.trim() === '' || !Number.isFinite(v) ? undefined : v;
}

function el<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = Object.assign(doc.createElement(tag), props);
  e.append(...children);
  return e;
}

function svg(doc: Document, tag: string, attrs: Record<string, string | number>, text?: string): SVGElement {
  const e = doc.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The aspect warning's text, or '' when the screen has the window's shape. */
function stretchText(s: Settings, win: WindowPx): string {
  const screen = screenOf(s);
  if (aspectMatches(screen, win)) return '';
  // Pixels per metre across over pixels per metre up: how much wider than tall things are drawn.
  const ppm = pixelsPerMetre(win, screen);
  const wide = ppm.x > ppm.y;
  const pct = Math.round(((wide ? ppm.x / ppm.y : ppm.y / ppm.x) - 1) * 100);
  return say(wide ? 'stretchedWide' : 'stretchedTall', {
    screen: `${metres(s.screenWidthM)} × ${metres(s.screenHeightM)} m, ${aspectText(s.screenWidthM / s.screenHeightM)}`,
    window: `${win.widthPx} × ${win.heightPx} px, ${aspectText(win.widthPx / win.heightPx)}`,
    pct,
  });
}

const overlaps = (a: DOMRect, b: DOMRect): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

/** The test pattern at true size on the current calibration: the bar, the ruler of heights, the VH's height. */
function drawPattern(doc: Document, root: SVGSVGElement, s: Settings): void {
  const win = windowOf(doc);
  const { widthPx: w, heightPx: h } = win;
  const ppm = pixelsPerMetre(win, screenOf(s));
  root.setAttribute('viewBox', `0 0 ${w} ${h}`);
  const parts: SVGElement[] = [svg(doc, 'rect', { class: 'frame', x: 2, y: 2, width: w - 4, height: h - 4 })];
  /** The ruler along the right edge, its ticks ending here. */
  const rx = w - 24;

  const barM = testBarM(s.screenWidthM);
  const barPx = barM * ppm.x;
  // Centred, unless that runs into the ruler's ticks (a narrow window).
  const x0 = Math.max(8, Math.min((w - barPx) / 2, rx - 30 - barPx));
  const y = Math.round(h * BAR_HEIGHT_SHARE);
  const barBlock: SVGElement[] = [
    svg(doc, 'rect', { id: 'projector-bar', class: 'bar', x: x0, y: y - 8, width: barPx, height: 16 }),
  ];
  const ticks = Math.round(barM / TICK_M);
  const thinBar = TICK_M * ppm.x < MIN_BAR_LABEL_GAP_PX;
  for (let i = 0; i <= ticks; i++) {
    const x = x0 + i * TICK_M * ppm.x;
    // Alternate dark tenths, as on a surveyor's rod, so each 10 cm can be counted.
    if (i < ticks && i % 2 === 1)
      barBlock.push(svg(doc, 'rect', { class: 'bar-dark', x, y: y - 8, width: TICK_M * ppm.x, height: 16 }));
    barBlock.push(svg(doc, 'line', { class: 'tick', x1: x, x2: x, y1: y - 18, y2: y + 18 }));
    const cm = Math.round(i * TICK_M * CM_PER_M);
    if (!thinBar || cm % 50 === 0 || i === ticks)
      barBlock.push(svg(doc, 'text', { class: 'label', x, y: y - 24 }, String(cm)));
  }
  barBlock.push(svg(doc, 'rect', { class: 'bar-outline', x: x0, y: y - 8, width: barPx, height: 16 }));
  const cx = x0 + barPx / 2;
  const barCm = Math.round(barM * CM_PER_M);
  barBlock.push(
    svg(doc, 'text', { class: 'caption', x: cx, y: y + 44 }, say('barCaption', { bar: barCm })),
    svg(doc, 'text', { class: 'caption', x: cx, y: y + 66 }, say('barMeasure')),
  );

  // The ruler: heights above the floor, the bottom edge being screenBottomM.
  const yOf = (heightM: number) => h - (heightM - s.screenBottomM) * ppm.y;
  parts.push(svg(doc, 'line', { class: 'tick', x1: rx, x2: rx, y1: 0, y2: h }));
  const first = Math.ceil(s.screenBottomM / TICK_M - 1e-9);
  const last = Math.floor((s.screenBottomM + s.screenHeightM) / TICK_M + 1e-9);
  const thin = TICK_M * ppm.y < MIN_LABEL_GAP_PX;
  const rulerLabels: SVGElement[] = [];
  for (let k = first; k <= last; k++) {
    const ty = yOf(k * TICK_M);
    const major = k % 5 === 0;
    parts.push(svg(doc, 'line', { class: 'tick', x1: rx - (major ? 24 : 14), x2: rx, y1: ty, y2: ty }));
    if ((!thin || major) && ty > 12 && ty < h - 20)
      rulerLabels.push(svg(doc, 'text', { class: 'label end', x: rx - 28, y: ty + 5 }, `${(k * TICK_M).toFixed(1)} m`));
  }
  parts.push(
    ...rulerLabels,
    svg(doc, 'text', { class: 'label end', x: rx - 8, y: h - 8 }, say('rulerBottom', { b: metres(s.screenBottomM) })),
  );

  const py = yOf(s.heightM);
  const person = metres(s.heightM);
  if (py < 0)
    parts.push(svg(doc, 'text', { class: 'person end', x: rx - 8, y: 22 }, say('personAbove', { h: person })));
  else if (py > h)
    parts.push(svg(doc, 'text', { class: 'person end', x: rx - 8, y: h - 30 }, say('personBelow', { h: person })));
  else {
    // Broken where the ruler's own label for that height is.
    parts.push(
      svg(doc, 'line', { id: 'projector-person', class: 'person-line', x1: rx - 220, x2: rx - 84, y1: py, y2: py }),
      svg(doc, 'line', { class: 'person-line', x1: rx - 24, x2: rx, y1: py, y2: py }),
    );
    parts.push(svg(doc, 'text', { class: 'person end', x: rx - 90, y: py - 8 }, say('person', { h: person })));
  }
  root.replaceChildren(...parts, ...barBlock);
  // On a narrow window a ruler label under the bar or its captions gives way to them (sizes known once drawn).
  const block = barBlock.map((e) => (e as SVGGraphicsElement).getBBox());
  for (const label of rulerLabels) {
    const b = (label as SVGGraphicsElement).getBBox();
    if (block.some((r) => overlaps(r, b))) label.remove();
  }
}

interface Field {
  input: HTMLInputElement;
  error: HTMLElement;
}

/** The aspect line: what is stretched and the two fits, kept up to date by refresh; a refusal shows in `error`. */
interface AspectBox {
  root: HTMLElement;
  text: HTMLElement;
  buttons: HTMLElement;
  error: HTMLElement;
}

/**
 * Build the set-up (its button, dialog, test pattern and the aspect warning) into the page; returns the function
 * that brings it up to date with the settings and the window (call it after every settings change).
 */
export function buildProjectorSetup(doc: Document, opts: ProjectorSetupOptions): () => void {
  const dialog = el(doc, 'div', { id: 'projector-setup', hidden: true, tabIndex: -1 });
  dialog.setAttribute('role', 'dialog');
  dialog.setAttribute('aria-labelledby', 'projector-setup-title');
  const pattern = doc.createElementNS(SVG_NS, 'svg');
  pattern.id = 'projector-pattern';
  pattern.setAttribute('aria-hidden', 'true');
  const alert = (className: string): HTMLElement => {
    const e = el(doc, 'span', { className, hidden: true });
    e.setAttribute('role', 'alert');
    return e;
  };
  const aspectBox = (root: HTMLElement): AspectBox => {
    const box = {
      root,
      text: el(doc, 'p'),
      buttons: el(doc, 'div', { className: 'fit' }),
      error: alert('field-error'),
    };
    root.append(box.text, box.buttons, box.error);
    return box;
  };
  const warning = aspectBox(el(doc, 'div', { id: 'aspect-warning', hidden: true }));
  doc.body.append(pattern, dialog, warning.root);
  const openButton = doc.getElementById('projector-setup-open');

  /** The step shown, 0-based; -1 while closed. */
  let step = -1;
  /** The values when the set-up opened, for Cancel. */
  let before: Partial<Settings> = {};
  let fields = new Map<ScreenKey, Field>();
  let stepAspect: AspectBox | undefined;
  /** Step 1's help, which names the bar's length (shorter on a narrow screen). */
  let sizeHelp: HTMLElement | undefined;
  let status: HTMLElement | undefined;

  const show = (target: HTMLElement, message: string, isError = true) => {
    target.textContent = message;
    target.hidden = message === '';
    target.classList.toggle('error', isError);
  };
  const clearErrors = () => {
    for (const f of fields.values()) show(f.error, '');
    for (const e of [status, stepAspect?.error, warning.error]) if (e) show(e, '');
  };
  /** Each refusal next to the field it names (unless `own`: all at `fallback`), else at `fallback`, else under the step. */
  const showError = (e: unknown, fallback: HTMLElement | undefined, own: boolean) => {
    const issues =
      e instanceof SettingsError ? e.issues : [{ keys: [] as readonly string[], message: (e as Error).message }];
    const shown = new Map<HTMLElement, string[]>();
    for (const issue of issues) {
      const named = own ? undefined : issue.keys.map((k) => fields.get(k as ScreenKey)?.error).find(Boolean);
      const at = named ?? fallback ?? status;
      if (at) shown.set(at, [...(shown.get(at) ?? []), tr(asLabel(issue.message))]);
    }
    for (const [at, messages] of shown) show(at, messages.join('; '));
  };
  /** Apply a patch; on refusal show why (see showError) and change nothing. */
  const tryApply = (patch: Partial<Settings>, fallback?: HTMLElement, own = false): boolean => {
    clearErrors();
    try {
      opts.apply(patch);
      return true;
    } catch (e) {
      showError(e, fallback, own);
      refresh();
      return false;
    }
  };

  const button = (text: string, run: () => void) => {
    const b = el(doc, 'button', { type: 'button' }, text);
    b.addEventListener('click', run);
    return b;
  };
  const field = (key: ScreenKey, name: Label): HTMLElement => {
    const input = el(doc, 'input', { type: 'text', name: key, inputMode: 'decimal', autocomplete: 'off' });
    const error = alert('field-error');
    fields.set(key, { input, error });
    input.addEventListener('change', () => {
      const v = parseNumber(input.value);
      if (v !== undefined) tryApply({ [key]: v }, error);
      else {
        clearErrors();
        show(error, say('notNumber', { name, got: input.value }));
      }
      // Accepted or not, the field shows the value in force (the message says what was typed).
      input.value = String(opts.get()[key]);
    });
    const text = say('withUnit', { name, unit: 'm' });
    return el(doc, 'label', { className: 'field' }, el(doc, 'span', {}, text), input, error);
  };

  /** The aspect text and its fits (keep the width: the usual fix; or keep the height); hidden when they match. */
  const updateAspect = (box: AspectBox, s: Settings) => {
    const win = windowOf(doc);
    const stretch = stretchText(s, win);
    box.root.hidden = stretch === '';
    if (!stretch) return;
    box.text.textContent = stretch;
    const fit = (keep: 'width' | 'height') => () => {
      const size = fitAspect(screenOf(opts.get()), windowOf(doc), keep);
      tryApply({ screenWidthM: roundToMm(size.widthM), screenHeightM: roundToMm(size.heightM) }, box.error, true);
    };
    const byWidth = fitAspect(screenOf(s), win, 'width');
    const byHeight = fitAspect(screenOf(s), win, 'height');
    const keepWidth = button(say('fitHeight', { h: metres(byWidth.heightM) }), fit('width'));
    keepWidth.className = 'fit-height';
    const keepHeight = button(say('fitWidth', { w: metres(byHeight.widthM) }), fit('height'));
    keepHeight.className = 'fit-width';
    box.buttons.replaceChildren(keepWidth, keepHeight);
  };

  const sizeStep = (): HTMLElement[] => {
    const measured = el(doc, 'input', { type: 'text', name: 'measuredCm', inputMode: 'decimal', autocomplete: 'off' });
    const note = alert('field-error');
    const correct = () => {
      const cm = parseNumber(measured.value);
      clearErrors();
      if (cm === undefined || cm <= 0) {
        show(note, say('badMeasure', { got: measured.value }));
        return;
      }
      // The bar as drawn now: the one the tape measured.
      const now = opts.get();
      const size = correctedSize(screenOf(now), testBarM(now.screenWidthM), cm / CM_PER_M);
      const patch = { screenWidthM: roundToMm(size.widthM), screenHeightM: roundToMm(size.heightM) };
      if (!tryApply(patch, note, true)) return;
      measured.value = '';
      show(note, say('corrected', { w: patch.screenWidthM, h: patch.screenHeightM }), false);
    };
    measured.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') correct();
    });
    stepAspect = aspectBox(el(doc, 'div', { className: 'aspect' }));
    const measuredName = say('withUnit', { name: PROJECTOR_SETUP_TEXT.measured, unit: 'cm' });
    sizeHelp = el(doc, 'p');
    return [
      sizeHelp,
      field('screenWidthM', PROJECTOR_SETUP_TEXT.width),
      field('screenHeightM', PROJECTOR_SETUP_TEXT.height),
      stepAspect.root,
      el(
        doc,
        'label',
        { className: 'field measure' },
        el(doc, 'span', {}, measuredName),
        measured,
        button(say('correct'), correct),
        note,
      ),
    ];
  };

  const steps: { title: Label; body: () => HTMLElement[]; pattern: boolean }[] = [
    { title: PROJECTOR_SETUP_TEXT.sizeTitle, body: sizeStep, pattern: true },
    {
      title: PROJECTOR_SETUP_TEXT.bottomTitle,
      body: () => [
        el(doc, 'p', {}, say('bottomHelp', { person: metres(opts.get().heightM) })),
        field('screenBottomM', PROJECTOR_SETUP_TEXT.bottom),
      ],
      pattern: true,
    },
    {
      title: PROJECTOR_SETUP_TEXT.distanceTitle,
      body: () => [el(doc, 'p', {}, say('distanceHelp')), field('screenDistanceM', PROJECTOR_SETUP_TEXT.distance)],
      pattern: false,
    },
    {
      title: PROJECTOR_SETUP_TEXT.applyTitle,
      body: () => {
        const s = opts.get();
        const summary = say('summary', {
          w: metres(s.screenWidthM),
          h: metres(s.screenHeightM),
          b: metres(s.screenBottomM),
          d: metres(s.screenDistanceM),
        });
        return [el(doc, 'p', { className: 'summary' }, summary), el(doc, 'p', {}, say('applyHelp'))];
      },
      pattern: false,
    },
  ];

  const close = () => {
    step = -1;
    fields = new Map();
    stepAspect = undefined;
    sizeHelp = undefined;
    dialog.hidden = true;
    doc.body.classList.remove('projector-setup-open');
    refresh();
  };
  const cancel = () => {
    const restore = before;
    close();
    tryApply(restore, warning.error);
  };

  /** Draw the current step; refresh fills its fields. */
  const render = () => {
    fields = new Map();
    stepAspect = undefined;
    sizeHelp = undefined;
    status = alert('status');
    const { title, body } = steps[step];
    const last = step === steps.length - 1;
    const nav = el(
      doc,
      'div',
      { className: 'nav' },
      ...(step > 0 ? [button(say('back'), () => go(step - 1))] : []),
      last ? button(say('apply'), close) : button(say('next'), () => go(step + 1)),
      button(say('cancel'), cancel),
    );
    nav.lastElementChild?.classList.add('cancel');
    const closeButton = el(doc, 'button', { type: 'button', className: 'close', title: say('close') }, '×');
    closeButton.setAttribute('aria-label', say('close'));
    closeButton.addEventListener('click', cancel);
    const stepTitle = say('stepOf', { n: step + 1, total: steps.length, title });
    dialog.replaceChildren(
      el(doc, 'div', { className: 'head' }, el(doc, 'b', { id: 'projector-setup-title' }, say('title')), closeButton),
      el(doc, 'div', { className: 'step' }, stepTitle),
      ...body(),
      status,
      nav,
    );
    dialog.dataset.step = String(step + 1);
    refresh();
  };
  const go = (to: number) => {
    step = to;
    render();
  };

  const open = () => {
    const s = opts.get();
    before = Object.fromEntries([...SCREEN_KEYS, 'camera'].map((k) => [k, s[k as keyof Settings]]));
    opts.storage?.setItem(SHOWN_STORAGE_KEY, '1');
    step = 0;
    dialog.hidden = false;
    doc.body.classList.add('projector-setup-open');
    // The live preview behind the dialog is the projector view.
    if (s.camera !== 'projector') opts.apply({ camera: 'projector' });
    render();
    // The dialog, not a field, takes the focus: the page's keys (V, P, F) keep working until one is clicked.
    dialog.focus({ preventScroll: true });
  };

  let refreshing = false;
  const refresh = () => {
    // Opening and closing apply settings, which call back here.
    if (refreshing) return;
    refreshing = true;
    const s = opts.get();
    if (step >= 0 && s.camera !== 'projector') close();
    else if (step < 0 && s.camera === 'projector' && opts.storage?.getItem(SHOWN_STORAGE_KEY) == null) open();
    for (const [key, f] of fields) if (doc.activeElement !== f.input) f.input.value = String(s[key]);
    if (stepAspect) updateAspect(stepAspect, s);
    if (sizeHelp) sizeHelp.textContent = say('sizeHelp', { bar: Math.round(testBarM(s.screenWidthM) * CM_PER_M) });
    const showPattern = step >= 0 && steps[step].pattern;
    pattern.style.display = showPattern ? '' : 'none';
    if (showPattern) drawPattern(doc, pattern, s);
    // The warning is for the projector view; the set-up shows its own aspect line.
    if (s.camera === 'projector' && step < 0) updateAspect(warning, s);
    else warning.root.hidden = true;
    refreshing = false;
  };

  openButton?.addEventListener('click', open);
  // A step is drawn in one language: a change redraws it (its fields show the values in force, as on any redraw).
  onLangChange(() => (step >= 0 ? render() : refresh()));
  dialog.addEventListener('keydown', (ev) => {
    if (ev.key === 'Escape') cancel();
  });
  doc.defaultView?.addEventListener('resize', refresh);
  refresh();
  return refresh;
}

// The main page's static text (loading screen, help, controls, buttons, panel headings) in one catalog: the markup
// names a key (data-text="help.intro", data-aria-label="…"), and renderPageText fills it in the page's language.
// A catalog text may hold <kbd>…</kbd>; it becomes a <kbd> element (never HTML otherwise).
import { BODY_TEXT } from '../body/role-labels';
import type { Side } from '../body/roles';
import { defineCatalog, fill, type Catalog } from '../i18n/catalog';
import { currentLang, onLangChange, resolveLang, setLang, type LanguageChoice, type Lang } from '../i18n/lang';
import { breakByPhrase } from './line-breaks';

export const PAGE_TEXT = defineCatalog('page', {
  'page.title': { en: 'Reactive Virtual Human', ja: 'Reactive Virtual Human' },
  'loading.start': { en: 'Loading…', ja: '読み込み中…' },
  'loading.engine': { en: 'Loading the MuJoCo physics engine…', ja: '物理エンジン MuJoCo を読み込み中…' },
  'loading.engineMb': {
    en: 'Loading the MuJoCo physics engine… {loaded}{total} MB',
    ja: '物理エンジン MuJoCo を読み込み中… {loaded}{total} MB',
  },
  'loading.compiling': { en: 'Compiling the physics engine…', ja: '物理エンジンをコンパイル中…' },
  'help.label': { en: 'Help', ja: 'ヘルプ' },
  'help.intro': {
    en: 'You are the avatar (blue, seen from behind its eyes); the virtual human (red) predicts your punches with a second, faster physics simulation and dodges, guards or counters.',
    ja: 'あなたはアバター（青。その目の位置から見ています）です。バーチャルヒューマン（赤）は、もう一つの速い物理シミュレーションであなたのパンチを予測し、よけたり、ガードしたり、打ち返したりします。',
  },
  'help.mouse': {
    en: 'Move the mouse: your active hand follows. Click: punch at the point under the cursor.',
    ja: 'マウスを動かすと、操作中の手がついてきます。クリックすると、カーソルの下の点にパンチします。',
  },
  'help.keys': {
    en: 'Wheel: the hand plane nearer or farther. <kbd>H</kbd>: the other hand. <kbd>R</kbd>: reset.',
    ja: 'ホイール：手の平面を近く／遠くへ。<kbd>H</kbd>：反対の手に切り替え。<kbd>R</kbd>：リセット。',
  },
  'help.views': {
    en: '<kbd>V</kbd>: user, side and life-size projector views. <kbd>F</kbd>: fullscreen.',
    ja: '<kbd>V</kbd>：ユーザー視点・横からの視点・等身大のプロジェクター視点を切り替え。<kbd>F</kbd>：全画面。',
  },
  'help.time': {
    en: '<kbd>P</kbd>: present (HUD and panel hidden), <kbd>Esc</kbd> to end. <kbd>Space</kbd>: pause; <kbd>.</kbd> one frame.',
    ja: '<kbd>P</kbd>：発表モード（HUD とパネルを隠す）、<kbd>Esc</kbd> で終了。<kbd>Space</kbd>：一時停止、<kbd>.</kbd>：1 フレーム進める。',
  },
  'help.replay': {
    en: '<kbd>L</kbd>: replay the last exchange with what the VH predicted, from any camera (<kbd>V</kbd>).',
    ja: '<kbd>L</kbd>：直前の攻防を、VH の予測と一緒にどのカメラからでも再生（<kbd>V</kbd>）。',
  },
  'replay.banner': {
    en: 'Replay of the last exchange. <kbd>Esc</kbd>: back to live',
    ja: '直前の攻防を再生中。<kbd>Esc</kbd>：ライブに戻る',
  },
  'help.colours': {
    en: 'Yellow lines: the predicted paths of your hand; the red dot: where the VH expects the first contact.',
    ja: '黄色の線：VH が予測したあなたの手の軌道。赤い点：VH が最初の接触を予想する位置。',
  },
  'help.close': { en: 'Close', ja: '閉じる' },
  'hud.label': { en: 'HUD', ja: 'HUD' },
  'panel.toggle': { en: 'Controls and settings', ja: '操作と設定' },
  'panel.language': { en: 'Language', ja: '言語' },
  'panel.preset': { en: 'Opponent', ja: '相手' },
  'preset.training': { en: 'Training partner', ja: '練習相手' },
  'preset.fair': { en: 'Fair fight', ja: '互角の勝負' },
  'preset.master': { en: 'Master', ja: '達人' },
  'preset.custom': { en: 'Own settings', ja: '個別の設定' },
  'language.auto': { en: 'Auto (browser)', ja: '自動（ブラウザー）' },
  'language.ja': { en: '日本語', ja: '日本語' },
  'language.en': { en: 'English', ja: 'English' },
  'controls.title': { en: 'Mouse controls', ja: 'マウス操作' },
  'controls.move': {
    en: 'Move: the active hand follows the pointer',
    ja: '動かす：操作中の手がポインターについてくる',
  },
  'controls.click': { en: 'Click: punch at the point under the cursor', ja: 'クリック：カーソルの下の点にパンチ' },
  'controls.wheel': { en: 'Wheel: hand plane nearer / farther', ja: 'ホイール：手の平面を近く／遠くへ' },
  'controls.hand': { en: '<kbd>H</kbd> or the button: switch hands', ja: '<kbd>H</kbd> またはボタン：手を切り替え' },
  'controls.view': {
    en: '<kbd>V</kbd>: user / side / life-size projector view',
    ja: '<kbd>V</kbd>：ユーザー視点／横から／等身大プロジェクター',
  },
  'controls.reset': { en: '<kbd>R</kbd>: reset both humans', ja: '<kbd>R</kbd>：二人ともリセット' },
  'controls.pause': {
    en: '<kbd>Space</kbd> pause, <kbd>.</kbd> one frame while paused',
    ja: '<kbd>Space</kbd> 一時停止、停止中は <kbd>.</kbd> で 1 フレーム進める',
  },
  'controls.more': {
    en: '<kbd>F</kbd> fullscreen, <kbd>P</kbd> present (<kbd>Esc</kbd> ends), <kbd>?</kbd> help',
    ja: '<kbd>F</kbd> 全画面、<kbd>P</kbd> 発表モード（<kbd>Esc</kbd> で終了）、<kbd>?</kbd> ヘルプ',
  },
  'controls.replay': {
    en: '<kbd>L</kbd>: replay the last exchange (<kbd>Esc</kbd> ends it)',
    ja: '<kbd>L</kbd>：直前の攻防を再生（<kbd>Esc</kbd> で終了）',
  },
  'controls.touch': {
    en: 'Touch: drag moves the hand, a tap punches',
    ja: 'タッチ：ドラッグで手が動き、タップでパンチ',
  },
  'button.activeHand': { en: 'Active hand: {hand}', ja: '操作する手：{hand}' },
  'button.reset': { en: 'Reset', ja: 'リセット' },
  'button.pause': { en: 'Pause', ja: '一時停止' },
  'button.resetScore': { en: 'Reset score', ja: 'スコアをリセット' },
  'button.fullscreen': { en: 'Fullscreen', ja: '全画面' },
  'button.present': { en: 'Present', ja: '発表モード' },
  'button.help': { en: 'Help', ja: 'ヘルプ' },
  'button.projectorSetup': { en: 'Projector set-up', ja: 'プロジェクターの設定' },
  'button.replay': { en: 'Replay last exchange', ja: '直前の攻防を再生' },
  'spidar.hint': {
    en: 'Hold both grips at your guard position (home), then press Calibrate.',
    ja: '両方のグリップを構えの位置（ホーム）で持ち、「キャリブレーション」を押してください。',
  },
  'spidar.calibrate': { en: 'Calibrate', ja: 'キャリブレーション' },
  'spidar.export': { en: 'Export calibration', ja: 'キャリブレーションを書き出す' },
  'spidar.import': { en: 'Import calibration', ja: 'キャリブレーションを読み込む' },
  'settings.title': { en: 'Settings', ja: '設定' },
} as const);

export type PageKey = keyof typeof PAGE_TEXT;

const KBD = /<kbd>(.*?)<\/kbd>/g;

/** Text with <kbd>…</kbd> as nodes: the text around, and a <kbd> element for each key. */
function textNodes(text: string, doc: Document): Node[] {
  const nodes: Node[] = [];
  let at = 0;
  for (const m of text.matchAll(KBD)) {
    if (m.index > at) nodes.push(doc.createTextNode(text.slice(at, m.index)));
    const kbd = doc.createElement('kbd');
    kbd.textContent = m[1];
    nodes.push(kbd);
    at = m.index + m[0].length;
  }
  if (at < text.length) nodes.push(doc.createTextNode(text.slice(at)));
  return nodes;
}

/** Fill every [data-text] and [data-aria-label] under root from the catalog; a key it lacks is reported, not shown. */
export function renderPageText(root: ParentNode, doc: Document, lang: Lang, catalog: Catalog = PAGE_TEXT): string[] {
  const missing: string[] = [];
  const lookup = (key: string | undefined): string | undefined => {
    const label = key === undefined ? undefined : catalog[key];
    if (!label && key !== undefined) missing.push(key);
    return label?.[lang];
  };
  for (const el of root.querySelectorAll<HTMLElement>('[data-text]')) {
    const text = lookup(el.dataset.text);
    if (text === undefined) continue;
    el.replaceChildren(...textNodes(text, doc));
    breakByPhrase(el, lang);
  }
  for (const el of root.querySelectorAll<HTMLElement>('[data-aria-label]')) {
    const text = lookup(el.dataset.ariaLabel);
    if (text !== undefined) el.setAttribute('aria-label', text);
  }
  return missing;
}

/** The hand button's label: "Active hand: right" (操作する手: 右). */
export const activeHandText = (hand: Side): string =>
  fill(PAGE_TEXT['button.activeHand'], { hand: BODY_TEXT[hand] })[currentLang()];

/** Show the page in a language: <html lang>, the title, every static text; listeners re-render the rest. */
function showPage(lang: Lang): void {
  document.documentElement.lang = lang;
  document.title = PAGE_TEXT['page.title'][lang];
  const missing = renderPageText(document, document, lang);
  if (missing.length) console.error(`[rvh] page text without a catalog entry: ${missing.join(', ')}`);
}

onLangChange(showPage);

/** Apply the language setting (auto = the browser's); the switch in the panel shows the choice. */
export function useLanguage(choice: LanguageChoice): void {
  const select = document.getElementById('language') as HTMLSelectElement | null;
  if (select) select.value = choice;
  const lang = resolveLang(choice, navigator.languages);
  if (lang === currentLang()) showPage(lang);
  else setLang(lang);
}

/** The panel's language switch: a change goes through the settings (validated, persisted). */
export function wireLanguageSwitch(apply: (choice: LanguageChoice) => void): void {
  const select = document.getElementById('language') as HTMLSelectElement | null;
  select?.addEventListener('change', () => apply(select.value as LanguageChoice));
}

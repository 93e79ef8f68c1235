// What the page says and does when Sim α diverges: the message names every setting that differs from its default
// (the likely cause), and a divergence within the first EARLY_DIVERGENCE_S of a new world goes back to the last
// settings that ran (or the defaults), so a bad stored gain cannot freeze the app on every reload.
import { defineCatalog, fill } from '../i18n/catalog';
import type { Label } from '../i18n/lang';
import { DEFAULT_SETTINGS, patchSettings, SETTINGS_SCHEMA, type Settings } from '../settings/settings';

/** A divergence this soon after a world was built (Sim α time) is blamed on its settings, s. */
export const EARLY_DIVERGENCE_S = 0.1;
/** Settings that have run this long (Sim α time) without diverging are kept as the last that ran, s. */
export const LAST_GOOD_AFTER_S = 1;
/** The message lists at most this many changed settings. */
const MAX_NAMED = 8;
const LAST_GOOD_KEY = 'rvh.settings.lastGood.v1';

export const DIVERGENCE_TEXT = defineCatalog('divergence', {
  reset: {
    en: 'The simulation diverged at t = {t} s; both humans were reset to guard. Settings that differ from their defaults: {changed}.',
    ja: 'シミュレーションが t = {t} s で発散したため、二人とも構えに戻しました。初期値と異なる設定：{changed}。',
  },
  reverted: {
    en: 'The simulation diverged {t} s after it started, with these settings differing from their defaults: {changed}. Back to {which}.',
    ja: 'シミュレーションが開始 {t} s 後に発散しました（初期値と異なる設定：{changed}）。{which}に戻しました。',
  },
  lastGood: { en: 'the last settings that ran', ja: '前回正常に動いた設定' },
  defaults: { en: 'the defaults', ja: '初期値' },
  // One changed setting: its label, then its value and unit.
  setting: { en: '{label} {value}', ja: '{label} {value}' },
  none: { en: 'none', ja: 'なし' },
  more: { en: '{n} more', ja: 'ほか {n} 件' },
});

const shown = (v: unknown): string => (typeof v === 'number' ? String(Number(v.toPrecision(6))) : String(v));

/**
 * The settings that differ from their defaults, by label, value and unit ("Pelvis Kw 1000000 N·m·s/rad"): those of
 * the model (body, gains, Δt0) and the mind (what the VH reaches for), which a simulation can diverge by; not the
 * page's or the view's.
 */
export function changedSettings(s: Settings): Label {
  const suspects = SETTINGS_SCHEMA.filter((spec) => spec.rebuilds === 'model' || spec.rebuilds === 'mind');
  const changed = suspects
    .filter((spec) => s[spec.key] !== DEFAULT_SETTINGS[spec.key])
    .map((spec) => {
      const value = `${shown(s[spec.key])}${spec.unit ? ` ${spec.unit}` : ''}`;
      return fill(DIVERGENCE_TEXT.setting, { label: spec.label, value });
    });
  if (!changed.length) return DIVERGENCE_TEXT.none;
  const named = changed.slice(0, MAX_NAMED);
  if (changed.length > MAX_NAMED) named.push(fill(DIVERGENCE_TEXT.more, { n: changed.length - MAX_NAMED }));
  return { en: named.map((l) => l.en).join(', '), ja: named.map((l) => l.ja).join('、') };
}

/** The message for a divergence at Sim α time tS (reverted: the settings went back to `which`). */
export function divergenceMessage(s: Settings, tS: number, reverted?: 'last good' | 'defaults'): Label {
  const t = tS.toFixed(3);
  const changed = changedSettings(s);
  if (!reverted) return fill(DIVERGENCE_TEXT.reset, { t, changed });
  const which = reverted === 'last good' ? DIVERGENCE_TEXT.lastGood : DIVERGENCE_TEXT.defaults;
  return fill(DIVERGENCE_TEXT.reverted, { t, changed, which });
}

/** The last settings that ran LAST_GOOD_AFTER_S without diverging, as stored (undefined if none or unreadable). */
export function loadLastGood(storage: Pick<Storage, 'getItem'>): Record<string, unknown> | undefined {
  try {
    const parsed = JSON.parse(storage.getItem(LAST_GOOD_KEY) ?? 'null') as unknown;
    return typeof parsed === 'object' && parsed !== null && !Array.isArray(parsed)
      ? (parsed as Record<string, unknown>)
      : undefined;
  } catch {
    return undefined;
  }
}

/** The last settings that ran, whole (the defaults patched with them); undefined if none are stored or they no longer pass. */
export function lastGoodSettings(storage: Pick<Storage, 'getItem'>): Settings | undefined {
  const stored = loadLastGood(storage);
  try {
    return stored && patchSettings(DEFAULT_SETTINGS, stored);
  } catch {
    return undefined;
  }
}

export function saveLastGood(storage: Pick<Storage, 'setItem'>, s: Settings): void {
  storage.setItem(LAST_GOOD_KEY, JSON.stringify(s));
}

/**
 * Where an early divergence goes back to: the last settings that ran if they differ from the current ones, else the
 * defaults if those differ; undefined when there is nothing else to try.
 */
export function revertTarget(
  current: Settings,
  lastGood: Settings | undefined,
): { settings: Settings; which: 'last good' | 'defaults' } | undefined {
  const same = (a: Settings, b: Settings) => SETTINGS_SCHEMA.every((spec) => a[spec.key] === b[spec.key]);
  if (lastGood && !same(lastGood, current)) return { settings: lastGood, which: 'last good' };
  if (!same(DEFAULT_SETTINGS, current)) return { settings: { ...DEFAULT_SETTINGS }, which: 'defaults' };
  return undefined;
}

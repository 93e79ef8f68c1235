// Every user setting, assembled from the specs declared next to each concern (body and view here, the mind's
// parameters in mind/params.ts, the controller gains in control/gains.ts). The Settings type, the defaults,
// validation (a bad value is refused with a message, never half-applied), persistence in localStorage, export
// and import as JSON, the form and docs/settings.md all come from SETTINGS_SCHEMA.
import { DEFAULT_MIND_PARAMS, MIND_CHECKS, MIND_SPECS, type MindParams } from '../mind/params';
import {
  controlGains,
  GAIN_SPECS,
  PD_BODIES,
  pdStepNumber,
  referenceMassKg,
  type ControlGains,
} from '../control/gains';
import type { SpidarHostSettings } from '../devices/spidar/host';
import { parseUsbFilters } from '../devices/spidar/web-serial';
import {
  bool,
  choice,
  crossIssues,
  defaultsOf,
  int,
  issueText,
  nullableNum,
  num,
  pickValues,
  text,
  validateValue,
  type CrossCheck,
  type Issue,
  type Label,
  type ParamSpec,
  type ValuesOf,
} from '../schema/param';
import { linkLabel } from '../body/role-labels';
import { VH_CONTROLS, type SceneOptions } from '../body/mjcf';
import { defineCatalog, fill } from '../i18n/catalog';
import { currentLang } from '../i18n/lang';

/** The settings' own messages (a refused value's are schema/param.ts's). */
export const SETTINGS_TEXT = defineCatalog('settings', {
  noSuchSetting: { en: 'there is no setting "{key}"', ja: '「{key}」という設定はありません' },
  notJson: { en: 'the file is not JSON ({detail})', ja: 'ファイルが JSON ではありません（{detail}）' },
  noObject: { en: 'the file holds no settings object', ja: 'ファイルに設定のオブジェクトがありません' },
  unreadable: {
    en: 'The stored settings were unreadable; using the defaults.',
    ja: '保存された設定を読めなかったため、初期値を使います。',
  },
  ignored: {
    en: 'Stored settings no longer valid, back to their defaults: {names}.',
    ja: '保存された設定のうち次のものは使えなくなったため、初期値に戻しました：{names}。',
  },
  usbFilters: {
    en: '"vendor:product" in hex, comma separated; empty = any port',
    ja: '16 進の「vendor:product」をカンマ区切りで（空欄ならどのポートでも）',
  },
  pdStep: {
    en: 'the {link} PD must keep (kp·Δt0² + 2·kd·Δt0)/m below 4 (m = {massKg} kg), else it diverges: lower its gains or Sim α Δt0',
    ja: '{link} の PD は (kp·Δt0² + 2·kd·Δt0)/m を 4 未満にしてください（m = {massKg} kg）。超えると発散します。ゲインか Sim α Δt0 を下げてください',
  },
  tensions: {
    en: 'SPIDAR-H t_min must be below t_max',
    ja: 'SPIDAR-H の最小張力 t_min は最大張力 t_max より小さくしてください',
  },
  watchdog: {
    en: 'the SPIDAR-H watchdog must last at least 4 FORCE periods (4000 ms / FORCE rate)',
    ja: 'SPIDAR-H のウォッチドッグは FORCE 周期の 4 倍（4000 ms ÷ FORCE 周波数）以上にしてください',
  },
} as const);

const body = { group: 'body', rebuilds: 'model' } as const;
const sim = { group: 'sim', rebuilds: 'model' } as const;
const input = { group: 'input', rebuilds: 'nothing' } as const;
const view = { group: 'view', rebuilds: 'view' } as const;
const spidar = { group: 'spidar', rebuilds: 'device' } as const;
const page = { group: 'page', rebuilds: 'nothing' } as const;

/** The page itself: its language and which HUD it shows. */
const PAGE_SPECS = [
  choice({
    ...page,
    key: 'language',
    default: 'auto',
    unit: '',
    choices: ['auto', 'ja', 'en'],
    label: { en: 'Language', ja: '言語' },
    source: 'ours: auto = the browser’s preferred languages (ja… → Japanese, else English)',
  }),
  choice({
    ...page,
    key: 'hud',
    default: 'visitor',
    unit: '',
    choices: ['visitor', 'developer'],
    label: { en: 'HUD', ja: 'HUD（画面の情報表示）' },
    source:
      'ours: visitor = the VH’s state in words, the score and its prediction; developer = fps, Sim α and draw times, Sim β, SPIDAR-H',
  }),
] as const;

const BODY_SPECS = [
  num({
    ...body,
    key: 'heightM',
    default: 1.7,
    unit: 'm',
    range: [1.2, 2.2],
    step: 0.01,
    label: { en: 'Height', ja: '身長' },
    source: 'paper: link sizes are ratios of body height (Tables 2–5); the model regenerates',
  }),
  num({
    ...body,
    key: 'weightKg',
    default: 65,
    unit: 'kg',
    range: [30, 150],
    step: 1,
    label: { en: 'Weight', ja: '体重' },
    source: 'paper: link masses are percentages of body weight (Table 2); the model regenerates',
  }),
  nullableNum({
    ...body,
    key: 'distanceM',
    default: null,
    unit: 'm',
    range: [0.4, 2],
    step: 0.01,
    nullMeans: { en: 'auto', ja: '自動' },
    label: { en: 'Distance', ja: '対戦距離' },
    source: 'ours: VH–avatar pelvis distance; auto (≈ 0.75 m): the avatar’s straight arm reaches the VH’s head',
  }),
  bool({
    ...body,
    key: 'upperBody',
    default: false,
    unit: '',
    label: { en: 'Upper bodies only', ja: '上半身のみ' },
    source: 'paper: the experiment’s upper bodies, pelvis held',
  }),
  choice({
    ...body,
    key: 'vhControl',
    default: 'torque',
    unit: '',
    choices: VH_CONTROLS,
    label: { en: 'VH control (full bodies)', ja: 'VH の制御（全身）' },
    source:
      'paper 5.2 and issue 12: torque (the default) = joint motors only (human strength, docs/body-strength.md), balance on its own feet, a step when pushed; pelvis hold = paper mode, the paper’s held pelvis and task-space forces',
  }),
  num({
    ...sim,
    key: 'timestepMs',
    default: 1,
    unit: 'ms',
    range: [0.25, 5],
    step: 0.25,
    label: { en: 'Sim α Δt0', ja: 'Sim α の刻み Δt0' },
    source: 'ours: the physics step',
  }),
  num({
    ...sim,
    rebuilds: 'nothing',
    key: 'maxLagPerFrameMs',
    default: 100,
    unit: 'ms',
    range: [5, 1000],
    step: 5,
    label: { en: 'Max lag per frame', ja: '1 フレームの最大遅れ' },
    source:
      'ours: beyond this a late tick or frame drops time instead of spiralling (shown in the HUD); 100 ms keeps real time at 10 fps, and a catch-up of 100 steps costs about 30 ms',
  }),
  num({
    ...sim,
    rebuilds: 'nothing',
    key: 'timeScale',
    default: 1,
    unit: '',
    range: [0.05, 1],
    step: 0.05,
    label: { en: 'Time scale (slow motion)', ja: '時間の速さ（スロー再生）' },
    source: 'ours: real time, Sim α seconds per wall second; 0.25 and 0.1 show a punch and its answer slowly',
  }),
  num({
    ...sim,
    rebuilds: 'nothing',
    key: 'maxPredictionHoldMs',
    default: 250,
    unit: 'ms',
    range: [0, 2000],
    step: 10,
    label: { en: 'Max hold for a prediction', ja: '予測を待つ最大時間' },
    source:
      'ours: real time, the longest wall time Sim α waits for a prediction older than predictionLatencyS (0: never waits); the HUD shows the time held',
  }),
  num({
    ...input,
    key: 'punchPeakSpeedMps',
    default: 5,
    unit: 'm/s',
    range: [0.5, 12],
    step: 0.5,
    label: { en: 'Punch peak speed', ja: 'パンチの最高速度' },
    source: 'ours: the peak hand speed of a click-punch',
  }),
  num({
    ...input,
    key: 'mouseDepthM',
    default: 0.35,
    unit: 'm',
    range: [0.1, 0.8],
    step: 0.01,
    label: { en: 'Hand plane depth', ja: '手の平面の奥行き' },
    source: 'ours: the mouse hand’s plane in front of the avatar’s pelvis (the wheel changes it)',
  }),
  choice({
    ...input,
    key: 'activeHand',
    default: 'right',
    unit: '',
    choices: ['left', 'right'],
    label: { en: 'Active hand', ja: '操作する手' },
    source: 'ours: the hand the mouse drives (H switches it)',
  }),
  choice({
    ...view,
    key: 'camera',
    default: 'user',
    unit: '',
    choices: ['user', 'side', 'projector'],
    label: { en: 'Camera', ja: 'カメラ' },
    source: 'ours: projector = life-size through the calibrated screen (V cycles)',
  }),
  choice({
    ...view,
    key: 'display',
    default: 'figure',
    unit: '',
    choices: ['figure', 'physics'],
    label: { en: 'Display', ja: '人物の表示' },
    source: 'ours: figure = each human drawn as a person over its collision ellipsoids; physics = the ellipsoids',
  }),
  num({
    ...view,
    key: 'screenWidthM',
    default: 2,
    unit: 'm',
    range: [0.2, 10],
    step: 0.01,
    label: { en: 'Screen width', ja: 'スクリーンの幅' },
    source:
      'ours: the projected image’s width; by default a 90-inch 16:9 image, wide and tall enough for the VH’s upper body from 0.8 m',
  }),
  num({
    ...view,
    key: 'screenHeightM',
    default: 1.125,
    unit: 'm',
    range: [0.2, 10],
    step: 0.01,
    label: { en: 'Screen height', ja: 'スクリーンの高さ' },
    source: 'ours: the projected image’s height; the default is 16:9 (a 16:9 window is not stretched)',
  }),
  num({
    ...view,
    key: 'screenBottomM',
    default: 0.65,
    unit: 'm',
    range: [0, 3],
    step: 0.01,
    label: { en: 'Screen bottom above floor', ja: 'スクリーン下端の高さ' },
    source: 'ours: the image’s bottom edge above the floor; by default the VH’s pelvis to its head top are on screen',
  }),
  num({
    ...view,
    key: 'screenDistanceM',
    default: 0.8,
    unit: 'm',
    range: [0.2, 10],
    step: 0.01,
    label: { en: 'Eye to screen', ja: '目からスクリーンまでの距離' },
    source: 'ours: the user’s eye to the screen; by default just beyond a straight punch (a 1.7 m arm reaches 0.73 m)',
  }),
  bool({
    ...view,
    key: 'shadows',
    default: true,
    unit: '',
    label: { en: 'Shadows', ja: '影' },
    source: 'ours',
  }),
  bool({
    ...view,
    key: 'adaptiveQuality',
    default: true,
    unit: '',
    label: { en: 'Adaptive quality', ja: '描画品質の自動調整' },
    source: 'ours: the pixel ratio (then the shadows) goes down while frames come further apart than frameBudgetMs',
  }),
  num({
    ...view,
    key: 'frameBudgetMs',
    default: 25,
    unit: 'ms',
    range: [5, 200],
    step: 1,
    label: { en: 'Frame time budget', ja: '1 フレームの時間の目安' },
    source:
      'ours: 40 fps; the time between frames, not the draw call, since WebGL draws in another process (measured: draw() returned in a few ms while frames came 140 ms apart)',
  }),
  bool({
    ...view,
    key: 'overlay',
    default: true,
    unit: '',
    label: { en: 'Prediction overlay', ja: '予測の表示' },
    source: 'ours: the extrapolated hand path and the predicted contact point',
  }),
] as const;

const usbFilterCheck = {
  doc: SETTINGS_TEXT.usbFilters,
  reason(v: string): string | undefined {
    try {
      parseUsbFilters(v);
      return undefined;
    } catch (e) {
      return (e as Error).message;
    }
  },
};

const SPIDAR_SPECS = [
  int({
    ...spidar,
    key: 'spidarBaudRate',
    default: 921600,
    unit: 'baud',
    range: [1200, 4_000_000],
    step: 1,
    label: { en: 'SPIDAR-H baud rate', ja: 'SPIDAR-H のボーレート' },
    source: 'ours: a UART needs ≥ 921600 for STATE at 500 Hz; USB CDC ignores it',
  }),
  text({
    ...spidar,
    key: 'spidarUsbFilters',
    default: '',
    unit: '',
    check: usbFilterCheck,
    label: { en: 'SPIDAR-H USB filters', ja: 'SPIDAR-H の USB フィルタ' },
    source: 'ours: for the Connect chooser and reconnection',
  }),
  num({
    ...spidar,
    key: 'spidarMaxForceN',
    default: 4,
    unit: 'N',
    range: [0, 20],
    step: 0.5,
    label: { en: 'SPIDAR-H max force', ja: 'SPIDAR-H の最大力' },
    source: 'original: 4 N, to either hand',
  }),
  int({
    ...spidar,
    key: 'spidarForceRateHz',
    default: 500,
    unit: 'Hz',
    range: [250, 1000],
    step: 50,
    label: { en: 'SPIDAR-H FORCE rate', ja: 'SPIDAR-H の FORCE 周波数' },
    source: 'ours: FORCE frames per second of simulated time',
  }),
  num({
    ...spidar,
    key: 'spidarTMinN',
    default: 0.5,
    unit: 'N',
    range: [0.1, 5],
    step: 0.1,
    label: { en: 'SPIDAR-H t_min', ja: 'SPIDAR-H の最小張力' },
    source: 'ours: CONFIG t_min, the wires’ least tension',
  }),
  num({
    ...spidar,
    key: 'spidarTMaxN',
    default: 20,
    unit: 'N',
    range: [1, 25],
    step: 1,
    label: { en: 'SPIDAR-H t_max', ja: 'SPIDAR-H の最大張力' },
    source: 'ours: CONFIG t_max, the wires’ greatest tension',
  }),
  int({
    ...spidar,
    key: 'spidarWatchdogMs',
    default: 100,
    unit: 'ms',
    range: [10, 1000],
    step: 10,
    label: { en: 'SPIDAR-H watchdog', ja: 'SPIDAR-H のウォッチドッグ' },
    source: 'ours: CONFIG watchdog_ms, the device disarms itself without a FORCE for this long',
  }),
  int({
    ...spidar,
    key: 'spidarStateHz',
    default: 500,
    unit: 'Hz',
    range: [1, 1000],
    step: 50,
    label: { en: 'SPIDAR-H STATE rate', ja: 'SPIDAR-H の STATE 周波数' },
    source: 'ours: CONFIG stream_hz, STATE frames per second asked of the device',
  }),
] as const;

/** Every setting, in the form's order. */
export const SETTINGS_SCHEMA = [...PAGE_SPECS, ...BODY_SPECS, ...MIND_SPECS, ...GAIN_SPECS, ...SPIDAR_SPECS] as const;

export type Settings = ValuesOf<typeof SETTINGS_SCHEMA>;

export const DEFAULT_SETTINGS: Settings = defaultsOf(SETTINGS_SCHEMA);

/** The groups' legends, in the form's order. */
export const SETTING_GROUPS: readonly { id: string; label: Label }[] = [
  { id: 'page', label: { en: 'Page', ja: 'ページ' } },
  { id: 'body', label: { en: 'Body', ja: '身体' } },
  { id: 'sim', label: { en: 'Sim α', ja: 'Sim α' } },
  { id: 'input', label: { en: 'Input', ja: '入力' } },
  { id: 'view', label: { en: 'View', ja: '表示' } },
  { id: 'trigger', label: { en: 'Trigger (paper 3.3)', ja: 'トリガー（論文 3.3）' } },
  { id: 'extrapolation', label: { en: 'Extrapolation (appendix B)', ja: '外挿（付録 B）' } },
  { id: 'simBeta', label: { en: 'Sim β prediction', ja: 'Sim β による予測' } },
  { id: 'dodge', label: { en: 'Dodge (paper 3.6)', ja: '回避（論文 3.6）' } },
  { id: 'guard', label: { en: 'Guard (paper 3.6)', ja: 'ガード（論文 3.6）' } },
  { id: 'reach', label: { en: 'Reaches', ja: '到達運動' } },
  { id: 'attack', label: { en: 'Attack (paper 3.6)', ja: '攻撃（論文 3.6）' } },
  { id: 'gains', label: { en: 'Controller gains', ja: '制御ゲイン' } },
  { id: 'spidar', label: { en: 'SPIDAR-H', ja: 'SPIDAR-H' } },
];

const SPEC_BY_KEY: ReadonlyMap<string, ParamSpec> = new Map(SETTINGS_SCHEMA.map((s) => [s.key, s]));

/** Each translational PD must stay below the step's divergence limit at the chosen Δt0 (control/gains.ts). */
const STEP_CHECKS: CrossCheck<Settings>[] = PD_BODIES.map(({ spring, damper, link }) => ({
  keys: [spring, damper, 'timestepMs'],
  check: (s) => pdStepNumber(s[spring], s[damper], referenceMassKg(link), s.timestepMs / 1000) < 4,
  message: fill(SETTINGS_TEXT.pdStep, { link: linkLabel(link), massKg: referenceMassKg(link).toFixed(2) }),
}));

const SPIDAR_CHECKS: CrossCheck<Settings>[] = [
  {
    keys: ['spidarTMinN', 'spidarTMaxN'],
    check: (s) => s.spidarTMinN < s.spidarTMaxN,
    message: SETTINGS_TEXT.tensions,
  },
  {
    keys: ['spidarWatchdogMs', 'spidarForceRateHz'],
    check: (s) => s.spidarWatchdogMs >= 4 * (1000 / s.spidarForceRateHz),
    message: SETTINGS_TEXT.watchdog,
  },
];

/** The constraints between settings, checked on the result of every change. */
export const SETTINGS_CHECKS: readonly CrossCheck<Settings>[] = [...MIND_CHECKS, ...STEP_CHECKS, ...SPIDAR_CHECKS];

const keysWhere = (keep: (s: ParamSpec) => boolean): ReadonlySet<keyof Settings> =>
  new Set(SETTINGS_SCHEMA.filter(keep).map((s) => s.key));

/** Settings that change the MuJoCo model, so the world is rebuilt when one changes. */
export const SCENE_KEYS: ReadonlySet<keyof Settings> = keysWhere((s) => s.rebuilds === 'model');

/**
 * The predictive action model's parameters: a change rebuilds the mind. All rebuild 'mind' but Δt1, which
 * rebuilds the model and the mind with it; it is listed so the set stays the mind's own.
 */
export const MIND_KEYS: ReadonlySet<string> = keysWhere((s) => s.rebuilds === 'mind' || s.key in DEFAULT_MIND_PARAMS);

/** Settings of the SPIDAR-H link (a change reaches the connected device). */
export const SPIDAR_KEYS: ReadonlySet<string> = keysWhere((s) => s.rebuilds === 'device');

/** The scene the settings describe (the model is generated from it). */
export function sceneOptionsOf(s: Settings): SceneOptions {
  return {
    heightM: s.heightM,
    weightKg: s.weightKg,
    distanceM: s.distanceM ?? undefined,
    upperBody: s.upperBody,
    vhControl: s.vhControl,
    timestepS: s.timestepMs / 1000,
  };
}

/** The controllers' gains from the settings (Sim α and the Sim β worker get the same). */
export function controlGainsOf(s: Settings): ControlGains {
  return controlGains(pickValues(GAIN_SPECS, s));
}

export function mindParamsOf(s: Settings): MindParams {
  return pickValues(MIND_SPECS, s);
}

export function spidarSettingsOf(s: Settings): SpidarHostSettings {
  return {
    baudRate: s.spidarBaudRate,
    usbFilters: s.spidarUsbFilters,
    maxForceN: s.spidarMaxForceN,
    forceRateHz: s.spidarForceRateHz,
    tMinN: s.spidarTMinN,
    tMaxN: s.spidarTMaxN,
    watchdogMs: s.spidarWatchdogMs,
    stateHz: s.spidarStateHz,
  };
}

/**
 * A refused change: every issue, each with the keys it concerns (the form shows each next to its field). The
 * message (what rvh.settings throws) is the form's text in the page's language, after the key a script used.
 */
export class SettingsError extends Error {
  constructor(readonly issues: readonly Issue[]) {
    super(issues.map((i) => issueText(i, currentLang())).join('; '));
  }
}

function keyIssue(key: string, value: unknown): Issue | undefined {
  // Own "__proto__" keys come from JSON.parse; spreading one would be harmless, but it is never a setting.
  const spec = key === '__proto__' ? undefined : SPEC_BY_KEY.get(key);
  if (!spec) return { keys: [key], message: fill(SETTINGS_TEXT.noSuchSetting, { key }) };
  const message = validateValue(spec, value);
  return message === undefined ? undefined : { keys: [key], message };
}

/** Apply a patch to settings: every key is checked first; on any error nothing changes. */
export function patchSettings(current: Settings, patch: Record<string, unknown>): Settings {
  const issues = Object.entries(patch).flatMap(([k, v]) => keyIssue(k, v) ?? []);
  if (issues.length) throw new SettingsError(issues);
  const next = { ...current, ...(patch as Partial<Settings>) };
  // The paper's constraints tie some parameters together (e.g. guard 0 < u < s < 1): check the result.
  const joint = crossIssues(SETTINGS_CHECKS, next, SETTINGS_SCHEMA);
  if (joint.length) throw new SettingsError(joint);
  return next;
}

const STORAGE_KEY = 'rvh.settings.v1';

/** Stored settings merged over the defaults; keys that no longer validate fall back to their default. */
export function loadSettings(storage: Pick<Storage, 'getItem'> | undefined): { settings: Settings; warning?: Label } {
  const text = storage?.getItem(STORAGE_KEY);
  if (!text) return { settings: { ...DEFAULT_SETTINGS } };
  let stored: Record<string, unknown>;
  try {
    stored = JSON.parse(text) as Record<string, unknown>;
  } catch {
    return { settings: { ...DEFAULT_SETTINGS }, warning: SETTINGS_TEXT.unreadable };
  }
  try {
    // Whole first: a saved set that is valid together (guard s and u moved down) must not lose a key by order.
    return { settings: patchSettings(DEFAULT_SETTINGS, stored) };
  } catch {
    let settings = { ...DEFAULT_SETTINGS };
    const dropped: Label[] = [];
    for (const [k, v] of Object.entries(stored)) {
      try {
        settings = patchSettings(settings, { [k]: v });
      } catch {
        dropped.push(SPEC_BY_KEY.get(k)?.label ?? { en: k, ja: k });
      }
    }
    const names = { en: dropped.map((l) => l.en).join(', '), ja: dropped.map((l) => l.ja).join('、') };
    return { settings, warning: dropped.length ? fill(SETTINGS_TEXT.ignored, { names }) : undefined };
  }
}

export function saveSettings(storage: Pick<Storage, 'setItem'> | undefined, s: Settings): void {
  storage?.setItem(STORAGE_KEY, JSON.stringify(s));
}

/** All settings as JSON text (the export download). */
export function exportSettings(s: Settings): string {
  return `${JSON.stringify(s, null, 2)}\n`;
}

/** Settings from exported JSON over the current ones: validated as a whole; on any error nothing changes. */
export function importSettings(current: Settings, json: string): Settings {
  let parsed: unknown;
  try {
    parsed = JSON.parse(json);
  } catch (e) {
    throw new SettingsError([{ keys: [], message: fill(SETTINGS_TEXT.notJson, { detail: (e as Error).message }) }]);
  }
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) {
    throw new SettingsError([{ keys: [], message: SETTINGS_TEXT.noObject }]);
  }
  return patchSettings(current, parsed as Record<string, unknown>);
}

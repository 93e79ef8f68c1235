// The settings panel, generated from the schema: one fieldset per group, one field per setting, labels in the
// page's language (re-rendered when it changes). A refused value shows why next to its own field, naming the
// setting by its label and unit and saying what was typed, and changes nothing. Reset, export and import apply
// whole sets.
import { defineCatalog, fill } from '../i18n/catalog';
import { currentLang, onLangChange, type Label, type Lang } from '../i18n/lang';
import { PAPER_MODE } from '../mind/params';
import { constraintOf, type NullableNumberSpec, type NumberSpec, type ParamSpec } from '../schema/param';
import {
  DEFAULT_SETTINGS,
  exportSettings,
  importSettings,
  SETTING_GROUPS,
  SETTINGS_SCHEMA,
  SettingsError,
  type Settings,
} from '../settings/settings';

export interface SettingsFormOptions {
  get: () => Settings;
  /** Applies one changed value; throws (a SettingsError or any Error) to refuse it. */
  apply: (patch: Partial<Settings>) => void;
  /** Applies a whole set (reset to defaults, import); throws to refuse it. */
  replaceAll: (settings: Settings) => void;
}

type Input = HTMLInputElement | HTMLSelectElement;

interface Field {
  spec: ParamSpec;
  row: HTMLLabelElement;
  name: HTMLElement;
  input: Input;
  error: HTMLElement;
}

export const FORM_TEXT = defineCatalog('settings form', {
  reset: { en: 'Reset to defaults', ja: '初期値に戻す' },
  paper: { en: 'Paper mode (2005 model)', ja: '論文モード（2005年のモデル）' },
  export: { en: 'Export settings', ja: '設定を書き出す' },
  import: { en: 'Import settings', ja: '設定を読み込む' },
  imported: { en: 'Settings imported from {file}', ja: '設定を {file} から読み込みました' },
  empty: { en: 'empty', ja: '空欄' },
  nameWithUnit: { en: '{name} ({unit})', ja: '{name}（{unit}）' },
  nullNote: { en: '{unit}, empty = {nullMeans}', ja: '{unit}、空欄 = {nullMeans}' },
  title: { en: '{constraint}. {source}', ja: '{constraint}。{source}' },
} as const);

/** The choices' names in the selects (a value without one is shown as it is). */
export const CHOICE_TEXT = defineCatalog('setting choices', {
  auto: { en: 'auto (browser)', ja: '自動（ブラウザー）' },
  ja: { en: '日本語', ja: '日本語' },
  en: { en: 'English', ja: 'English' },
  visitor: { en: 'visitor', ja: '来場者向け' },
  developer: { en: 'developer', ja: '開発者向け' },
  left: { en: 'left', ja: '左' },
  right: { en: 'right', ja: '右' },
  user: { en: 'user (the avatar’s eyes)', ja: 'ユーザー視点（アバターの目）' },
  side: { en: 'side', ja: '横から' },
  projector: { en: 'projector (life-size)', ja: 'プロジェクター（等身大）' },
  approach: { en: 'approach', ja: '接近' },
  speed: { en: 'speed', ja: '速度' },
  reach: { en: 'reach model', ja: '到達運動モデル' },
  polynomial: { en: 'polynomial (appendix B)', ja: '多項式（付録 B）' },
  figure: { en: 'figure', ja: '人の姿' },
  physics: { en: 'physics (ellipsoids)', ja: '物理形状（楕円体）' },
  full: { en: 'full', ja: 'すべて' },
  paper: { en: 'paper', ja: '論文どおり' },
  'pelvis hold': { en: 'pelvis hold (paper)', ja: '骨盤の保持（論文どおり）' },
  torque: { en: 'joint torques (experimental)', ja: '関節トルク（試験的）' },
} as const);

const choiceLabel = (c: string): Label => (CHOICE_TEXT as Readonly<Record<string, Label>>)[c] ?? { en: c, ja: c };

const isNumeric = (spec: ParamSpec): spec is NumberSpec | NullableNumberSpec =>
  spec.kind === 'number' || spec.kind === 'integer' || spec.kind === 'nullable number';

function inputFor(spec: ParamSpec, doc: Document): Input {
  if (spec.kind === 'choice') {
    const select = doc.createElement('select');
    for (const c of spec.choices) select.add(new Option(c, c));
    return select;
  }
  const input = doc.createElement('input');
  if (spec.kind === 'boolean') input.type = 'checkbox';
  else {
    // Numbers are typed as text, so a refusal can say what was typed (a number field hides anything else).
    input.type = 'text';
    if (isNumeric(spec)) {
      input.inputMode = spec.range[0] < 0 ? 'text' : spec.kind === 'integer' ? 'numeric' : 'decimal';
      input.className = 'number';
    }
  }
  return input;
}

/**
 * A number as typed: full-width digits and a minus sign (U+2212) read as ASCII; anything that is not a number is
 * passed on as the text typed (the refusal quotes it); an empty field is null where null is allowed.
 */
export function parseTyped(spec: ParamSpec, raw: string): unknown {
  if (!isNumeric(spec)) return raw;
  const text = raw
    .normalize('NFKC')
    .replace(/\u2212/g, '-')
    .trim();
  if (text === '') return spec.kind === 'nullable number' ? null : '';
  const n = Number(text);
  return Number.isNaN(n) && text !== 'NaN' ? raw : n;
}

function valueOf(spec: ParamSpec, input: Input): unknown {
  if (input instanceof HTMLInputElement && input.type === 'checkbox') return input.checked;
  return parseTyped(spec, input.value);
}

/** "Height (m)", "Distance (m, empty = auto)". */
function nameText(spec: ParamSpec, lang: Lang): string {
  const unit =
    spec.kind === 'nullable number'
      ? fill(FORM_TEXT.nullNote, { unit: spec.unit, nullMeans: spec.nullMeans })[lang]
      : spec.unit;
  return unit ? fill(FORM_TEXT.nameWithUnit, { name: spec.label, unit })[lang] : spec.label[lang];
}

function labelField(f: Field, lang: Lang): void {
  const { spec, name, input, row } = f;
  name.textContent = nameText(spec, lang);
  row.title = fill(FORM_TEXT.title, { constraint: constraintOf(spec, lang), source: spec.source })[lang];
  if (spec.kind === 'nullable number' && input instanceof HTMLInputElement) input.placeholder = spec.nullMeans[lang];
  if (spec.kind === 'choice' && input instanceof HTMLSelectElement)
    for (const option of input.options) option.textContent = choiceLabel(option.value)[lang];
}

function fieldRow(spec: ParamSpec, doc: Document): Field {
  const row = doc.createElement('label');
  row.className = 'field';
  row.dataset.key = spec.key;
  const name = doc.createElement('span');
  name.className = 'field-name';
  const input = inputFor(spec, doc);
  input.name = spec.key;
  const error = doc.createElement('span');
  error.className = 'field-error';
  error.setAttribute('role', 'alert');
  error.hidden = true;
  row.append(name, input, error);
  return { spec, row, name, input, error };
}

function button(doc: Document): HTMLButtonElement {
  const b = doc.createElement('button');
  b.type = 'button';
  return b;
}

/** Build the form; returns the function that brings its fields up to date with the settings. */
export function buildSettingsForm(form: HTMLFormElement, opts: SettingsFormOptions): () => void {
  const doc = form.ownerDocument;
  form.replaceChildren();
  // Enter in a field must not submit (and reload) the page.
  form.addEventListener('submit', (ev) => ev.preventDefault());
  const fields = new Map<string, Field>();
  const status = doc.createElement('div');
  status.className = 'form-status';
  status.setAttribute('role', 'alert');
  /** What each message element says, in both languages, so it re-renders in another language. */
  const said = new Map<HTMLElement, Label[]>();
  /** The texts of the form's own elements (legends, buttons). */
  const labelled = new Map<HTMLElement, Label>();

  const render = (el: HTMLElement, lang: Lang) => {
    el.textContent = (said.get(el) ?? []).map((m) => m[lang]).join(lang === 'ja' ? '。' : '; ');
  };
  const say = (el: HTMLElement, messages: Label[], isError = true) => {
    said.set(el, messages);
    render(el, currentLang());
    el.hidden = messages.length === 0;
    el.classList.toggle('error', isError);
  };
  const clearErrors = () => {
    for (const f of fields.values()) say(f.error, []);
    say(status, []);
  };
  /** Each issue next to the first field it names, else next to `at`, else under the form. */
  const showError = (e: unknown, at?: Field) => {
    const issues =
      e instanceof SettingsError
        ? e.issues
        : [{ keys: [], message: { en: (e as Error).message, ja: (e as Error).message } }];
    const shown = new Map<HTMLElement, Label[]>();
    for (const issue of issues) {
      const el = (issue.keys.map((k) => fields.get(k)).find(Boolean) ?? at)?.error ?? status;
      shown.set(el, [...(shown.get(el) ?? []), issue.message]);
    }
    for (const [el, messages] of shown) say(el, messages);
  };
  const replaceAll = (settings: Settings, done?: Label) => {
    try {
      opts.replaceAll(settings);
      clearErrors();
      say(status, done ? [done] : [], false);
    } catch (e) {
      clearErrors();
      showError(e);
    }
    refresh();
  };

  for (const group of SETTING_GROUPS) {
    const specs = SETTINGS_SCHEMA.filter((s) => s.group === group.id);
    if (!specs.length) continue;
    const fieldset = doc.createElement('fieldset');
    fieldset.dataset.group = group.id;
    const legend = doc.createElement('legend');
    labelled.set(legend, group.label);
    fieldset.appendChild(legend);
    for (const spec of specs) {
      const field = fieldRow(spec, doc);
      field.input.addEventListener('change', () => {
        try {
          opts.apply({ [spec.key]: valueOf(spec, field.input) });
          clearErrors();
        } catch (e) {
          clearErrors();
          showError(e, field);
          refresh();
        }
      });
      fields.set(spec.key, field);
      fieldset.appendChild(field.row);
    }
    form.appendChild(fieldset);
  }

  const actions = doc.createElement('div');
  actions.className = 'form-actions';
  const reset = button(doc);
  labelled.set(reset, FORM_TEXT.reset);
  reset.addEventListener('click', () => replaceAll({ ...DEFAULT_SETTINGS }));
  // The paper's trigger, fit and single rollout over the current settings, for comparison (PAPER_MODE).
  const paper = button(doc);
  labelled.set(paper, FORM_TEXT.paper);
  paper.addEventListener('click', () => replaceAll({ ...opts.get(), ...PAPER_MODE }));
  const exportButton = button(doc);
  labelled.set(exportButton, FORM_TEXT.export);
  exportButton.addEventListener('click', () => {
    const a = doc.createElement('a');
    a.href = URL.createObjectURL(new Blob([exportSettings(opts.get())], { type: 'application/json' }));
    a.download = 'rvh-settings.json';
    a.click();
    // The download has taken its copy once the click is handled.
    setTimeout(() => URL.revokeObjectURL(a.href), 0);
  });
  const importLabel = doc.createElement('label');
  importLabel.className = 'file-button';
  const importText = doc.createElement('span');
  labelled.set(importText, FORM_TEXT.import);
  const importInput = doc.createElement('input');
  importInput.type = 'file';
  importInput.accept = '.json,application/json';
  importLabel.append(importText, importInput);
  const importFile = async (file: File) => {
    const json = await file.text();
    try {
      replaceAll(importSettings(opts.get(), json), fill(FORM_TEXT.imported, { file: file.name }));
    } catch (e) {
      clearErrors();
      showError(e);
    }
  };
  importInput.addEventListener('change', () => {
    const file = importInput.files?.[0];
    importInput.value = '';
    if (file) void importFile(file);
  });
  actions.append(reset, paper, exportButton, importLabel);
  status.hidden = true;
  form.append(actions, status);

  const relabel = (lang: Lang) => {
    for (const f of fields.values()) labelField(f, lang);
    for (const [el, label] of labelled) el.textContent = label[lang];
    for (const el of said.keys()) render(el, lang);
  };
  relabel(currentLang());
  onLangChange(relabel);

  const refresh = () => {
    const s = opts.get();
    for (const [key, { input }] of fields) {
      const v = s[key as keyof Settings];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = v === true;
      else input.value = v === null ? '' : String(v);
    }
  };
  refresh();
  return refresh;
}

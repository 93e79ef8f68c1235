// The settings panel, generated from the schema: one fieldset per group, one field per setting, labels in the
// page's language. A refused value shows why next to its own field and changes nothing. Reset, export and import
// apply whole sets.
import { constraintOf, type Lang, type ParamSpec } from '../schema/param';
import { PAPER_MODE } from '../mind/params';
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
  lang?: Lang;
}

type Input = HTMLInputElement | HTMLSelectElement;

interface Field {
  row: HTMLLabelElement;
  input: Input;
  error: HTMLElement;
}

const TEXT = {
  reset: { en: 'Reset to defaults', ja: '初期値に戻す' },
  paper: { en: 'Paper mode (2005 model)', ja: '論文モード（2005年のモデル）' },
  export: { en: 'Export settings', ja: '設定を書き出す' },
  import: { en: 'Import settings', ja: '設定を読み込む' },
  imported: { en: 'Settings imported from', ja: '設定を読み込みました:' },
  empty: { en: 'empty', ja: '空欄' },
} as const;

function inputFor(spec: ParamSpec, doc: Document): Input {
  if (spec.kind === 'choice') {
    const select = doc.createElement('select');
    for (const c of spec.choices) select.add(new Option(c, c));
    return select;
  }
  const input = doc.createElement('input');
  if (spec.kind === 'boolean') input.type = 'checkbox';
  else if (spec.kind === 'text') input.type = 'text';
  else {
    input.type = 'number';
    input.step = String(spec.step);
    input.min = String(spec.range[0]);
    input.max = String(spec.range[1]);
    if (spec.kind === 'nullable number') input.placeholder = spec.nullMeans.en;
  }
  return input;
}

/** The field's value as the user gave it: an empty number field is null where null is allowed, else "". */
function valueOf(spec: ParamSpec, input: Input): unknown {
  if (input instanceof HTMLInputElement && input.type === 'checkbox') return input.checked;
  const raw = input.value;
  if (spec.kind === 'number' || spec.kind === 'integer' || spec.kind === 'nullable number') {
    if (raw.trim() === '') return spec.kind === 'nullable number' ? null : raw;
    return Number(raw);
  }
  return raw;
}

function fieldRow(spec: ParamSpec, lang: Lang, doc: Document): Field {
  const row = doc.createElement('label');
  row.className = 'field';
  row.dataset.key = spec.key;
  row.title = `${constraintOf(spec)}. ${spec.source}`;
  const name = doc.createElement('span');
  name.className = 'field-name';
  const nullNote = spec.kind === 'nullable number' ? `, ${TEXT.empty[lang]} = ${spec.nullMeans[lang]}` : '';
  name.textContent = spec.unit || nullNote ? `${spec.label[lang]} (${spec.unit}${nullNote})` : spec.label[lang];
  const input = inputFor(spec, doc);
  input.name = spec.key;
  const error = doc.createElement('span');
  error.className = 'field-error';
  error.setAttribute('role', 'alert');
  error.hidden = true;
  row.append(name, input, error);
  return { row, input, error };
}

function button(doc: Document, label: string): HTMLButtonElement {
  const b = doc.createElement('button');
  b.type = 'button';
  b.textContent = label;
  return b;
}

/** Build the form; returns the function that brings its fields up to date with the settings. */
export function buildSettingsForm(form: HTMLFormElement, opts: SettingsFormOptions): () => void {
  const lang = opts.lang ?? 'en';
  const doc = form.ownerDocument;
  form.replaceChildren();
  // Enter in a field must not submit (and reload) the page.
  form.addEventListener('submit', (ev) => ev.preventDefault());
  const fields = new Map<string, Field>();
  const status = doc.createElement('div');
  status.className = 'form-status';
  status.setAttribute('role', 'alert');

  const say = (el: HTMLElement, message: string, isError = true) => {
    el.textContent = message;
    el.hidden = message === '';
    el.classList.toggle('error', isError);
  };
  const clearErrors = () => {
    for (const f of fields.values()) say(f.error, '');
    say(status, '');
  };
  /** Each issue next to the first field it names, else next to `at`, else under the form. */
  const showError = (e: unknown, at?: Field) => {
    const issues = e instanceof SettingsError ? e.issues : [{ keys: [], message: (e as Error).message }];
    const shown = new Map<HTMLElement, string[]>();
    for (const issue of issues) {
      const el = (issue.keys.map((k) => fields.get(k)).find(Boolean) ?? at)?.error ?? status;
      shown.set(el, [...(shown.get(el) ?? []), issue.message]);
    }
    for (const [el, messages] of shown) say(el, messages.join('; '));
  };
  const replaceAll = (settings: Settings, done = '') => {
    try {
      opts.replaceAll(settings);
      clearErrors();
      say(status, done, false);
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
    legend.textContent = group.label[lang];
    fieldset.appendChild(legend);
    for (const spec of specs) {
      const field = fieldRow(spec, lang, doc);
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
  const reset = button(doc, TEXT.reset[lang]);
  reset.addEventListener('click', () => replaceAll({ ...DEFAULT_SETTINGS }));
  // The paper's trigger, fit and single rollout over the current settings, for comparison (PAPER_MODE).
  const paper = button(doc, TEXT.paper[lang]);
  paper.addEventListener('click', () => replaceAll({ ...opts.get(), ...PAPER_MODE }));
  const exportButton = button(doc, TEXT.export[lang]);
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
  importLabel.textContent = TEXT.import[lang];
  const importInput = doc.createElement('input');
  importInput.type = 'file';
  importInput.accept = '.json,application/json';
  importLabel.appendChild(importInput);
  const importFile = async (file: File) => {
    const json = await file.text();
    try {
      replaceAll(importSettings(opts.get(), json), `${TEXT.imported[lang]} ${file.name}`);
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

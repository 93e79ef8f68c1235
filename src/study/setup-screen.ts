// The set-up screen: the design last started (else the paper's) in its fields, kept in localStorage on a start;
// the page's language (the browser's unless one was chosen here), which every screen's static text (data-t) follows.
import { currentLang, LANGS, onLangChange, resolveLang, setLang, tr, type Lang } from '../i18n/lang';
import { OCCLUSION_CHOICES, PAPER_DESIGN, validateDesign, type Condition, type StudyDesign } from './design';
import { STUDY_TEXT, type StudyKey } from './strings';
import { el, input, showScreen } from './study-dom';
import { breakByPhrase } from '../ui/line-breaks';

/** The design the set-up screen shows first (the last one started, else the paper's). */
const DESIGN_KEY = 'rvh-study-design';

/** The set-up checkbox of a share of the punch shown (study.html: occ-60, occ-80, occ-100). */
const occlusionId = (share: number) => `occ-${Math.round(share * 100)}`;
const langSelect = () => el('lang') as HTMLSelectElement;

/** The design last started, its participant left empty; its language the one chosen then, else the browser's. */
export function loadDesign(): StudyDesign {
  try {
    const stored = JSON.parse(localStorage.getItem(DESIGN_KEY) ?? 'null') as Partial<StudyDesign> | null;
    const chosen = stored?.lang !== undefined && LANGS.includes(stored.lang) ? stored.lang : 'auto';
    const lang = resolveLang(chosen, navigator.languages);
    const d = { ...PAPER_DESIGN, ...stored, participant: 'x', lang };
    return validateDesign(d).length ? { ...PAPER_DESIGN, lang } : { ...d, participant: '' };
  } catch {
    return { ...PAPER_DESIGN, lang: resolveLang('auto', navigator.languages) };
  }
}

/** Show the page in `lang`, and in every language chosen later. */
export function useStudyLanguage(lang: Lang): void {
  // page-text.ts (loaded with the engine) titles a page as the main page on a change; this page keeps its own.
  const title = document.title;
  const show = (l: Lang) => {
    document.documentElement.lang = l;
    document.title = title;
    for (const node of document.querySelectorAll<HTMLElement>('[data-t]')) {
      node.textContent = tr(STUDY_TEXT[node.dataset.t as StudyKey], l);
      breakByPhrase(node, l);
    }
  };
  onLangChange(show);
  if (lang === currentLang()) show(lang);
  else setLang(lang);
}

export interface SetupActions {
  /** A valid design was submitted (and saved). */
  start: (design: StudyDesign) => void;
  results: () => void;
}

/** Show the set-up screen with a design in its fields. */
export function showSetup(d: StudyDesign, actions: SetupActions): void {
  input('participant').value = '';
  langSelect().value = currentLang();
  input('seed').value = String(d.seed);
  input('clips').value = String(d.clipsPerCondition);
  input('cond-reaction').checked = d.conditions.includes('reaction');
  input('cond-none').checked = d.conditions.includes('none');
  for (const o of OCCLUSION_CHOICES) input(occlusionId(o)).checked = d.occlusions.includes(o);
  input('confidence').checked = d.confidence;
  input('training').value = String(d.training);
  langSelect().onchange = () => setLang(langSelect().value as Lang);
  (el('setup-form') as HTMLFormElement).onsubmit = (ev) => {
    ev.preventDefault();
    const design = readDesign();
    const issues = validateDesign(design);
    el('setup-error').textContent = issues.map((i) => tr(i.message)).join(' ');
    if (issues.length) return;
    localStorage.setItem(DESIGN_KEY, JSON.stringify({ ...design, participant: '' }));
    actions.start(design);
  };
  el('show-results').onclick = actions.results;
  showScreen('setup');
}

function readDesign(): StudyDesign {
  const num = (id: string) => Number(input(id).value);
  const checked = (id: string) => input(id).checked;
  return {
    participant: input('participant').value.trim(),
    lang: currentLang(),
    seed: num('seed'),
    clipsPerCondition: num('clips'),
    conditions: (['reaction', 'none'] as Condition[]).filter((c) => checked(`cond-${c}`)),
    occlusions: OCCLUSION_CHOICES.filter((o) => checked(occlusionId(o))),
    confidence: checked('confidence'),
    training: num('training'),
  };
}

// The legibility study page (study.html, paper 4.3): set-up, clips recorded from real Sim α runs, trials replayed
// with the avatar hidden, answers kept in IndexedDB, results beside the paper's Fig. 17 and 18, export and import,
// and the automated observer. window.study is its automation hook for the e2e tests.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { SimAlpha } from '../game/sim-alpha';
import { DEFAULT_SCENE } from '../body/mjcf';
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import { LocalPredictor } from '../mind/predictor';
import type { Mujoco } from '../physics/load-mujoco';
import { loadEngineWithProgress } from '../ui/load-engine';
import { avatarEye } from '../render/eye';
import { View } from '../render/view';
import { loadingDone, loadingProgress } from '../ui/messages';
import {
  OCCLUSION_CHOICES,
  PAPER_DESIGN,
  trialList,
  validateDesign,
  type Condition,
  type StudyDesign,
  type Trial,
} from './design';
import { clipId as recordingId, shownUntilS } from './clip';
import { leaveOneOut, OBSERVER_WINDOWS, type ObserverWindow } from './observer';
import { PAPER_RESULTS } from './paper-results';
import { recordClip, type RecordedClip } from './record';
import { REGIONS, type Region } from './regions';
import {
  accuracy,
  aggregate,
  answerTo,
  confusionMatrix,
  fromCsv,
  fromJson,
  select,
  studyExport,
  toCsv,
  toJson,
  CONFIDENCE_LEVELS,
  type Answer,
} from './results';
import { StudyStore } from './store';
import { LANGS, t, type Lang, type StringKey, type StringParams } from './strings';

/** The clips' format; a change makes every browser record them afresh. */
const CLIP_FORMAT = 'clip-v2';
/** The design the set-up screen shows first (the last one started, else the paper's). */
const DESIGN_KEY = 'rvh-study-design';

/** The set-up checkbox of a share of the punch shown (study.html: occ-60, occ-80, occ-100). */
const occlusionId = (share: number) => `occ-${Math.round(share * 100)}`;
const el = (id: string): HTMLElement => document.getElementById(id) as HTMLElement;
const input = (id: string) => el(id) as HTMLInputElement;

/** A clip's seed depends on the attack, the condition and the repetition only: every participant sees the same. */
const clipSeed = (trial: Trial) =>
  1 +
  97 * REGIONS.indexOf(trial.attack.region) +
  (trial.attack.arm === 'left' ? 0 : 43) +
  1009 * trial.variation +
  (trial.condition === 'reaction' ? 0 : 500_000);
const clipId = (trial: Trial) => `${CLIP_FORMAT}/${recordingId(trial.attack, trial.condition, trial.variation)}`;

class StudyPage {
  lang: Lang;
  private view: View;
  private clips = new Map<string, RecordedClip>();
  /** Set while a trial waits for its answer (or confidence). */
  private pendingKey: ((key: string) => void) | undefined;

  constructor(
    private readonly mj: Mujoco,
    private readonly store: StudyStore,
  ) {
    const saved = loadDesign();
    this.lang = saved.lang;
    const stage = new SimAlpha(mj, DEFAULT_SCENE);
    this.view = new View(el('view') as HTMLCanvasElement, {
      shadows: false,
      camera: 'user',
      screen: { widthM: 1.6, heightM: 1.2, bottomM: 0.5, distanceM: 1.2 },
      showAvatar: false,
    });
    this.view.build(stage.sim, avatarEye(stage.bodyPos('avatar', 'head'), 'user'), stage.bodyPos('vh', 'chest'));
    this.view.update(stage.sim);
    stage.dispose();
    this.fillSetup(saved);
    window.addEventListener('keydown', (ev) => this.pendingKey?.(ev.key));
    window.addEventListener('resize', () => this.view.render());
  }

  text(key: StringKey, params?: StringParams): string {
    return t(this.lang, key, params);
  }

  /** Every element with data-t gets its text in the current language. */
  translate(): void {
    document.documentElement.lang = this.lang;
    for (const node of document.querySelectorAll<HTMLElement>('[data-t]'))
      node.textContent = this.text(node.dataset.t as StringKey);
  }

  private fillSetup(d: StudyDesign): void {
    input('participant').value = '';
    (el('lang') as HTMLSelectElement).value = d.lang;
    input('seed').value = String(d.seed);
    input('clips').value = String(d.clipsPerCondition);
    input('cond-reaction').checked = d.conditions.includes('reaction');
    input('cond-none').checked = d.conditions.includes('none');
    for (const o of OCCLUSION_CHOICES) input(occlusionId(o)).checked = d.occlusions.includes(o);
    input('confidence').checked = d.confidence;
    input('training').value = String(d.training);
    (el('lang') as HTMLSelectElement).onchange = () => {
      this.lang = (el('lang') as HTMLSelectElement).value as Lang;
      this.translate();
    };
    (el('setup-form') as HTMLFormElement).onsubmit = (ev) => {
      ev.preventDefault();
      void this.start();
    };
    el('show-results').onclick = () => void this.showResults();
    this.translate();
    this.show('setup');
  }

  private readDesign(): StudyDesign {
    const num = (id: string) => Number(input(id).value);
    const checked = (id: string) => input(id).checked;
    return {
      participant: input('participant').value.trim(),
      lang: this.lang,
      seed: num('seed'),
      clipsPerCondition: num('clips'),
      conditions: (['reaction', 'none'] as Condition[]).filter((c) => checked(`cond-${c}`)),
      occlusions: OCCLUSION_CHOICES.filter((o) => checked(occlusionId(o))),
      confidence: checked('confidence'),
      training: num('training'),
    };
  }

  private show(screen: 'setup' | 'trial' | 'results' | 'none'): void {
    for (const id of ['setup', 'trial', 'results']) el(id).hidden = id !== screen;
  }

  private async start(): Promise<void> {
    const design = this.readDesign();
    const issues = validateDesign(design);
    el('setup-error').textContent = issues.map((i) => this.text(i.key, i.params)).join(' ');
    if (issues.length) return;
    localStorage.setItem(DESIGN_KEY, JSON.stringify({ ...design, participant: '' }));
    const trials = trialList(design);
    this.show('none');
    try {
      await this.recordClips(trials);
    } catch (e) {
      el('error').textContent = this.text('error.clips', { reason: (e as Error).message });
      el('error').hidden = false;
      return;
    }
    for (const trial of trials) {
      const answer = await this.runTrial(design, trial, trials.length);
      try {
        await this.store.addAnswers([answer]);
      } catch (e) {
        el('feedback').textContent = this.text('error.storage', { reason: (e as Error).message });
      }
    }
    await this.showResults(this.text('study.done'));
  }

  /** Every clip the trials need: from the browser's store, else recorded now (seeded, manual clock). */
  private async recordClips(trials: readonly Trial[]): Promise<void> {
    const needed = [...new Map(trials.map((tr) => [clipId(tr), tr])).values()];
    const predictor = new LocalPredictor(this.mj, {
      ...DEFAULT_SCENE,
      timestepS: DEFAULT_MIND_PARAMS.simBetaTimestepS,
    });
    try {
      for (const [i, trial] of needed.entries()) {
        const id = clipId(trial);
        loadingProgress(this.text('setup.recording', { done: i, total: needed.length }), i / needed.length);
        let clip = this.clips.get(id) ?? (await this.store.clip(id));
        if (!clip) {
          // Let the progress bar draw before the (synchronous) recording.
          await new Promise((r) => setTimeout(r, 0));
          clip = recordClip(this.mj, predictor, {
            id,
            attack: trial.attack,
            condition: trial.condition,
            seed: clipSeed(trial),
          });
          await this.store.putClip(id, clip);
        }
        this.clips.set(id, clip);
      }
    } finally {
      predictor.dispose();
      loadingDone();
    }
  }

  private clipOf(trial: Trial): RecordedClip {
    const clip = this.clips.get(clipId(trial));
    if (!clip) throw new Error(`clip ${clipId(trial)} was not recorded`);
    return clip;
  }

  /** Play a clip once, in real time, up to the trial's share of the punch. */
  private play(clip: RecordedClip, occlusion: number): Promise<void> {
    const endS = shownUntilS(clip, occlusion);
    const last = clip.frames.reduce((n, f, i) => (f.t <= endS ? i : n), 0);
    return new Promise((resolve) => {
      const t0 = performance.now();
      const draw = () => {
        const i = Math.min(last, Math.floor((performance.now() - t0) / 1000 / clip.dtS));
        this.poseFrame(clip, i);
        this.view.render();
        if (i < last) requestAnimationFrame(draw);
        else resolve();
      };
      requestAnimationFrame(draw);
    });
  }

  poseFrame(clip: RecordedClip, i: number): void {
    this.view.setGaze(clip.geomFrames[i].gaze);
    this.view.poseGeoms(clip.geomIds, clip.geomFrames[i].xpos, clip.geomFrames[i].xmat);
  }

  answersForTest(): Promise<Answer[]> {
    return this.store.answers();
  }

  clipCount(): number {
    return this.clips.size;
  }

  replayCheck(clipIndex: number): { frames: number; maxDifference: number; avatarMeshesDrawn: number } {
    const clip = [...this.clips.values()][clipIndex];
    if (!clip) throw new Error(`no clip ${clipIndex}: ${this.clips.size} recorded`);
    let maxDifference = 0;
    clip.geomFrames.forEach((frame, i) => {
      this.poseFrame(clip, i);
      this.view.render();
      maxDifference = Math.max(maxDifference, this.view.drawnDistance(clip.geomIds, frame.xpos));
    });
    return { frames: clip.geomFrames.length, maxDifference, avatarMeshesDrawn: this.view.visibleMeshes('avatar') };
  }

  private async runTrial(design: StudyDesign, trial: Trial, total: number): Promise<Answer> {
    const clip = this.clipOf(trial);
    this.show('trial');
    const practice = trial.training ? `${this.text('trial.practice')} · ` : '';
    el('trial-count').textContent = practice + this.text('trial.progress', { n: trial.index + 1, total });
    el('feedback').textContent = '';
    el('feedback').className = '';
    el('confidence-row').hidden = true;
    const buttons = this.answerButtons();
    buttons.forEach((b) => (b.disabled = true));
    await this.play(clip, trial.occlusion);
    buttons.forEach((b) => (b.disabled = false));
    const shownMs = performance.now();
    const answer = await this.choose(
      buttons,
      REGIONS.map((_, i) => String(i + 1)),
    );
    const responseMs = performance.now() - shownMs;
    buttons.forEach((b) => (b.disabled = true));
    let confidence: number | undefined;
    if (design.confidence) {
      el('confidence-row').hidden = false;
      const levels = this.confidenceButtons();
      confidence = CONFIDENCE_LEVELS[Number(await this.choose(levels, CONFIDENCE_LEVELS.map(String)))];
    }
    const region = REGIONS[Number(answer)];
    if (trial.training) {
      const right = region === trial.attack.region;
      el('feedback').className = right ? 'correct' : 'wrong';
      el('feedback').textContent = right
        ? this.text('feedback.correct')
        : this.text('feedback.incorrect', { region: this.text(`region.${trial.attack.region}`) });
      await new Promise((r) => setTimeout(r, 1200));
    }
    return answerTo(trial, { participant: design.participant, answer: region, responseMs, confidence });
  }

  /** Resolves with the index of the button clicked or of the key pressed. */
  private choose(buttons: HTMLButtonElement[], keys: string[]): Promise<string> {
    return new Promise((resolve) => {
      const pick = (i: number) => {
        this.pendingKey = undefined;
        buttons.forEach((b) => (b.onclick = null));
        resolve(String(i));
      };
      buttons.forEach((b, i) => (b.onclick = () => pick(i)));
      this.pendingKey = (key) => {
        const i = keys.indexOf(key);
        if (i >= 0) pick(i);
      };
    });
  }

  private answerButtons(): HTMLButtonElement[] {
    const box = el('answers');
    box.replaceChildren(
      ...REGIONS.map((r, i) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.dataset.region = r;
        b.append(regionPicture(r), textSpan(this.text(`region.${r}`)), keyHint(String(i + 1)));
        return b;
      }),
    );
    return [...box.querySelectorAll('button')];
  }

  private confidenceButtons(): HTMLButtonElement[] {
    const box = el('confidence-buttons');
    box.replaceChildren(
      ...CONFIDENCE_LEVELS.map((level) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.append(textSpan(this.text(`confidence.${level}` as StringKey)), keyHint(String(level)));
        return b;
      }),
    );
    return [...box.querySelectorAll('button')];
  }

  async showResults(message = ''): Promise<void> {
    const answers = select(await this.store.answers(), { training: false });
    const box = el('matrices');
    box.replaceChildren();
    if (!answers.length) box.append(textSpan(this.text('results.noAnswers')));
    const participants = new Set(answers.map((a) => a.participant)).size;
    if (answers.length) box.append(paragraph(this.text('results.participants', { count: participants })));
    for (const condition of ['reaction', 'none'] as Condition[]) {
      for (const occlusion of [...new Set(answers.map((a) => a.occlusion))].sort()) {
        const mine = select(answers, { condition, occlusion });
        if (!mine.length) continue;
        const section = document.createElement('div');
        section.className = 'matrices';
        const heading = this.text(condition === 'reaction' ? 'results.withReaction' : 'results.withoutReaction');
        const occ =
          occlusion < 1 ? ` · ${this.text('results.occlusion', { percent: Math.round(occlusion * 100) })}` : '';
        section.append(
          this.matrixBlock(`${heading}${occ}`, confusionMatrix(mine).shares, accuracy(mine), condition, occlusion),
        );
        if (occlusion === 1) {
          const paper = PAPER_RESULTS[condition];
          const title = this.text('results.paper', { figure: paper.figure });
          section.append(this.matrixBlock(title, paper.shares, paper.accuracy, condition, occlusion, 'paper'));
        }
        box.append(section);
      }
    }
    el('results-message').textContent = message;
    el('export-csv').onclick = () => download('rvh-study.csv', toCsv(answers), 'text/csv');
    el('export-json').onclick = () => download('rvh-study.json', toJson(studyExport(answers)), 'application/json');
    input('import').onchange = (ev) => void this.importFiles(ev.target as HTMLInputElement);
    el('clear').onclick = () => void this.clear(answers.length);
    el('back').onclick = () => this.fillSetup(loadDesign());
    el('run-observer').onclick = () => this.runObserver();
    this.translate();
    this.show('results');
  }

  private matrixBlock(
    title: string,
    shares: readonly (readonly number[])[],
    acc: number,
    condition: Condition,
    occlusion: number,
    kind: 'ours' | 'paper' | 'observer' = 'ours',
  ): HTMLElement {
    const block = document.createElement('div');
    const table = document.createElement('table');
    table.className = 'confusion';
    table.dataset.condition = condition;
    table.dataset.occlusion = String(occlusion);
    table.dataset.kind = kind;
    const head = table.createTHead().insertRow();
    head.append(cell('th', `${this.text('results.attacked')} \\ ${this.text('results.answered')}`));
    for (const r of REGIONS) head.append(cell('th', this.text(`region.${r}`)));
    const body = table.createTBody();
    shares.forEach((row, i) => {
      const tr = body.insertRow();
      tr.append(cell('th', this.text(`region.${REGIONS[i]}`)));
      for (const v of row) {
        const td = cell('td', v.toFixed(3));
        // Heat map: the share as the cell's warmth.
        td.style.background = `rgba(224, 80, 48, ${(0.1 + 0.8 * v).toFixed(3)})`;
        tr.append(td);
      }
    });
    block.append(paragraph(title, 'bold'), table, paragraph(this.text('results.accuracy', { value: acc.toFixed(3) })));
    return block;
  }

  private async importFiles(input: HTMLInputElement): Promise<void> {
    const messages: string[] = [];
    for (const file of input.files ?? []) {
      try {
        const text = await file.text();
        const incoming = file.name.endsWith('.csv') ? studyExport(fromCsv(text)) : fromJson(text);
        const have = studyExport(await this.store.answers());
        const merged = aggregate([have, incoming]);
        const added = merged.answers.slice(have.answers.length);
        await this.store.addAnswers(added);
        messages.push(this.text('results.imported', { added: added.length, duplicates: merged.duplicates }));
      } catch (e) {
        messages.push(this.text('error.import', { file: file.name, reason: (e as Error).message }));
      }
    }
    input.value = '';
    await this.showResults(messages.join(' '));
  }

  private async clear(count: number): Promise<void> {
    if (!confirm(this.text('results.clearConfirm', { count }))) return;
    await this.store.clearAnswers();
    await this.showResults();
  }

  /** Leave-one-out over the clips recorded in this browser session, per condition, both windows. */
  private runObserver(): void {
    const box = el('observer');
    box.replaceChildren(paragraph(this.text('observer.title'), 'bold'));
    const clips = [...this.clips.values()];
    box.append(paragraph(this.text('observer.method', { clips: clips.length })));
    const label: Record<ObserverWindow, StringKey> = {
      whole: 'observer.whole',
      anticipation: 'observer.anticipation',
      'before contact': 'observer.beforeContact',
    };
    for (const window of OBSERVER_WINDOWS) {
      const usable = clips.filter((c) => clips.filter((d) => d.condition === c.condition).length >= 2);
      for (const r of leaveOneOut(usable, window)) {
        const which = this.text(label[window]);
        const title = `${which} · ${this.text(r.condition === 'reaction' ? 'results.withReaction' : 'results.withoutReaction')}`;
        box.append(this.matrixBlock(title, r.matrix.shares, r.accuracy, r.condition, 1, 'observer'));
      }
    }
  }
}

function loadDesign(): StudyDesign {
  try {
    const stored = JSON.parse(localStorage.getItem(DESIGN_KEY) ?? 'null') as Partial<StudyDesign> | null;
    const d = { ...PAPER_DESIGN, ...stored, participant: 'x' };
    const lang = LANGS.includes(d.lang) ? d.lang : navigator.language.startsWith('ja') ? 'ja' : 'en';
    return validateDesign({ ...d, lang }).length ? { ...PAPER_DESIGN, lang } : { ...d, lang, participant: '' };
  } catch {
    return { ...PAPER_DESIGN };
  }
}

function cell(tag: 'th' | 'td', text: string): HTMLElement {
  const c = document.createElement(tag);
  c.textContent = text;
  return c;
}
function textSpan(text: string): HTMLElement {
  const s = document.createElement('span');
  s.textContent = text;
  return s;
}
/** A paragraph of text; bold for a heading. */
function paragraph(text: string, style: 'plain' | 'bold' = 'plain'): HTMLElement {
  const p = document.createElement('p');
  if (style === 'bold') p.style.fontWeight = '600';
  p.textContent = text;
  return p;
}
function keyHint(key: string): HTMLElement {
  const k = document.createElement('kbd');
  k.textContent = key;
  return k;
}

/**
 * A small figure seen from the front, with the region filled: the VH's left is the viewer's right, so the picture
 * says which side is meant whatever the word "left" means to the participant.
 */
function regionPicture(r: Region): SVGSVGElement {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 48 64');
  const shape = (tag: string, attrs: Record<string, string>) => {
    const e = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    svg.append(e);
  };
  shape('ellipse', { cx: '24', cy: '14', rx: '9', ry: '11', fill: '#555' });
  shape('rect', { x: '10', y: '28', width: '28', height: '30', rx: '6', fill: '#555' });
  const viewerRight = r.endsWith('left');
  const x = viewerRight ? 24 : 0;
  const clip = r.startsWith('head') ? { y: '2', height: '24' } : { y: '28', height: '30' };
  shape('rect', { x: String(x), width: '24', ...clip, fill: '#e05030', opacity: '0.85' });
  return svg;
}

function download(name: string, text: string, type: string): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

export interface StudyApi {
  ready: Promise<void>;
  answers(): Promise<Answer[]>;
  /**
   * Replay a recorded clip frame by frame (as a trial does, without the clock): the largest distance between a
   * drawn VH mesh and its recorded geom position (m), and how many avatar meshes were drawn.
   */
  replayCheck(clipIndex: number): { frames: number; maxDifference: number; avatarMeshesDrawn: number };
  clipCount(): number;
}

declare global {
  interface Window {
    study: StudyApi;
  }
}

let page: StudyPage | undefined;
const ready = (async () => {
  const mj = await loadEngineWithProgress(wasmUrl);
  const store = await StudyStore.open();
  page = new StudyPage(mj, store);
  loadingDone();
})();
ready.catch((e: unknown) => {
  el('error').textContent = `The study could not start: ${(e as Error).message}`;
  el('error').hidden = false;
});

const need = (): StudyPage => {
  if (!page) throw new Error('the study is not ready yet: await study.ready');
  return page;
};
window.study = {
  ready,
  answers: () => need().answersForTest(),
  replayCheck: (i) => need().replayCheck(i),
  clipCount: () => need().clipCount(),
};

// The results screen: every stored answer as confusion matrices and accuracy per condition and share shown, beside
// the paper's Fig. 17 and 18; export (CSV, JSON), import and merge, clearing, and the automated observer.
import type { Condition } from './design';
import { leaveOneOut, OBSERVER_WINDOWS, type ObserverWindow } from './observer';
import { PAPER_RESULTS } from './paper-results';
import type { RecordedClip } from './record';
import { REGIONS } from './regions';
import { accuracy, aggregate, confusionMatrix, fromCsv, fromJson, select, studyExport, toCsv, toJson } from './results';
import type { StudyStore } from './store';
import { say, type StudyKey } from './strings';
import { el, input, paragraph, showScreen, textSpan } from './study-dom';

const OBSERVER_WINDOW_TEXT = {
  whole: 'observer.whole',
  anticipation: 'observer.anticipation',
  'before contact': 'observer.beforeContact',
} as const satisfies Record<ObserverWindow, StudyKey>;

const conditionText = (condition: Condition): string =>
  say(condition === 'reaction' ? 'results.withReaction' : 'results.withoutReaction');

export class ResultsScreen {
  constructor(
    private readonly store: StudyStore,
    /** The clips recorded in this browser session: the observer's data. */
    private readonly clips: () => readonly RecordedClip[],
    /** Back to the set-up screen. */
    private readonly back: () => void,
  ) {}

  /** Show the stored answers (the practice block's left out), with a message under the buttons. */
  async show(message = ''): Promise<void> {
    const answers = select(await this.store.answers(), { training: false });
    const box = el('matrices');
    box.replaceChildren();
    if (!answers.length) box.append(textSpan(say('results.noAnswers')));
    const participants = new Set(answers.map((a) => a.participant)).size;
    if (answers.length) box.append(paragraph(say('results.participants', { count: participants })));
    for (const condition of ['reaction', 'none'] as Condition[]) {
      for (const occlusion of [...new Set(answers.map((a) => a.occlusion))].sort()) {
        const mine = select(answers, { condition, occlusion });
        if (!mine.length) continue;
        const section = document.createElement('div');
        section.className = 'matrices';
        const occ = occlusion < 1 ? ` · ${say('results.occlusion', { percent: Math.round(occlusion * 100) })}` : '';
        const matrix = confusionMatrix(mine);
        section.append(
          matrixBlock(
            `${conditionText(condition)}${occ}`,
            matrix.shares,
            accuracy(mine),
            condition,
            occlusion,
            'ours',
            matrix.answersPerRow,
          ),
        );
        if (occlusion === 1) {
          const paper = PAPER_RESULTS[condition];
          const title = say('results.paper', { figure: paper.figure });
          section.append(matrixBlock(title, paper.shares, paper.accuracy, condition, occlusion, 'paper'));
        }
        box.append(section);
      }
    }
    el('results-message').textContent = message;
    el('export-csv').onclick = () => download('rvh-study.csv', toCsv(answers), 'text/csv');
    el('export-json').onclick = () => download('rvh-study.json', toJson(studyExport(answers)), 'application/json');
    input('import').onchange = (ev) => void this.importFiles(ev.target as HTMLInputElement);
    el('clear').onclick = () => void this.clear(answers.length);
    el('back').onclick = this.back;
    el('run-observer').onclick = () => this.runObserver();
    showScreen('results');
  }

  private async importFiles(files: HTMLInputElement): Promise<void> {
    const messages: string[] = [];
    for (const file of files.files ?? []) {
      try {
        const text = await file.text();
        const incoming = file.name.endsWith('.csv') ? studyExport(fromCsv(text)) : fromJson(text);
        const have = studyExport(await this.store.answers());
        const merged = aggregate([have, incoming]);
        const added = merged.answers.slice(have.answers.length);
        await this.store.addAnswers(added);
        messages.push(say('results.imported', { added: added.length, duplicates: merged.duplicates }));
      } catch (e) {
        messages.push(say('error.import', { file: file.name, reason: (e as Error).message }));
      }
    }
    files.value = '';
    await this.show(messages.join(' '));
  }

  private async clear(count: number): Promise<void> {
    if (!confirm(say('results.clearConfirm', { count }))) return;
    await this.store.clearAnswers();
    await this.show();
  }

  /** Leave-one-out over the clips recorded in this browser session, per condition, every window. */
  private runObserver(): void {
    const box = el('observer');
    box.replaceChildren(paragraph(say('observer.title'), 'bold'));
    const clips = this.clips();
    box.append(paragraph(say('observer.method', { clips: clips.length })));
    for (const window of OBSERVER_WINDOWS) {
      const usable = clips.filter((c) => clips.filter((d) => d.condition === c.condition).length >= 2);
      for (const r of leaveOneOut(usable, window)) {
        const title = `${say(OBSERVER_WINDOW_TEXT[window])} · ${conditionText(r.condition)}`;
        const m = r.matrix;
        box.append(matrixBlock(title, m.shares, r.accuracy, r.condition, 1, 'observer', m.answersPerRow));
      }
    }
  }
}

/** A confusion matrix as a table coloured by share, under its title and over its accuracy. */
function matrixBlock(
  title: string,
  shares: readonly (readonly number[])[],
  acc: number,
  condition: Condition,
  occlusion: number,
  kind: 'ours' | 'paper' | 'observer' = 'ours',
  /** The answers per attacked region, where known: a row with none is left empty (a share of nothing is no 0.000). */
  answersPerRow?: readonly number[],
): HTMLElement {
  const block = document.createElement('div');
  const table = document.createElement('table');
  table.className = 'confusion';
  table.dataset.condition = condition;
  table.dataset.occlusion = String(occlusion);
  table.dataset.kind = kind;
  const regionText = REGIONS.map((r) => say(`region.${r}`));
  const head = table.createTHead().insertRow();
  head.append(cell('th', `${say('results.attacked')} \\ ${say('results.answered')}`));
  for (const text of regionText) head.append(cell('th', text));
  const body = table.createTBody();
  shares.forEach((row, i) => {
    const line = body.insertRow();
    line.append(cell('th', regionText[i]));
    const answered = (answersPerRow?.[i] ?? 1) > 0;
    for (const v of row) {
      const td = cell('td', answered ? v.toFixed(3) : '');
      // Heat map: the share as the cell's warmth.
      if (answered) td.style.background = `rgba(224, 80, 48, ${(0.1 + 0.8 * v).toFixed(3)})`;
      line.append(td);
    }
  });
  block.append(paragraph(title, 'bold'), table, paragraph(say('results.accuracy', { value: acc.toFixed(3) })));
  return block;
}

function cell(tag: 'th' | 'td', text: string): HTMLElement {
  const c = document.createElement(tag);
  c.textContent = text;
  return c;
}

function download(name: string, text: string, type: string): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// The legibility study page (study.html, paper 4.3): set-up, clips recorded from real Sim α runs, trials replayed
// with the avatar hidden, answers kept in IndexedDB, results beside the paper's Fig. 17 and 18, export and import,
// and the automated observer. window.study is its automation hook for the e2e tests.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import type { Mujoco } from '../physics/load-mujoco';
import { loadEngineWithProgress } from '../ui/load-engine';
import { loadingDone } from '../ui/messages';
import { ClipLibrary } from './clip-library';
import { ClipPlayer, type ReplayCheck } from './clip-player';
import { trialList, type StudyDesign } from './design';
import type { Answer } from './results';
import { ResultsScreen } from './results-screen';
import { loadDesign, showSetup, useStudyLanguage } from './setup-screen';
import { StudyStore } from './store';
import { say } from './strings';
import { el, showScreen } from './study-dom';
import { TrialScreen } from './trial-screen';

/** The screens in turn: set-up, the session's trials (its clips recorded first), results. */
class StudyPage {
  private readonly clips: ClipLibrary;
  private readonly player: ClipPlayer;
  private readonly trials: TrialScreen;
  private readonly results: ResultsScreen;

  constructor(
    mj: Mujoco,
    private readonly store: StudyStore,
  ) {
    this.clips = new ClipLibrary(mj, store);
    this.player = new ClipPlayer(mj);
    this.trials = new TrialScreen(this.player);
    this.results = new ResultsScreen(
      store,
      () => this.clips.all(),
      () => this.setup(),
    );
    this.setup();
  }

  private setup(): void {
    showSetup(loadDesign(), { start: (d) => void this.run(d), results: () => void this.results.show() });
  }

  /** Record the clips the design needs, run its trials (each answer saved at once), then show the results. */
  private async run(design: StudyDesign): Promise<void> {
    const trials = trialList(design);
    showScreen('none');
    try {
      await this.clips.record(trials);
    } catch (e) {
      el('error').textContent = say('error.clips', { reason: (e as Error).message });
      el('error').hidden = false;
      return;
    }
    for (const [done, trial] of trials.entries()) {
      const answer = await this.trials.run(design, trial, this.clips.of(trial), trials.length);
      if (!answer) {
        await this.results.show(say('study.stopped', { n: done, total: trials.length }));
        return;
      }
      try {
        await this.store.addAnswers([answer]);
      } catch (e) {
        el('feedback').textContent = say('error.storage', { reason: (e as Error).message });
      }
    }
    await this.results.show(say('study.done'));
  }

  answers(): Promise<Answer[]> {
    return this.store.answers();
  }

  clipCount(): number {
    return this.clips.all().length;
  }

  replayCheck(clipIndex: number): ReplayCheck {
    const clips = this.clips.all();
    const clip = clips[clipIndex];
    if (!clip) throw new Error(`no clip ${clipIndex}: ${clips.length} recorded`);
    return this.player.replayCheck(clip);
  }
}

export interface StudyApi {
  ready: Promise<void>;
  answers(): Promise<Answer[]>;
  /**
   * Replay a recorded clip frame by frame (as a trial does, without the clock): the largest distance between a
   * drawn VH mesh and its recorded geom position (m), and how many avatar meshes were drawn.
   */
  replayCheck(clipIndex: number): ReplayCheck;
  clipCount(): number;
}

declare global {
  interface Window {
    study: StudyApi;
  }
}

// The language first, as the main page does, so the loading screen speaks it too.
useStudyLanguage(loadDesign().lang);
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
  answers: () => need().answers(),
  replayCheck: (i) => need().replayCheck(i),
  clipCount: () => need().clipCount(),
};

// A trial: its clip played once, then the region answered by button or key 1–4 (each button with a picture of the
// region), a confidence rating when the design asks, and feedback in the practice block.
import { tr } from '../i18n/lang';
import type { ClipPlayer } from './clip-player';
import type { StudyDesign, Trial } from './design';
import type { RecordedClip } from './record';
import { REGIONS, type Region } from './regions';
import { answerTo, CONFIDENCE_LEVELS, type Answer } from './results';
import { say, STUDY_TEXT, type StudyKey } from './strings';
import { el, showScreen, textSpan } from './study-dom';

/** How long a practice trial's feedback shows before the next trial, ms. */
const FEEDBACK_MS = 1200;

export class TrialScreen {
  /** Set while a trial waits for its answer (or confidence). */
  private pendingKey: ((key: string) => void) | undefined;
  /** Ends the wait for an answer without one (the session stopped). */
  private cancelChoice: (() => void) | undefined;
  private stopped = false;

  constructor(private readonly player: ClipPlayer) {
    window.addEventListener('keydown', (ev) => this.pendingKey?.(ev.key));
  }

  /**
   * Show the trial (one of `total` in the session), play its clip once and wait for the answer; undefined if the
   * session is stopped first (the stop button), the trial unanswered.
   */
  async run(design: StudyDesign, trial: Trial, clip: RecordedClip, total: number): Promise<Answer | undefined> {
    showScreen('trial');
    this.stopped = false;
    el('stop-session').onclick = () => {
      this.stopped = true;
      this.player.stop();
      this.cancelChoice?.();
    };
    const practice = trial.training ? `${say('trial.practice')} · ` : '';
    el('trial-count').textContent = practice + say('trial.progress', { n: trial.index + 1, total });
    el('feedback').textContent = '';
    el('feedback').className = '';
    el('confidence-row').hidden = true;
    const buttons = this.answerButtons();
    buttons.forEach((b) => (b.disabled = true));
    await this.player.play(clip, trial.occlusion);
    if (this.stopped) return undefined;
    buttons.forEach((b) => (b.disabled = false));
    const shownMs = performance.now();
    const answer = await this.choose(
      buttons,
      REGIONS.map((_, i) => String(i + 1)),
    );
    const responseMs = performance.now() - shownMs;
    buttons.forEach((b) => (b.disabled = true));
    if (answer === undefined) return undefined;
    let confidence: number | undefined;
    if (design.confidence) {
      el('confidence-row').hidden = false;
      const levels = this.confidenceButtons();
      const level = await this.choose(levels, CONFIDENCE_LEVELS.map(String));
      if (level === undefined) return undefined;
      confidence = CONFIDENCE_LEVELS[Number(level)];
    }
    const region = REGIONS[Number(answer)];
    if (trial.training) {
      const right = region === trial.attack.region;
      el('feedback').className = right ? 'correct' : 'wrong';
      el('feedback').textContent = right
        ? say('feedback.correct')
        : say('feedback.incorrect', { region: STUDY_TEXT[`region.${trial.attack.region}`] });
      await new Promise((r) => setTimeout(r, FEEDBACK_MS));
    }
    return answerTo(trial, { participant: design.participant, answer: region, responseMs, confidence });
  }

  /** Resolves with the index of the button clicked or of the key pressed; undefined if the session stops. */
  private choose(buttons: HTMLButtonElement[], keys: string[]): Promise<string | undefined> {
    return new Promise((resolve) => {
      const end = (choice: string | undefined) => {
        this.pendingKey = undefined;
        this.cancelChoice = undefined;
        buttons.forEach((b) => (b.onclick = null));
        resolve(choice);
      };
      const pick = (i: number) => end(String(i));
      this.cancelChoice = () => end(undefined);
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
        b.append(regionPicture(r), textSpan(say(`region.${r}`)), keyHint(String(i + 1)));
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
        b.append(textSpan(tr(STUDY_TEXT[`confidence.${level}` as StudyKey])), keyHint(String(level)));
        return b;
      }),
    );
    return [...box.querySelectorAll('button')];
  }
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

// The clips a session's trials need: from this browser's store, else recorded now (real Sim α runs, seeded, under
// the manual clock) and stored; kept in memory for the trials, the replay check and the automated observer.
import { DEFAULT_SCENE } from '../body/mjcf';
import { fill } from '../i18n/catalog';
import { LocalPredictor } from '../mind/predictor';
import type { Mujoco } from '../physics/load-mujoco';
import { loadingDone, loadingProgress } from '../ui/messages';
import { clipId as recordingId } from './clip';
import type { Trial } from './design';
import { recordClip, type RecordedClip } from './record';
import { REGIONS } from './regions';
import type { StudyStore } from './store';
import { STUDY_TEXT } from './strings';
import { simBetaScene } from '../mind/sim-beta-scene';

/** The clips' format; a change makes every browser record them afresh. */
const CLIP_FORMAT = 'clip-v2';

/** A clip's seed depends on the attack, the condition and the repetition only: every participant sees the same. */
const clipSeed = (trial: Trial) =>
  1 +
  97 * REGIONS.indexOf(trial.attack.region) +
  (trial.attack.arm === 'left' ? 0 : 43) +
  1009 * trial.variation +
  (trial.condition === 'reaction' ? 0 : 500_000);
const clipId = (trial: Trial) => `${CLIP_FORMAT}/${recordingId(trial.attack, trial.condition, trial.variation)}`;

export class ClipLibrary {
  private clips = new Map<string, RecordedClip>();

  constructor(
    private readonly mj: Mujoco,
    private readonly store: StudyStore,
  ) {}

  /** Every clip the trials need, the loading screen showing the progress. */
  async record(trials: readonly Trial[]): Promise<void> {
    const needed = [...new Map(trials.map((tr) => [clipId(tr), tr])).values()];
    const predictor = new LocalPredictor(this.mj, simBetaScene(DEFAULT_SCENE));
    try {
      for (const [i, trial] of needed.entries()) {
        const id = clipId(trial);
        loadingProgress(fill(STUDY_TEXT['setup.recording'], { done: i, total: needed.length }), i / needed.length);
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

  /** The trial's clip; recorded by record() before the trial runs. */
  of(trial: Trial): RecordedClip {
    const clip = this.clips.get(clipId(trial));
    if (!clip) throw new Error(`clip ${clipId(trial)} was not recorded`);
    return clip;
  }

  /** The clips recorded or loaded in this session, in the order they were first needed. */
  all(): RecordedClip[] {
    return [...this.clips.values()];
  }
}

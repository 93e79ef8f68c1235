// The automated observer on the clip library (issue 9): the 8 attacks × N seeded variations, with and without
// reaction, recorded once per run through the study's own recorder (Sim α, manual clock, Sim β in this thread),
// classified from the VH's motion alone, leave-one-out, over the whole clip and the anticipation window.
import { DEFAULT_SCENE } from '../src/body/mjcf';
import { LocalPredictor } from '../src/mind/predictor';
import type { Mujoco } from '../src/physics/load-mujoco';
import { clipId } from '../src/study/clip';
import { CONDITIONS } from '../src/study/design';
import { leaveOneOut, OBSERVER_WINDOWS, type ObserverScore } from '../src/study/observer';
import { PAPER_RESULTS } from '../src/study/paper-results';
import { recordClip, type RecordedClip } from '../src/study/record';
import { ATTACKS, REGIONS } from '../src/study/regions';
import { simBetaScene } from '../src/mind/sim-beta-scene';

export interface LegibilityFigure {
  variations: number;
  scores: Omit<ObserverScore, 'guesses'>[];
}

/** Record the library and score it; the clips' seeds depend on the attack and the variation only. */
export function benchLegibility(mj: Mujoco, variations: number): LegibilityFigure {
  const predictor = new LocalPredictor(mj, simBetaScene(DEFAULT_SCENE));
  const clips: RecordedClip[] = [];
  try {
    for (const condition of CONDITIONS)
      ATTACKS.forEach((attack, a) => {
        for (let v = 0; v < variations; v++)
          clips.push(
            recordClip(mj, predictor, { id: clipId(attack, condition, v), attack, condition, seed: 1 + a + 8 * v }),
          );
      });
  } finally {
    predictor.dispose();
  }
  const scores = OBSERVER_WINDOWS.flatMap((w) => leaveOneOut(clips, w).map(({ guesses: _guesses, ...s }) => s));
  return { variations, scores };
}

/** The matrices as text, with the paper's accuracy beside them. */
export function legibilityTables(f: LegibilityFigure): string {
  const lines: string[] = [];
  for (const s of f.scores) {
    const condition = s.condition === 'reaction' ? 'with reaction' : 'without reaction';
    const paper = PAPER_RESULTS[s.condition].accuracy.toFixed(3);
    lines.push(
      `\n${condition}, ${s.window} window, ${s.clips} clips: accuracy ${s.accuracy.toFixed(3)} (paper's people: ${paper})`,
    );
    lines.push(['attacked \\ guessed'.padEnd(20), ...REGIONS.map((r) => r.padStart(12))].join(''));
    s.matrix.shares.forEach((r, i) =>
      lines.push([REGIONS[i].padEnd(20), ...r.map((x) => x.toFixed(3).padStart(12))].join('')),
    );
  }
  return lines.join('\n');
}

// The study's design (paper 4.3: 16 clips with reaction and 16 without, the 8 attacks, in random order) and the
// options beyond it (temporal occlusion, confidence ratings, a practice block), and the seeded list of trials.
import { fill, type ParamArgs } from '../i18n/catalog';
import { LANGS, type Label, type Lang } from '../i18n/lang';
import { seededRandom } from '../math/random';
import { ATTACKS, type Attack } from './regions';
import { STUDY_TEXT, type StudyKey } from './strings';

/** With the VH's predictive reactions, or with prediction off (the VH only keeps its guard). */
export type Condition = 'reaction' | 'none';
export const CONDITIONS: readonly Condition[] = ['reaction', 'none'];

/** The shares of the punch a clip may be cut at; 1 shows the whole clip, the hit and after included. */
export const OCCLUSION_CHOICES: readonly number[] = [0.6, 0.8, 1];

const MAX_SEED = 0xffffffff;

export interface StudyDesign {
  participant: string;
  lang: Lang;
  /** Orders the trials; the clips' own seeds come from the trials' variations. */
  seed: number;
  /** Clips per condition and occlusion, each of the 8 attacks equally often (paper: 16). */
  clipsPerCondition: number;
  conditions: Condition[];
  /** The share of the punch shown, from its start to when the fist is due (paper: [1], the whole clip). */
  occlusions: number[];
  confidence: boolean;
  /** Trials in a practice block with feedback, before the study itself (0: none). */
  training: number;
}

/** The paper's study, run in Japanese; the set-up screen starts in the browser's language unless one was chosen. */
export const PAPER_DESIGN: Readonly<StudyDesign> = {
  participant: '',
  lang: 'ja',
  seed: 1,
  clipsPerCondition: 16,
  conditions: ['reaction', 'none'],
  occlusions: [1],
  confidence: false,
  training: 0,
};

/** What is wrong with a design: its catalog key, and the message in both languages for the set-up screen. */
export interface DesignIssue {
  key: StudyKey;
  message: Label;
}

const issue = <K extends StudyKey>(key: K, ...params: ParamArgs<(typeof STUDY_TEXT)[K]>): DesignIssue => ({
  key,
  message: fill<Label>(STUDY_TEXT[key], params[0] ?? {}),
});

const distinct = (xs: readonly unknown[]): boolean => new Set(xs).size === xs.length;

export function validateDesign(d: StudyDesign): DesignIssue[] {
  const issues: DesignIssue[] = [];
  if (!d.participant.trim()) issues.push(issue('error.participant'));
  if (!LANGS.includes(d.lang)) issues.push(issue('error.language', { lang: d.lang }));
  if (!Number.isInteger(d.seed) || d.seed < 0 || d.seed > MAX_SEED) issues.push(issue('error.seed', { max: MAX_SEED }));
  const n = d.clipsPerCondition;
  if (!Number.isInteger(n) || n <= 0 || n % ATTACKS.length !== 0)
    issues.push(issue('error.clipsPerCondition', { attacks: ATTACKS.length }));
  if (!d.conditions.length || !distinct(d.conditions) || d.conditions.some((c) => !CONDITIONS.includes(c)))
    issues.push(issue('error.conditions'));
  if (!d.occlusions.length || !distinct(d.occlusions)) issues.push(issue('error.occlusions'));
  for (const o of d.occlusions) if (!(o > 0 && o <= 1)) issues.push(issue('error.occlusion', { value: String(o) }));
  if (!Number.isInteger(d.training) || d.training < 0) issues.push(issue('error.training'));
  return issues;
}

export interface Trial {
  /** Position in the session, from 0; practice trials come first. */
  index: number;
  attack: Attack;
  condition: Condition;
  occlusion: number;
  /**
   * Which repetition of this attack in this condition, from 0, counted over every occlusion and the practice
   * block, so that (attack, condition, variation) names one distinct recording and no clip is shown twice.
   */
  variation: number;
  training: boolean;
}

type Cell = Pick<Trial, 'attack' | 'condition' | 'occlusion'>;

function shuffle<T>(xs: T[], random: () => number): T[] {
  for (let i = xs.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [xs[i], xs[j]] = [xs[j], xs[i]];
  }
  return xs;
}

/**
 * The session's trials: the practice block, then each condition × occlusion's clipsPerCondition trials, each in
 * its own seeded random order. Practice trials go through the 8 attacks in turn, a round per condition ×
 * occlusion in the design's order, so 8 of them are each attack once with the first condition.
 */
export function trialList(d: StudyDesign): Trial[] {
  // The list does not depend on who takes it, so it can be shown (and its clips recorded) before the id is typed.
  const issues = validateDesign(d).filter((i) => i.key !== 'error.participant');
  if (issues.length) throw new Error(issues.map((i) => i.message.en).join(' '));
  const combos = d.conditions.flatMap((condition) => d.occlusions.map((occlusion) => ({ condition, occlusion })));
  const main: Cell[] = combos.flatMap((c) =>
    Array.from({ length: d.clipsPerCondition }, (_, i) => ({ ...c, attack: ATTACKS[i % ATTACKS.length] })),
  );
  const practice: Cell[] = Array.from({ length: d.training }, (_, i) => ({
    ...combos[Math.floor(i / ATTACKS.length) % combos.length],
    attack: ATTACKS[i % ATTACKS.length],
  }));
  const random = seededRandom(d.seed);
  const order = shuffle(practice, random).map((c) => ({ c, training: true }));
  order.push(...shuffle(main, random).map((c) => ({ c, training: false })));
  const repetitions = new Map<string, number>();
  return order.map(({ c, training }, index) => {
    const key = `${ATTACKS.indexOf(c.attack)} ${c.condition}`;
    const variation = repetitions.get(key) ?? 0;
    repetitions.set(key, variation + 1);
    return { index, attack: c.attack, condition: c.condition, occlusion: c.occlusion, variation, training };
  });
}

// The opponent presets (issue 24): each a bundle of existing settings, so a visitor picks how hard a fight to have.
// The bundles are docs/presets.md's table; a preset sets every key of every bundle, so switching from one
// to another leaves nothing of the first behind.
// The mind's defaults, not the settings': e2e tests import this file, and the settings' modules load JSON.
import { DEFAULT_MIND_PARAMS } from '../mind/params';
import type { Settings } from './settings';

export const PRESET_IDS = ['training', 'fair', 'master'] as const;
export type PresetId = (typeof PRESET_IDS)[number];

/** The settings the presets bundle. */
export const PRESET_KEYS = ['reactionDelayS', 'attackProbabilityPer6ms', 'attackDurationS'] as const;
type PresetKey = (typeof PRESET_KEYS)[number];
export type PresetBundle = Pick<Settings, PresetKey>;

const MASTER: PresetBundle = {
  reactionDelayS: DEFAULT_MIND_PARAMS.reactionDelayS,
  attackProbabilityPer6ms: DEFAULT_MIND_PARAMS.attackProbabilityPer6ms,
  attackDurationS: DEFAULT_MIND_PARAMS.attackDurationS,
};

/** Each preset's bundle (its name in the panel: ui/page-text.ts, `preset.<id>`). */
export const PRESETS: Record<PresetId, PresetBundle> = {
  // Slow to answer (a human's reaction time), attacks a quarter as often, and its punches take twice as long.
  training: { reactionDelayS: 0.2, attackProbabilityPer6ms: 0.001, attackDurationS: 1 },
  // Answers 0.1 s late: meant to let a visitor land about a third of the clicks.
  fair: { ...MASTER, reactionDelayS: 0.1 },
  // The defaults.
  master: MASTER,
};

/** The preset whose bundle the settings hold, if any (else the settings were set one by one). */
export function presetOf(s: Settings): PresetId | undefined {
  return PRESET_IDS.find((id) => PRESET_KEYS.every((k) => s[k] === PRESETS[id][k]));
}

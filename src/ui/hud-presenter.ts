// The HUD's model: a pure function from what the page knows now to the HUD's lines, visitor or developer.
import type { HostStatus } from '../devices/spidar/host';
import type { Lang } from '../i18n/lang';
import type { MindEvent } from '../mind/events';
import type { MindSnapshot } from '../mind/mind';
import {
  currentMoves,
  formatHud,
  formatMindHud,
  formatSpidarHud,
  formatVisitorHud,
  type Clock,
  type HudFigures,
} from './hud';

export interface HudState {
  mode: 'visitor' | 'developer';
  mind: MindSnapshot | undefined;
  /** Whether the VH predicts at all. */
  predicting: boolean;
  events: readonly MindEvent[];
  /** The developer HUD's figures (clock, time and score are the visitor's too). */
  figures: HudFigures;
  timeScale: number;
  spidar: HostStatus;
}

/** Which clock the HUD names. */
export const hudClock = (manual: boolean, paused: boolean): Clock =>
  manual ? 'manual' : paused ? 'paused' : 'real time';

export function presentHud(s: HudState, lang: Lang): { mode: HudState['mode']; lines: string[] } {
  if (s.mode === 'visitor') {
    const f = s.figures;
    const visitor = {
      mind: s.mind,
      predicting: s.predicting,
      moves: currentMoves(s.events),
      simTimeS: f.simTimeS,
      score: f.score,
      clock: f.clock,
      timeScale: s.timeScale,
    };
    return { mode: 'visitor', lines: formatVisitorHud(visitor, lang) };
  }
  return {
    mode: 'developer',
    lines: [formatHud(s.figures, lang), formatMindHud(s.mind, s.predicting, lang), formatSpidarHud(s.spidar, lang)],
  };
}

// What the HUD presenter (ui/hud-presenter.ts) is given each frame: the page's parts read, nothing changed.
import type { SpidarHostApi } from '../devices/spidar/host';
import type { SimAlpha } from '../game/sim-alpha';
import type { Stepper } from '../game/stepper';
import { asLabel } from '../i18n/lang';
import type { MouseSource } from '../input/mouse-source';
import type { View } from '../render/view';
import type { Settings } from '../settings/settings';
import { mouseInputLabel } from '../ui/hud';
import { hudClock, type HudState } from '../ui/hud-presenter';
import type { FrameFigures } from './frame-loop';

export interface HudSources {
  alpha: SimAlpha;
  settings: Settings;
  stepper: Stepper;
  view: View;
  mouse: MouseSource;
  spidar: SpidarHostApi;
  manualClock: boolean;
  workerRestarts: number;
}

export function hudStateOf(p: HudSources, own: FrameFigures): HudState {
  const { alpha, settings: s, stepper } = p;
  const st = alpha.stepMicros.summary();
  const input = alpha.input === p.mouse ? mouseInputLabel(s.activeHand, s.mouseDepthM) : asLabel(alpha.input.name);
  return {
    mode: s.hud,
    mind: alpha.mind?.snapshot(),
    predicting: alpha.mind?.params.predictionEnabled ?? false,
    events: alpha.mind?.events() ?? [],
    timeScale: s.timeScale,
    spidar: p.spidar.status(),
    figures: {
      fps: own.fps,
      stepMeanUs: st.mean,
      stepP99Us: st.p99,
      drawMeanMs: own.drawMeanMs,
      pixelRatio: p.view.pixelRatio,
      realTimeFactor: p.manualClock ? 0 : stepper.simRate.rate(),
      droppedS: stepper.droppedS,
      heldS: stepper.heldS,
      holds: stepper.holds,
      workerRestarts: p.workerRestarts,
      score: alpha.score,
      clock: hudClock(p.manualClock, stepper.paused),
      simTimeS: alpha.time,
      input,
    },
  };
}

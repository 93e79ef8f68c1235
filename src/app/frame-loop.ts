// The page's frames: real time pays Sim α out from a ticker and before each frame (whichever comes first: Chromium
// may run the ticker's timers late while it draws, or draw late while the GPU process lags); each frame poses the
// renders the HUD, and poses the view (live, or the replay's frame) and draws it with adaptive quality. Under the
// manual clock nothing moves unless stepped, so the view is drawn when the scene changed (the world, the settings,
// the replay, the language, the window) or when asked (rvh.draw), and for steps alone at most every
// MANUAL_DRAW_EVERY_MS: drawing on a CPU costs more than the steps a test takes between two looks.
import { RateMeter } from '../math/rate-meter';
import { RollingStats } from '../math/rolling-stats';
import { AdaptiveQuality } from '../render/adaptive-quality';
import type { View } from '../render/view';
import { vhGaze } from '../render/vh-gaze';
import type { SimAlpha } from '../game/sim-alpha';
import type { Stepper } from '../game/stepper';
import type { Settings } from '../settings/settings';
import { renderHud } from '../ui/hud';
import { presentHud, type HudState } from '../ui/hud-presenter';
import { currentLang } from '../i18n/lang';
import type { ReplayController } from './replay-controller';
import { startTicker } from './ticker';

/** Under the manual clock, steps alone are drawn at most this often, ms of wall time. */
export const MANUAL_DRAW_EVERY_MS = 100;
/** In real time, while Sim β predicts, the view is drawn at most this often, ms: on a machine of few cores the
 * drawing (SwiftShader's, on a CPU) takes the time the prediction needs. While Sim α holds for one, nothing moves,
 * and nothing is drawn. */
export const PREDICTING_DRAW_EVERY_MS = 50;

export interface FrameParts {
  view: View;
  stepper: Stepper;
  replay: ReplayController;
  alpha: () => SimAlpha;
  settings: () => Settings;
  manualClock: boolean;
  /** What the HUD shows now, given this frame loop's own figures. */
  hudState: (own: FrameFigures) => HudState;
}

/** The frame loop's own figures for the HUD. */
export interface FrameFigures {
  fps: number;
  drawMeanMs: number;
}

export class FrameLoop {
  private readonly fps = new RateMeter();
  /** Draw time per frame, µs, apart from Sim α's step time; and the quality it sets. */
  private readonly drawMicros = new RollingStats(240);
  private readonly quality = new AdaptiveQuality(Math.min(window.devicePixelRatio, 2), true);
  private lastFrameMs = performance.now();
  private lastAdvanceMs = performance.now();
  /** Manual clock: the scene drawn last (a frame is due when any of it changed), its Sim α time, and when. */
  private drawn: readonly unknown[] = [];
  private drawnTimeS = NaN;
  private drawnAtMs = -Infinity;
  private resized = false;
  /** Callers waiting for the next frame drawn (rvh.draw). */
  private asked: (() => void)[] = [];

  constructor(private readonly p: FrameParts) {}

  start(): void {
    window.addEventListener('resize', () => (this.resized = true));
    startTicker(() => this.advance());
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Draw the view at the next frame, whatever the clock; resolves once it is drawn. */
  draw(): Promise<void> {
    return new Promise((resolve) => this.asked.push(resolve));
  }

  /** Real time: Sim α catches up with the wall clock. */
  private advance(): void {
    const now = performance.now();
    this.p.stepper.advance(now, (now - this.lastAdvanceMs) / 1000);
    this.lastAdvanceMs = now;
  }

  private frame(nowMs: number): void {
    requestAnimationFrame((t) => this.frame(t));
    const elapsedMs = nowMs - this.lastFrameMs;
    this.lastFrameMs = nowMs;
    this.fps.add(nowMs, 1);
    this.advance();
    // The HUD is text, cheap to redo each frame; it also shows what changes without a step (the SPIDAR-H link).
    this.drawHud();
    if (this.p.manualClock ? !this.manualFrameDue(nowMs) : !this.liveFrameDue(nowMs)) return;
    const s = this.p.settings();
    // The quality is set before drawing: a new pixel ratio resizes (and so clears) the canvas, and under the manual
    // clock no later frame would draw it again.
    const maxRatio = Math.min(window.devicePixelRatio, 2);
    this.p.view.setQuality(
      s.adaptiveQuality ? this.quality.frame(elapsedMs, s.frameBudgetMs) : { pixelRatio: maxRatio, shadows: true },
    );
    if (!this.p.replay.frame(nowMs, s.timeScale)) this.poseLive(s);
    const drawMs = this.p.view.render();
    this.drawMicros.push(drawMs * 1000);
    for (const resolve of this.asked.splice(0)) resolve();
  }

  /** Real time: not while Sim α holds for a prediction; while one runs, at most every PREDICTING_DRAW_EVERY_MS. */
  private liveFrameDue(nowMs: number): boolean {
    const asked = this.asked.length > 0 || this.p.replay.playing;
    if (!asked && this.p.stepper.holding) return false;
    if (!asked && this.p.alpha().mind?.predicting && nowMs - this.drawnAtMs < PREDICTING_DRAW_EVERY_MS) return false;
    this.drawnAtMs = nowMs;
    return true;
  }

  /** Manual clock: the scene changed or a draw was asked for; or Sim α stepped and none was drawn for a while. */
  private manualFrameDue(nowMs: number): boolean {
    const alpha = this.p.alpha();
    const scene = [alpha, this.p.settings(), this.p.replay.playing, currentLang()];
    const changed =
      this.resized || this.asked.length > 0 || this.p.replay.playing || scene.some((x, i) => x !== this.drawn[i]);
    const stepped = alpha.time !== this.drawnTimeS && nowMs - this.drawnAtMs >= MANUAL_DRAW_EVERY_MS;
    if (!changed && !stepped) return false;
    this.drawn = scene;
    this.drawnTimeS = alpha.time;
    this.drawnAtMs = nowMs;
    this.resized = false;
    return true;
  }

  private poseLive(s: Settings): void {
    const alpha = this.p.alpha();
    const view = this.p.view;
    view.setGaze(vhGaze(alpha));
    view.update(alpha.sim);
    const mind = alpha.mind?.snapshot();
    view.setOverlay(
      s.overlay && mind ? (mind.fan.length ? mind.fan : [mind.handPath]) : [],
      s.overlay ? mind?.decision?.pos : undefined,
    );
  }

  private drawHud(): void {
    const hud = document.getElementById('hud');
    if (!hud) return;
    const own = { fps: this.fps.rate(), drawMeanMs: this.drawMicros.summary().mean / 1000 };
    const { mode, lines } = presentHud(this.p.hudState(own), currentLang());
    renderHud(hud, mode, lines);
  }
}

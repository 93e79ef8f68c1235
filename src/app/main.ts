// The page: loads MuJoCo with progress, composes Sim α, the view, the loop, the SPIDAR-H host, the settings
// form and the HUD, and installs window.rvh. The parts live in their own modules: builder.ts (world,
// predictor, mind), loop.ts (the stepping policy), page-input.ts (mouse and keys), fidelity.ts.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { layout } from '../body/layout';
import type { Side } from '../body/roles';
import { spidarApi, type SpidarApi } from '../devices/spidar/api';
import { fetchSpidarCore } from '../devices/spidar/core';
import { SpidarEmulator } from '../devices/spidar/emulator/emulator';
import { RemoteEmulator } from '../devices/spidar/emulator/remote';
import { SpidarHost, type SpidarHostApi } from '../devices/spidar/host';
import { RemoteSpidarHost } from '../devices/spidar/remote-host';
import { wireSpidarControls } from '../devices/spidar/page';
import { browserSerial } from '../devices/spidar/web-serial';
import { MouseSource, type MouseGeometry } from '../input/mouse-source';
import { RateMeter } from '../math/rate-meter';
import { toVec3, type Vec3 } from '../math/vec';
import type { WorkerPool } from '../mind/worker-pool';
import { WORKER_SILENCE_MS } from '../mind/worker-predictor';
import type { Mujoco } from '../physics/load-mujoco';
import type { Label } from '../schema/param';
import { loadEngineWithProgress } from '../ui/load-engine';
import { DivergenceError, ModelError } from '../physics/sim';
import { toThree } from '../render/frames';
import { View } from '../render/view';
import { fillLegend } from '../render/figure-style';
import {
  currentMoves,
  formatHud,
  formatMindHud,
  formatSpidarHud,
  formatVisitorHud,
  mouseInputLabel,
  renderHud,
} from '../ui/hud';
import { useLanguage, wireLanguageSwitch } from '../ui/page-text';
import { fill } from '../i18n/catalog';
import { asLabel, currentLang, onLangChange } from '../i18n/lang';
import { APP_TEXT, refusal } from './app-text';
import { loadingDone, loadingProgress, notify, showFatal } from '../ui/messages';
import { buildSettingsForm } from '../ui/settings-form';
import { buildProjectorSetup } from '../ui/projector-setup';
import { installAutomation } from './automation';
import { buildMind, buildSimAlpha, PredictorCache, viewOptionsOf } from './builder';
import { compareSimBeta, type FidelityFigure } from './fidelity';
import { startTicker } from './ticker';
import { vhGaze } from '../render/vh-gaze';
import { REPLAY_TEXT, ReplayPlayer, ReplayRecorder, type ReplayFrame } from './replay';
import { divergenceMessage, loadLastGood, revertTarget, saveLastGood } from './divergence';
import { Loop } from './loop';
import { showActiveHand, wirePageInput } from './page-input';
import {
  DEFAULT_SETTINGS,
  loadSettings,
  MIND_KEYS,
  patchSettings,
  saveSettings,
  SCENE_KEYS,
  SPIDAR_KEYS,
  spidarSettingsOf,
  type Settings,
} from '../settings/settings';
import type { SimAlpha } from '../game/sim-alpha';
import { parseUrlOptions, type UrlOptions } from './url-options';
import { avatarEye } from '../render/eye';
import { AdaptiveQuality } from '../render/adaptive-quality';
import { RollingStats } from '../math/rolling-stats';
import { playTouch } from '../ui/sound';
import type { Touch } from '../game/score';

/** The sharpest the view draws: the screen's own pixel ratio, at most 2. */
const MAX_PIXEL_RATIO = Math.min(window.devicePixelRatio, 2);
/** How long the screen's edge flashes when the VH's fist lands on you, ms. */
const EDGE_FLASH_MS = 250;

class App {
  alpha!: SimAlpha;
  view!: View;
  mouse!: MouseSource;
  spidar!: SpidarHostApi;
  spidarApi!: SpidarApi;
  readonly loop: Loop;
  private readonly predictors = new PredictorCache(
    wasmUrl,
    (message) => notify(fill(APP_TEXT.workerFailed, { error: asLabel(message) }), 'error'),
    url.manualClock ? WORKER_SILENCE_MS.manualClock : WORKER_SILENCE_MS.realTime,
  );
  private readonly fps = new RateMeter();
  /** Sim α's recent frames, and the replay being played (Sim α is paused meanwhile). */
  private readonly replays = new ReplayRecorder();
  private replay: ReplayPlayer | undefined;
  private pausedBeforeReplay = false;
  private lastFrameMs = performance.now();
  private refreshForm: () => void = () => {};
  private refreshProjectorSetup: () => void = () => {};
  private refreshSpidar: () => void = () => {};

  constructor(
    private readonly mj: Mujoco,
    public settings: Settings,
    private readonly url: UrlOptions,
    /** device=emulated: the emulated SPIDAR-H behind navigator.serial (manual clock), or in its own worker (real time). */
    private readonly emulator: SpidarEmulator | RemoteEmulator | undefined,
  ) {
    this.spidar = this.buildSpidar();
    this.loop = new Loop({
      alpha: () => this.alpha,
      spidar: this.spidar,
      emulator: emulator instanceof SpidarEmulator ? emulator : undefined,
      manualClock: url.manualClock,
      maxLagPerFrameMs: () => this.settings.maxLagPerFrameMs,
      timeScale: () => this.settings.timeScale,
      maxPredictionHoldMs: () => this.settings.maxPredictionHoldMs,
      // A hidden tab draws no frames: a short timeout stands in, so rvh.step still runs.
      nextFrame: () =>
        new Promise<void>((resolve) => {
          const timer = setTimeout(resolve, 50);
          requestAnimationFrame(() => {
            clearTimeout(timer);
            resolve();
          });
        }),
      notify,
      diverged: (e, early) => this.diverged(e, early),
      ranWell: () => saveLastGood(localStorage, this.settings),
    });
  }

  /**
   * Sim α diverged: the message names the settings that differ from their defaults; early in a world's life the
   * settings go back to the last that ran (or the defaults), else both humans are reset.
   */
  private diverged(e: DivergenceError, early: boolean): void {
    const revert = early ? revertTarget(this.settings, this.lastGoodSettings()) : undefined;
    notify(divergenceMessage(this.settings, e.timeS, revert?.which), 'error');
    if (revert) this.applySettings(revert.settings);
    else this.alpha.reset();
  }

  private lastGoodSettings(): Settings | undefined {
    const stored = loadLastGood(localStorage);
    try {
      return stored && patchSettings(DEFAULT_SETTINGS, stored);
    } catch {
      return undefined;
    }
  }

  get predictor(): WorkerPool {
    return this.predictors.for(this.settings);
  }

  start(): void {
    this.view = new View(document.getElementById('view') as HTMLCanvasElement, viewOptionsOf(this.settings));
    this.buildWorld();
    wirePageInput({
      view: this.view,
      mouse: this.mouse,
      alpha: () => this.alpha,
      settings: () => this.settings,
      applySettings: (p) => this.applySettings(p),
      loop: this.loop,
      replay: () => this.startReplay(),
      stopReplay: () => this.stopReplay(),
    });
    showActiveHand(this.mouse);
    const form = document.getElementById('settings-form') as HTMLFormElement;
    this.refreshForm = buildSettingsForm(form, {
      get: () => this.settings,
      apply: (p) => this.applySettings(p),
      replaceAll: (s) => this.applySettings(s),
    });
    wireLanguageSwitch((language) => this.applySettings({ language }));
    const legend = () => fillLegend(document.getElementById('legend'), currentLang());
    legend();
    onLangChange(legend);
    this.refreshProjectorSetup = buildProjectorSetup(document, {
      get: () => this.settings,
      apply: (p) => this.applySettings(p),
      storage: localStorage,
    });
    this.spidar.start();
    startTicker(() => this.advanceSimAlpha());
    requestAnimationFrame((t) => this.frame(t));
  }

  /**
   * The SPIDAR-H host on Web Serial (or the emulated device), its buttons, and the switch between it and the mouse.
   * Real time: the host runs in the haptic worker, off the frame loop; manual clock: here, in lockstep with Sim α.
   */
  private buildSpidar(): SpidarHostApi {
    const parts = {
      module: () => fetchSpidarCore(),
      settings: () => spidarSettingsOf(this.settings),
      storage: localStorage,
      guardHands: () => this.alpha.guardHands.avatar,
      notify,
      live: (live: boolean, why: Label) => this.spidarLive(live, why),
      changed: () => this.refreshSpidar(),
    };
    const remote = this.emulator instanceof RemoteEmulator ? this.emulator : undefined;
    const host: SpidarHostApi = this.url.manualClock
      ? new SpidarHost({ ...parts, serial: browserSerial(), clock: () => this.loop.steppedMs })
      : new RemoteSpidarHost({ ...parts, serial: browserSerial(), emulator: remote });
    this.spidarApi = spidarApi(host, this.emulator);
    // A demo without a device: the mouse moves the emulated grips, which move the avatar through the driver.
    this.emulator?.followHands((side) => {
      const p = this.mouse.handTarget(side, this.alpha.time)?.pos;
      return p && host.worldToGrip(side, p);
    });
    const el = (id: string) => document.getElementById(id);
    const controls = {
      connect: el('spidar-connect') as HTMLButtonElement,
      calibration: el('spidar-calibration') as HTMLElement,
      calibrate: el('spidar-calibrate') as HTMLButtonElement,
      exportButton: el('spidar-export') as HTMLButtonElement,
      importInput: el('spidar-import') as HTMLInputElement,
    };
    this.refreshSpidar = wireSpidarControls(host, controls, document, notify);
    this.refreshSpidar();
    return host;
  }

  /** The avatar's hands follow the grips while the link is live, else the mouse (within a step of losing it). */
  private spidarLive(live: boolean, message: Label): void {
    this.alpha.input = live ? this.spidar.source : this.mouse;
    notify(message, live ? 'info' : 'error');
    this.refreshSpidar();
  }

  /** (Re)generate the model from the settings and build Sim α, the meshes, the mouse geometry and the mind. */
  private buildWorld(): void {
    const next = buildSimAlpha(this.mj, this.settings);
    // The round's score goes on across a regenerated model.
    if (this.alpha) next.referee = this.alpha.referee;
    next.referee.onTouch = (t) => this.showTouch(t);
    next.onFallen = (t) => notify(fill(APP_TEXT.vhFell, { t: t.toFixed(3) }), 'info');
    this.replays.clear();
    next.onStep = () => this.replays.sample(next);
    this.alpha?.dispose();
    this.alpha = next;
    const geometry = this.mouseGeometry();
    if (this.mouse) this.mouse.setGeometry(geometry);
    else this.mouse = new MouseSource(geometry, this.settings.activeHand, this.settings.mouseDepthM);
    this.alpha.input = this.spidar.live ? this.spidar.source : this.mouse;
    this.view.setOptions(viewOptionsOf(this.settings));
    this.view.build(this.alpha.sim, this.avatarEye(), this.alpha.bodyPos('vh', 'chest'));
    this.view.update(this.alpha.sim);
    this.loop.restart();
    this.buildMind();
  }

  private buildMind(): void {
    this.alpha.mind = buildMind(this.settings, this.url, this.predictor);
  }

  /** A touch that has just begun: the hit body glows, a sound plays; a hit on you flashes the screen's edge. */
  private showTouch(t: Touch): void {
    playTouch(t.kind);
    if (t.kind === 'landed') this.view.flash('vh', t.vhRole);
    if (t.kind === 'on you') {
      document.body.classList.add('hit-on-you');
      setTimeout(() => document.body.classList.remove('hit-on-you'), EDGE_FLASH_MS);
    }
  }
  /** Draw time per frame, µs, apart from Sim α's step time; and the quality it sets. */
  private readonly drawMicros = new RollingStats(240);
  private readonly quality = new AdaptiveQuality(MAX_PIXEL_RATIO, true);

  private avatarEye(): [number, number, number] {
    return avatarEye(this.alpha.bodyPos('avatar', 'head'), this.settings.camera);
  }

  private mouseGeometry(): MouseGeometry {
    const sim = this.alpha.sim;
    const shoulder = (side: Side): Vec3 =>
      toVec3(sim.origin(sim.bodyId('avatar', `${side}_upper_arm`), new Float64Array(3)));
    const lay = layout(this.settings.heightM);
    return {
      avatarX: this.alpha.bodyPos('avatar', 'waist')[0],
      shoulders: { left: shoulder('left'), right: shoulder('right') },
      reachM: 0.95 * (lay.armLengthM - lay.place.hand.geomPos[2] * -1),
      guardHands: this.alpha.guardHands.avatar,
    };
  }

  applySettings(patch: Partial<Settings>): void {
    const next = patchSettings(this.settings, patch);
    const changed = (keys: ReadonlySet<string>) =>
      Object.keys(patch).some((k) => keys.has(k) && next[k as keyof Settings] !== this.settings[k as keyof Settings]);
    const rebuild = changed(SCENE_KEYS);
    const previous = this.settings;
    this.settings = next;
    try {
      if (rebuild) this.buildWorld();
      else {
        this.view.setOptions(viewOptionsOf(this.settings));
        if (Object.keys(patch).some((k) => MIND_KEYS.has(k))) this.buildMind();
      }
      if (patch.camera !== undefined && patch.camera !== previous.camera)
        this.view.build(this.alpha.sim, this.avatarEye(), this.alpha.bodyPos('vh', 'chest'));
    } catch (e) {
      this.settings = previous;
      this.buildWorld();
      throw e instanceof ModelError ? e : refusal(fill(APP_TEXT.notApplied, { error: (e as Error).message }));
    }
    this.mouse.activeHand = next.activeHand;
    this.mouse.depthM = next.mouseDepthM;
    saveSettings(localStorage, next);
    if (patch.language !== undefined) useLanguage(next.language);
    if (Object.keys(patch).some((k) => SPIDAR_KEYS.has(k))) this.spidar.settingsChanged();
    this.refreshForm();
    this.refreshProjectorSetup();
    showActiveHand(this.mouse);
  }

  private frame(nowMs: number): void {
    const elapsedS = (nowMs - this.lastFrameMs) / 1000;
    this.lastFrameMs = nowMs;
    this.fps.add(nowMs, 1);
    this.advanceSimAlpha();
    const replayed = this.replay?.frameAt(nowMs, this.settings.timeScale);
    if (this.replay && !replayed) this.stopReplay();
    if (replayed) this.showReplayFrame(replayed);
    else {
      this.view.setGaze(vhGaze(this.alpha));
      this.view.update(this.alpha.sim);
      const mind = this.alpha.mind?.snapshot();
      this.view.setOverlay(
        this.settings.overlay && mind ? (mind.fan.length ? mind.fan : [mind.handPath]) : [],
        this.settings.overlay ? mind?.decision?.pos : undefined,
      );
    }
    const drawMs = this.view.render();
    this.drawMicros.push(drawMs * 1000);
    this.view.setQuality(
      this.settings.adaptiveQuality
        ? this.quality.frame(elapsedS * 1000, this.settings.frameBudgetMs)
        : { pixelRatio: MAX_PIXEL_RATIO, shadows: true },
    );
    this.drawHud();
    requestAnimationFrame((t) => this.frame(t));
  }

  /**
   * Real time: Sim α catches up with the wall clock, from the ticker and before each frame is drawn, whichever
   * comes first (Chromium may run the ticker's timers late while it draws, or draw late while the GPU process lags).
   */
  private advanceSimAlpha(): void {
    const now = performance.now();
    this.loop.advance(now, (now - this.lastAdvanceMs) / 1000);
    this.lastAdvanceMs = now;
  }
  private lastAdvanceMs = performance.now();

  /**
   * Replay the last exchange from the recorded frames (Sim α stands still meanwhile); the number of frames, 0 if
   * there is nothing to replay.
   */
  startReplay(): number {
    const starts = (this.alpha.mind?.events() ?? []).flatMap((e) => (e.kind === 'prediction' ? [e.t] : []));
    const frames = this.replays.lastExchange(starts);
    if (!frames.length) {
      notify(REPLAY_TEXT.nothing, 'info');
      return 0;
    }
    if (!this.replay) this.pausedBeforeReplay = this.loop.paused;
    this.loop.paused = true;
    this.replay = new ReplayPlayer(frames);
    document.body.classList.add('replaying');
    return frames.length;
  }

  stopReplay(): void {
    if (!this.replay) return;
    this.replay = undefined;
    this.loop.paused = this.pausedBeforeReplay;
    document.body.classList.remove('replaying');
  }

  /** Pose the view from a recorded frame: every geom, and the prediction overlay of that moment. */
  private showReplayFrame(f: ReplayFrame): void {
    this.view.setGaze(f.gaze);
    this.view.poseGeoms(this.allGeoms(), f.xpos, f.xmat);
    this.view.setOverlay(this.settings.overlay ? f.paths : [], this.settings.overlay ? f.contact : undefined);
  }
  private allGeoms(): number[] {
    return this.alpha.sim.geoms().map((_g, i) => i);
  }

  /**
   * rvh.replay.show: hold the replay at frame i and draw it now; its time, its bodies as recorded, and how far the
   * drawn geoms are from the recorded ones, m.
   */
  showReplay(i: number): { t: number; bodies: ReplayFrame['bodies']; drawnErrorM: number } {
    if (!this.replay) throw new Error('no replay is playing: call rvh.replay.start() first');
    const f = this.replay.hold(i);
    this.showReplayFrame(f);
    this.view.render();
    return { t: f.t, bodies: f.bodies, drawnErrorM: this.view.drawnDistance(this.allGeoms(), f.xpos) };
  }

  private drawHud(): void {
    const hud = document.getElementById('hud');
    if (!hud) return;
    const lang = currentLang();
    const manual = this.url.manualClock;
    const clock = manual ? 'manual' : this.loop.paused ? 'paused' : 'real time';
    const mindOn = this.alpha.mind?.params.predictionEnabled ?? false;
    if (this.settings.hud === 'visitor') {
      const lines = formatVisitorHud(
        {
          mind: this.alpha.mind?.snapshot(),
          predicting: mindOn,
          moves: currentMoves(this.alpha.mind?.events() ?? []),
          simTimeS: this.alpha.time,
          score: this.alpha.score,
          clock,
          timeScale: this.settings.timeScale,
        },
        lang,
      );
      renderHud(hud, 'visitor', lines);
      return;
    }
    const st = this.alpha.stepMicros.summary();
    const input =
      this.alpha.input === this.mouse
        ? mouseInputLabel(this.mouse.activeHand, this.mouse.depthM)
        : asLabel(this.alpha.input.name);
    const figures = {
      fps: this.fps.rate(),
      stepMeanUs: st.mean,
      stepP99Us: st.p99,
      drawMeanMs: this.drawMicros.summary().mean / 1000,
      pixelRatio: this.view.pixelRatio,
      realTimeFactor: manual ? 0 : this.loop.simRate.rate(),
      droppedS: this.loop.droppedS,
      heldS: this.loop.heldS,
      score: this.alpha.score,
      holds: this.loop.holds,
      clock,
      simTimeS: this.alpha.time,
      input,
    } as const;
    const mind = formatMindHud(this.alpha.mind?.snapshot(), mindOn, lang);
    renderHud(hud, 'developer', [formatHud(figures, lang), mind, formatSpidarHud(this.spidar.status(), lang)]);
  }

  async compareSimBeta(steps: number): Promise<FidelityFigure> {
    await this.predictor.whenReady();
    return compareSimBeta(this.alpha, this.predictor, this.settings.simBetaTimestepS, steps);
  }

  screenPoint(p: Vec3): { x: number; y: number } {
    const v = toThree(p).project(this.view.camera);
    const r = this.view.canvas.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }
}

const url = parseUrlOptions(location.search);

async function boot(): Promise<App> {
  const stored = loadSettings(localStorage);
  useLanguage(stored.settings.language);
  for (const e of url.errors) notify(e, 'error');
  if (stored.warning) notify(stored.warning, 'error');
  const mj = await loadEngineWithProgress(wasmUrl);
  // Real time: the emulated device is a machine of its own, in its worker; manual clock: in the page, in lockstep.
  const emulator =
    url.device !== 'emulated'
      ? undefined
      : url.manualClock
        ? await SpidarEmulator.create(await fetchSpidarCore(), { clock: 'manual', seed: url.seed })
        : await RemoteEmulator.create(await fetchSpidarCore(), url.seed);
  if (emulator instanceof SpidarEmulator) emulator.installAsNavigatorSerial(navigator);
  loadingProgress(APP_TEXT.building);
  const app = new App(mj, stored.settings, url, emulator);
  app.start();
  loadingProgress(APP_TEXT.startingBeta);
  await app.predictor.whenReady();
  loadingDone();
  return app;
}

let app: App | undefined;
const ready = boot().then(
  (a) => {
    app = a;
  },
  (e: unknown) => {
    const msg = e instanceof Error ? e.message : String(e);
    showFatal(fill(APP_TEXT.couldNotStart, { error: msg }));
    throw e;
  },
);
const need = (): App => {
  if (!app) throw refusal(APP_TEXT.notReady);
  return app;
};
installAutomation(
  {
    seed: url.seed,
    manualClock: url.manualClock,
    step: (n) => need().loop.step(n),
    touched: () => need().alpha.touchedSinceReset.touched(),
    score: () => ({ ...need().alpha.score }),
    events: () => need().alpha.mind?.events() ?? [],
    state: () => need().alpha.snapshot(),
    reset: () => need().alpha.reset(),
    punch: (p) => {
      const punch = need().alpha.punch({ ...p, peakSpeedMps: p.peakSpeedMps ?? need().settings.punchPeakSpeedMps });
      return { arriveS: punch.startS + punch.durationS };
    },
    getSettings: () => ({ ...need().settings }),
    applySettings: (patch) => need().applySettings(patch),
    screenPoint: (p) => need().screenPoint(p),
    compareSimBeta: (steps) => need().compareSimBeta(steps),
    spidar: () => need().spidarApi,
    replay: {
      start: () => need().startReplay(),
      stop: () => need().stopReplay(),
      show: (i) => need().showReplay(i),
    },
  },
  ready,
);

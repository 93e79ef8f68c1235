// The page as wiring: parse the URL, load MuJoCo with progress, build the parts (the settings store, the view,
// Sim α, the mouse, the SPIDAR-H, the stepper, the replay, the frame loop), connect their events, install rvh.
// Each part is its own module; this file only connects them (docs/architecture.md).
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { manualClock, realTimeClock, STEP_YIELD_MS } from '../game/clock';
import type { SimAlpha } from '../game/sim-alpha';
import { Stepper } from '../game/stepper';
import { fill } from '../i18n/catalog';
import { asLabel, currentLang, onLangChange } from '../i18n/lang';
import { MouseSource } from '../input/mouse-source';
import type { Mujoco } from '../physics/load-mujoco';
import { DivergenceError, ModelError } from '../physics/sim';
import { avatarEye } from '../render/eye';
import { fillLegend } from '../render/figure-style';
import { View } from '../render/view';
import { MIND_KEYS, SCENE_KEYS, SPIDAR_KEYS, SettingsError, loadSettings, type Settings } from '../settings/settings';
import { SettingsStore } from '../settings/store';
import { loadEngineWithProgress } from '../ui/load-engine';
import { loadingDone, loadingProgress, logForDevelopers, notify, showFatal } from '../ui/messages';
import { useLanguage, wireLanguageSwitch } from '../ui/page-text';
import { buildProjectorSetup } from '../ui/projector-setup';
import { wirePresetSwitch } from '../ui/preset-switch';
import { buildSettingsForm } from '../ui/settings-form';
import { showTouch } from '../ui/touch-feedback';
import { WORKER_SILENCE_MS } from '../mind/worker-predictor';
import { APP_TEXT, refusal } from './app-text';
import { installAutomation } from './automation';
import { buildMind, buildSimAlpha, mouseGeometry, PredictorCache, viewOptionsOf } from './builder';
import { divergenceMessage, EARLY_DIVERGENCE_S, LAST_GOOD_AFTER_S, lastGoodSettings } from './divergence';
import { revertTarget, saveLastGood } from './divergence';
import { compareSimBeta } from './fidelity';
import { FrameLoop } from './frame-loop';
import { hudStateOf } from './hud-state';
import { showActiveHand, wirePageInput } from './page-input';
import { ReplayController } from './replay-controller';
import { createEmulator, SpidarWiring, type PageEmulator } from './spidar-wiring';
import { parseUrlOptions, type UrlOptions } from './url-options';

/** rvh.step's frame: a hidden tab draws no frames, so a short timeout stands in. */
const nextFrame = () =>
  new Promise<void>((resolve) => {
    const timer = setTimeout(resolve, 50);
    requestAnimationFrame(() => {
      clearTimeout(timer);
      resolve();
    });
  });

class App {
  readonly store: SettingsStore;
  readonly view: View;
  alpha: SimAlpha;
  readonly mouse: MouseSource;
  readonly spidar: SpidarWiring;
  readonly stepper: Stepper;
  readonly replay: ReplayController;
  readonly frames: FrameLoop;
  private readonly predictors: PredictorCache;
  /** Sim β workers found dead and replaced (the developer HUD), and falls of the VH (rvh.clock). */
  workerRestarts = 0;
  falls = 0;

  constructor(
    private readonly mj: Mujoco,
    settings: Settings,
    readonly url: UrlOptions,
    emulator: PageEmulator | undefined,
  ) {
    this.store = new SettingsStore(settings, localStorage);
    const silenceMs = url.manualClock ? WORKER_SILENCE_MS.manualClock : WORKER_SILENCE_MS.realTime;
    // A worker restart is the developer's news (the console, and the page with the developer HUD), not a visitor's.
    const workerFailed = (m: string) => {
      this.workerRestarts++;
      const text = fill(APP_TEXT.workerFailed, { error: asLabel(m) });
      if (this.store.value.hud === 'developer') notify(text, 'error');
      else logForDevelopers(text);
    };
    this.predictors = new PredictorCache(wasmUrl, workerFailed, silenceMs);
    this.view = new View(document.getElementById('view') as HTMLCanvasElement, viewOptionsOf(settings));
    this.alpha = buildSimAlpha(mj, settings);
    this.mouse = new MouseSource(mouseGeometry(this.alpha, settings.heightM), () => this.store.value);
    this.spidar = new SpidarWiring({
      manualClock: url.manualClock,
      emulator,
      settings: () => this.store.value,
      alpha: () => this.alpha,
      mouseHand: (side) => {
        this.mouse.update(this.alpha.time);
        return this.mouse.handTarget(side, this.alpha.time)?.pos;
      },
      live: (live) => (this.alpha.input = live ? this.spidar.host.source : this.mouse),
    });
    this.stepper = new Stepper({
      world: () => this.alpha,
      clock: url.manualClock ? manualClock(STEP_YIELD_MS) : realTimeClock(() => this.store.value),
      afterStep: (alpha) => this.spidar.afterStep(alpha),
      nextFrame,
      diverged: (e, worldS) => this.diverged(e, worldS < EARLY_DIVERGENCE_S),
      failed: (e) => notify(fill(APP_TEXT.simulationError, { error: e.message }), 'error'),
      ranFor: { atS: LAST_GOOD_AFTER_S, then: () => saveLastGood(localStorage, this.store.value) },
    });
    this.replay = new ReplayController({
      view: this.view,
      stepper: this.stepper,
      alpha: () => this.alpha,
      overlay: () => this.store.value.overlay,
    });
    this.frames = new FrameLoop({
      view: this.view,
      stepper: this.stepper,
      replay: this.replay,
      alpha: () => this.alpha,
      settings: () => this.store.value,
      manualClock: url.manualClock,
      hudState: (own) => hudStateOf(this.hudSources(), own),
    });
    this.installWorld(this.alpha);
    this.store.subscribe((c) => {
      if (c.changedAny(SCENE_KEYS)) this.installWorld(buildSimAlpha(this.mj, c.next));
      else {
        this.view.setOptions(viewOptionsOf(c.next));
        if (c.changedAny(MIND_KEYS)) this.buildMind();
      }
      if (c.changed('camera')) this.buildView();
      if (c.changed('mouseDepthM')) this.mouse.depthChanged();
      if (c.changed('language')) useLanguage(c.next.language);
      if (c.changedAny(SPIDAR_KEYS)) this.spidar.host.settingsChanged();
      showActiveHand(this.mouse);
    });
  }

  /** Sim α diverged: early in a world's life the settings go back to the last that ran (or the defaults), else both humans are reset. */
  private diverged(e: DivergenceError, early: boolean): void {
    const revert = early ? revertTarget(this.store.value, lastGoodSettings(localStorage)) : undefined;
    notify(divergenceMessage(this.store.value, e.timeS, revert?.which), 'error');
    if (revert) this.applySettings(revert.settings);
    else this.alpha.reset();
  }

  get predictor() {
    return this.predictors.for(this.store.value);
  }

  start(): void {
    const apply = (p: Partial<Settings>) => this.applySettings(p);
    wirePageInput({
      view: this.view,
      mouse: this.mouse,
      alpha: () => this.alpha,
      settings: () => this.store.value,
      applySettings: apply,
      stepper: this.stepper,
      replay: () => this.replay.start(),
      stopReplay: () => this.replay.stop(),
    });
    showActiveHand(this.mouse);
    const settings = { get: () => this.store.value, apply, replaceAll: apply };
    const form = buildSettingsForm(document.getElementById('settings-form') as HTMLFormElement, settings);
    const projector = buildProjectorSetup(document, { ...settings, storage: localStorage });
    const preset = wirePresetSwitch(document, settings);
    this.store.subscribe(() => (form(), projector(), preset()));
    wireLanguageSwitch((language) => apply({ language }));
    const legend = () => fillLegend(document.getElementById('legend'), currentLang());
    legend();
    onLangChange(legend);
    this.spidar.host.start();
    this.frames.start();
  }

  private hudSources() {
    const { alpha, stepper, view, mouse } = this;
    return {
      alpha,
      stepper,
      view,
      mouse,
      settings: this.store.value,
      spidar: this.spidar.host,
      manualClock: this.url.manualClock,
      workerRestarts: this.workerRestarts,
    };
  }

  /** A new Sim α (the model changed): the round's score goes on; the meshes, the mouse and the mind follow it. */
  private installWorld(next: SimAlpha): void {
    if (next !== this.alpha) {
      next.referee = this.alpha.referee;
      this.alpha.dispose();
      this.alpha = next;
    }
    next.referee.onTouch = (t) => showTouch(this.view, t);
    next.onFallen = (t) => {
      this.falls++;
      notify(fill(APP_TEXT.vhFell, { t: t.toFixed(3) }), 'info');
    };
    this.replay.recorder.clear();
    next.onStep = () => this.replay.recorder.sample(next);
    this.mouse.setGeometry(mouseGeometry(next, this.store.value.heightM));
    next.input = this.spidar.host.live ? this.spidar.host.source : this.mouse;
    this.view.setOptions(viewOptionsOf(this.store.value));
    this.buildView();
    this.stepper.restart();
    this.buildMind();
  }

  private buildView(): void {
    const eye = avatarEye(this.alpha.bodyPos('avatar', 'head'), this.store.value.camera);
    this.view.build(this.alpha.sim, eye, this.alpha.bodyPos('vh', 'chest'));
    this.view.update(this.alpha.sim);
  }

  private buildMind(): void {
    this.alpha.mind = buildMind(this.store.value, this.url, this.predictor);
  }

  /** Validated, handed to every part, saved; a part that refuses it puts everything back, and the refusal is in words. */
  applySettings(patch: Partial<Settings>): void {
    try {
      this.store.apply(patch);
    } catch (e) {
      if (e instanceof SettingsError || e instanceof ModelError) throw e;
      throw refusal(fill(APP_TEXT.notApplied, { error: (e as Error).message }));
    }
  }
}

const url = parseUrlOptions(location.search);

async function boot(): Promise<App> {
  const stored = loadSettings(localStorage);
  useLanguage(stored.settings.language);
  for (const e of url.errors) notify(e, 'error');
  if (stored.warning) notify(stored.warning, 'error');
  const mj = await loadEngineWithProgress(wasmUrl);
  const emulator = url.device === 'emulated' ? await createEmulator(url.manualClock, url.seed) : undefined;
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
    showFatal(fill(APP_TEXT.couldNotStart, { error: e instanceof Error ? e.message : String(e) }));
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
    step: (n) => need().stepper.step(n),
    touched: () => need().alpha.touchedSinceReset.touched(),
    score: () => ({ ...need().alpha.score }),
    events: () => need().alpha.mind?.events() ?? [],
    state: () => need().alpha.snapshot(),
    draw: () => need().frames.draw(),
    reset: () => need().alpha.reset(),
    punch: (p) => {
      const punch = need().alpha.punch({ ...p, peakSpeedMps: p.peakSpeedMps ?? need().store.value.punchPeakSpeedMps });
      return { arriveS: punch.startS + punch.durationS };
    },
    getSettings: () => ({ ...need().store.value }),
    applySettings: (patch) => need().applySettings(patch),
    screenPoint: (p) => need().view.screenPoint(p),
    compareSimBeta: async (steps) => {
      const a = need();
      await a.predictor.whenReady();
      return compareSimBeta(a.alpha, a.predictor, a.store.value.simBetaTimestepS, steps, (n) => a.stepper.step(n));
    },
    spidar: () => need().spidar.api,
    replay: {
      start: () => need().replay.start(),
      stop: () => need().replay.stop(),
      show: (i) => need().replay.show(i),
    },
    clock: () => {
      const { stepper, alpha, workerRestarts, falls } = need();
      const decisionLatenciesMs = [...(alpha.mind?.decisionLatenciesMs ?? [])];
      return { ...stepper.figures(), workerRestarts, falls, decisionLatenciesMs };
    },
  },
  ready,
);

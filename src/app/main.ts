// The page: loads MuJoCo with progress, builds Sim α and the view, runs the real-time (or manual) clock,
// wires the mouse, the HUD and the settings, and installs window.rvh.
import wasmUrl from '@mujoco/mujoco/mujoco.wasm?url';
import { layout } from '../body/layout';
import { HUMANS, humanRoles, type Side } from '../body/roles';
import type { PredictionResult } from '../mind/sim-beta';
import { add, toVec3, type Vec3 } from '../math/vec';
import { MouseSource, type MouseGeometry } from '../input/mouse-source';
import { fetchWithProgress, loadMujocoFromBytes, type Mujoco } from '../physics/load-mujoco';
import { DivergenceError, ModelError } from '../physics/sim';
import { Mind } from '../mind/mind';
import { seededRandom } from '../math/random';
import { WorkerPredictor } from '../mind/worker-predictor';
import { toThree } from '../render/frames';
import { View, type ViewOptions } from '../render/view';
import { RateMeter } from '../math/rate-meter';
import { formatHud, formatMindHud, formatSpidarHud } from '../ui/hud';
import { loadingDone, loadingProgress, notify, showFatal } from '../ui/messages';
import { buildSettingsForm } from '../ui/settings-form';
import { installAutomation } from './automation';
import { advanceAccumulator } from './clock';
import { controlGainsOf, loadSettings, mindParamsOf, MIND_KEYS, patchSettings, saveSettings, SCENE_KEYS, SPIDAR_KEYS, spidarSettingsOf, type Settings } from './settings';
import { SimAlpha } from './sim-alpha';
import { ContactLog } from '../physics/contact-log';
import { spidarApi, type SpidarApi } from '../devices/spidar/api';
import { fetchSpidarCore } from '../devices/spidar/core';
import { SpidarEmulator } from '../devices/spidar/emulator/emulator';
import { SpidarHost } from '../devices/spidar/host';
import { wireSpidarControls } from '../devices/spidar/page';
import { browserSerial } from '../devices/spidar/web-serial';
import { parseUrlOptions, type UrlOptions } from './url-options';

/** A click-punch aims this far beyond the surface point, so the fist lands rather than stops at the skin, m. */
const PUNCH_FOLLOW_THROUGH_M = 0.05;
/** The user camera sits this far behind the avatar's head (along +x, away from the VH), m. */
const USER_VIEW_BEHIND_HEAD_M = 0.3;
/** The avatar's eyes relative to its head's centre (it faces −x), m. */
const EYE_AHEAD_OF_HEAD_M = 0.06;
const EYE_ABOVE_HEAD_M = 0.03;
/** The V key's cycle of cameras. */
const NEXT_CAMERA: Record<Settings['camera'], Settings['camera']> = { user: 'side', side: 'projector', projector: 'user' };

class App {
  world!: SimAlpha;
  view!: View;
  mouse!: MouseSource;
  private accumulatorS = 0;
  private droppedS = 0;
  private lastFrameMs = performance.now();
  private readonly fps = new RateMeter();
  private readonly simRate = new RateMeter();
  private refreshForm: () => void = () => {};
  spidar!: SpidarHost;
  spidarApi!: SpidarApi;
  private refreshSpidar: () => void = () => {};
  /** Simulated time stepped with the SPIDAR-H attached: the SPIDAR-H host clock under the manual clock, ms. */
  private steppedMs = 0;

  predictor!: WorkerPredictor;
  private predictorScene = '';

  constructor(
    private readonly mj: Mujoco,
    public settings: Settings,
    private readonly url: UrlOptions,
    /** device=emulated: the emulated SPIDAR-H behind navigator.serial. */
    private readonly emulator: SpidarEmulator | undefined,
  ) {}

  get manualClock(): boolean {
    return this.url.manualClock;
  }

  start(): void {
    this.view = new View(document.getElementById('view') as HTMLCanvasElement, this.viewOptions());
    this.buildSpidar();
    this.buildWorld();
    this.wireInput();
    this.refreshForm = buildSettingsForm(document.getElementById('settings-form') as HTMLFormElement, () => this.settings, (p) => this.applySettings(p));
    this.spidar.start();
    requestAnimationFrame((t) => this.frame(t));
  }

  /** The SPIDAR-H host on Web Serial (or the emulated device), its buttons, and the switch between it and the mouse. */
  private buildSpidar(): void {
    this.spidar = new SpidarHost({
      serial: browserSerial(),
      module: () => fetchSpidarCore(),
      clock: this.manualClock ? () => this.steppedMs : () => performance.now(),
      settings: () => spidarSettingsOf(this.settings),
      storage: localStorage,
      guardHands: () => this.world.guardHands.avatar,
      notify,
      live: (live, why) => this.spidarLive(live, why),
      changed: () => this.refreshSpidar(),
    });
    this.spidarApi = spidarApi(this.spidar, this.emulator);
    // A demo without a device: the mouse moves the emulated grips, which move the avatar through the driver.
    this.emulator?.followHands((side) => {
      const p = this.mouse.handTarget(side)?.pos;
      return p && this.spidar.worldToGrip(side, p);
    });
    const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
    this.refreshSpidar = wireSpidarControls(
      this.spidar,
      { connect: byId('spidar-connect'), calibration: byId('spidar-calibration'), calibrate: byId('spidar-calibrate'), exportButton: byId('spidar-export'), importInput: byId('spidar-import') },
      document,
      notify,
    );
    this.refreshSpidar();
  }

  /** The avatar's hands follow the grips while the link is live, else the mouse (within a step of losing it). */
  private spidarLive(live: boolean, why: string): void {
    this.world.input = live ? this.spidar.source : this.mouse;
    notify(live ? 'SPIDAR-H: the avatar’s hands follow the grips.' : `SPIDAR-H: ${why}; the mouse drives the avatar’s hands.`, live ? 'info' : 'error');
    this.refreshSpidar();
  }

  private viewOptions(): ViewOptions {
    const s = this.settings;
    return { shadows: s.shadows, camera: s.camera, screen: { widthM: s.screenWidthM, heightM: s.screenHeightM, bottomM: s.screenBottomM, distanceM: s.screenDistanceM } };
  }

  private sceneOptions() {
    const s = this.settings;
    return { heightM: s.heightM, weightKg: s.weightKg, distanceM: s.distanceM ?? undefined, upperBody: s.upperBody, timestepS: s.timestepMs / 1000 };
  }

  /** (Re)generate the model from the settings and build Sim α, the meshes and the mouse geometry. */
  private buildWorld(): void {
    const next = new SimAlpha(this.mj, this.sceneOptions(), controlGainsOf(this.settings));
    this.world?.dispose();
    this.world = next;
    const geometry = this.mouseGeometry();
    if (this.mouse) this.mouse.setGeometry(geometry);
    else this.mouse = new MouseSource(geometry, this.settings.activeHand, this.settings.mouseDepthM);
    this.world.input = this.spidar.live ? this.spidar.source : this.mouse;
    this.view.setOptions(this.viewOptions());
    this.view.build(this.world.sim, this.avatarEye(), this.world.bodyPos('vh', 'chest'));
    this.view.update(this.world.sim);
    this.accumulatorS = 0;
    this.buildPredictor();
    this.buildMind();
  }

  /** Sim β lives in a worker with its own MuJoCo; it is rebuilt only when its model would differ. */
  private buildPredictor(): void {
    const scene = { ...this.sceneOptions(), timestepS: this.settings.simBetaTimestepS };
    const gains = controlGainsOf(this.settings);
    const key = JSON.stringify({ scene, gains });
    if (key === this.predictorScene) return;
    this.predictor?.dispose();
    this.predictor = new WorkerPredictor(scene, gains, wasmUrl, (message) => notify(`${message}; it restarts with the next prediction.`, 'error'));
    this.predictorScene = key;
  }

  /** The VH's mind, from the settings (predict=off in the URL turns reactions off whatever they say). */
  buildMind(): void {
    const params = { ...mindParamsOf(this.settings), predictionEnabled: this.settings.predictionEnabled && this.url.predict };
    this.world.mind = new Mind(params, this.predictor, seededRandom(this.url.seed), this.manualClock);
  }

  /**
   * The user's viewpoint at the avatar's eyes: for the projector exactly there (life-size needs the true
   * eye), for the user view a little behind the head so the avatar's own arms are in view.
   */
  private avatarEye(): [number, number, number] {
    const head = this.world.bodyPos('avatar', 'head');
    const eye: [number, number, number] = [head[0] - EYE_AHEAD_OF_HEAD_M, head[1], head[2] + EYE_ABOVE_HEAD_M];
    if (this.settings.camera !== 'projector') eye[0] += EYE_AHEAD_OF_HEAD_M + USER_VIEW_BEHIND_HEAD_M;
    return eye;
  }

  private mouseGeometry(): MouseGeometry {
    const sim = this.world.sim;
    const shoulder = (side: Side): Vec3 => toVec3(sim.origin(sim.bodyId('avatar', `${side}_upper_arm`), new Float64Array(3)));
    const lay = layout(this.settings.heightM);
    return {
      avatarX: this.world.bodyPos('avatar', 'waist')[0],
      shoulders: { left: shoulder('left'), right: shoulder('right') },
      reachM: 0.95 * (lay.armLengthM - lay.place.hand.geomPos[2] * -1),
    };
  }

  applySettings(patch: Partial<Settings>): void {
    const next = patchSettings(this.settings, patch);
    const rebuild = Object.keys(patch).some((k) => SCENE_KEYS.has(k as keyof Settings) && next[k as keyof Settings] !== this.settings[k as keyof Settings]);
    const previous = this.settings;
    this.settings = next;
    try {
      if (rebuild) this.buildWorld();
      else {
        this.view.setOptions(this.viewOptions());
        if (Object.keys(patch).some((k) => MIND_KEYS.has(k))) this.buildMind();
      }
      if (patch.camera !== undefined && patch.camera !== previous.camera) this.view.build(this.world.sim, this.avatarEye(), this.world.bodyPos('vh', 'chest'));
    } catch (e) {
      this.settings = previous;
      this.buildWorld();
      throw e instanceof ModelError ? e : new Error(`settings not applied: ${(e as Error).message}`);
    }
    this.mouse.activeHand = next.activeHand;
    this.mouse.depthM = next.mouseDepthM;
    saveSettings(localStorage, next);
    if (Object.keys(patch).some((k) => SPIDAR_KEYS.has(k))) this.spidar.settingsChanged();
    this.refreshForm();
    this.updateHandButton();
  }

  /** A divergence is reported, both humans are reset, and the app runs on. */
  private diverged(e: unknown): never {
    if (e instanceof DivergenceError) {
      notify(`${e.message}; both humans were reset to guard.`, 'error');
      this.world.reset();
    }
    throw e;
  }

  /** After each step while a SPIDAR-H is attached: its contacts feed the FORCE stream. */
  private spidarStep(): void {
    const dtMs = this.world.timestep * 1000;
    this.steppedMs += dtMs;
    this.spidar.afterStep(dtMs, this.world.contacts);
  }

  /** Real-time stepping: never waits (a prediction's result is used when it arrives). One at a time with a SPIDAR-H. */
  private stepNow(n: number) {
    try {
      if (!this.spidar.engaged) return this.world.step(n);
      for (let i = 0; i < n; i++) {
        this.world.step(1);
        this.spidarStep();
      }
    } catch (e) {
      return this.diverged(e);
    }
  }

  /**
   * rvh.step: under the manual clock a due prediction is awaited, so runs are deterministic. With a SPIDAR-H
   * attached (or emulated) it steps one at a time, and a manual-clock emulated device ticks in lockstep.
   */
  async step(n: number) {
    try {
      if (!this.spidar.engaged && !this.emulator) return await this.world.stepAwaitingMind(n);
      const log = new ContactLog();
      for (let i = 0; i < n; i++) {
        const t = this.world.time;
        await this.world.stepAwaitingMind(1);
        log.record(t, this.world.contacts);
        this.spidarStep();
        if (this.emulator?.clock === 'manual') await this.emulator.advance(this.world.timestep * 1000);
      }
      return log.touched();
    } catch (e) {
      return this.diverged(e);
    }
  }

  private frame(nowMs: number): void {
    const elapsedS = (nowMs - this.lastFrameMs) / 1000;
    this.lastFrameMs = nowMs;
    this.fps.add(nowMs, 1);
    if (!this.manualClock) {
      const dt = this.world.sim.timestep;
      const adv = advanceAccumulator(this.accumulatorS, elapsedS, dt, this.settings.maxLagPerFrameMs / 1000);
      this.accumulatorS = adv.accumulatorS;
      this.droppedS += adv.droppedS;
      try {
        this.stepNow(adv.steps);
      } catch (e) {
        if (!(e instanceof DivergenceError)) notify(`simulation error: ${(e as Error).message}`, 'error');
      }
      this.simRate.add(nowMs, adv.steps * dt);
    }
    this.view.update(this.world.sim);
    const mind = this.world.mind?.snapshot();
    this.view.setOverlay(this.settings.overlay && mind ? mind.handPath : [], this.settings.overlay ? mind?.decision?.pos : undefined);
    this.view.render();
    this.drawHud();
    requestAnimationFrame((t) => this.frame(t));
  }

  private drawHud(): void {
    const st = this.world.stepMicros.summary();
    const hud = document.getElementById('hud');
    if (!hud) return;
    hud.textContent = formatHud({
      fps: this.fps.rate(),
      stepMeanUs: st.mean,
      stepP99Us: st.p99,
      realTimeFactor: this.manualClock ? 0 : this.simRate.rate(),
      droppedS: this.droppedS,
      clock: this.manualClock ? 'manual' : 'real time',
      simTimeS: this.world.time,
      input: this.world.input === this.mouse ? `${this.mouse.name} (${this.mouse.activeHand} hand, plane ${this.mouse.depthM.toFixed(2)} m)` : this.world.input.name,
    }) + '\n' + formatMindHud(this.world.mind?.snapshot(), this.world.mind?.params.predictionEnabled ?? false) + '\n' + formatSpidarHud(this.spidar.status());
  }

  private ndc(ev: MouseEvent): [number, number] {
    const r = this.view.canvas.getBoundingClientRect();
    return [((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1];
  }

  private updateHandButton(): void {
    const b = document.getElementById('switch-hand');
    if (b) b.textContent = `Active hand: ${this.mouse.activeHand}`;
  }

  private wireInput(): void {
    const canvas = this.view.canvas;
    canvas.addEventListener('pointermove', (ev) => {
      const ray = this.view.pointerRay(...this.ndc(ev));
      this.mouse.pointerMoved(ray.origin, ray.dir);
    });
    canvas.addEventListener('pointerleave', () => this.mouse.release());
    canvas.addEventListener('pointerdown', (ev) => {
      if (ev.button !== 0) return;
      const [x, y] = this.ndc(ev);
      const picked = this.view.pickVh(x, y);
      const ray = this.view.pointerRay(x, y);
      const target = picked ? add(picked.point, picked.dir.map((d) => d * PUNCH_FOLLOW_THROUGH_M) as Vec3) : this.mouse.planePoint(ray.origin, ray.dir);
      if (!target) return;
      this.world.punch({ hand: this.mouse.activeHand, target, peakSpeedMps: this.settings.punchPeakSpeedMps });
    });
    canvas.addEventListener(
      'wheel',
      (ev) => {
        ev.preventDefault();
        this.applySettings({ mouseDepthM: this.mouse.changeDepth(ev.deltaY > 0 ? -0.02 : 0.02) });
      },
      { passive: false },
    );
    const switchHand = () => this.applySettings({ activeHand: this.mouse.switchHand() });
    document.getElementById('switch-hand')?.addEventListener('click', switchHand);
    document.getElementById('reset')?.addEventListener('click', () => this.world.reset());
    window.addEventListener('keydown', (ev) => {
      if (ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
      const key = ev.key.toLowerCase();
      if (key === 'h') switchHand();
      else if (key === 'r') this.world.reset();
      else if (key === 'v') this.applySettings({ camera: NEXT_CAMERA[this.settings.camera] });
    });
    this.updateHandButton();
  }

  /**
   * Sim β fidelity check: the worker predicts `steps` of its steps from Sim α's current state under Sim α's
   * own controls; Sim α then takes the same time; the largest difference of any body's position. Needs the
   * VH's mind off (its reactions would change the controls) and, for a bit-exact answer, Δt1 = Δt0.
   */
  async compareSimBeta(steps: number): Promise<{ steps: number; maxDifferenceM: number; betaTimestepS: number }> {
    if (this.world.mind?.params.predictionEnabled) throw new Error('compareSimBeta needs the VH mind off (predict=off or predictionEnabled = false)');
    await this.predictor.whenReady();
    const w = this.world;
    const dt1 = this.settings.simBetaTimestepS;
    const stride = Math.round(dt1 / w.timestep);
    if (Math.abs(stride * w.timestep - dt1) > 1e-12) throw new Error(`Δt1 (${dt1} s) must be a whole multiple of Δt0 (${w.timestep} s)`);
    const record = HUMANS.flatMap((human) => humanRoles(this.settings.upperBody).map((role) => ({ human, role })));
    const req = { id: -1, state: w.getState(), realTimeS: w.time, vhReaches: [], handPlans: w.handPlans(w.time), horizonS: steps * dt1, mediumWindowS: 10, record };
    const result = await new Promise<PredictionResult>((resolve, reject) => this.predictor.request(req, { onResult: resolve, onError: (m) => reject(new Error(m)) }));
    const beta = result.trajectory ?? [];
    let worst = 0;
    for (const row of beta) {
      await this.world.stepAwaitingMind(stride);
      const alpha = record.flatMap((b) => w.bodyPos(b.human, b.role));
      alpha.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - row[k]))));
    }
    return { steps: beta.length, maxDifferenceM: worst, betaTimestepS: dt1 };
  }

  screenPoint(p: Vec3): { x: number; y: number } {
    const v = toThree(p).project(this.view.camera);
    const r = this.view.canvas.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }
}

async function boot(): Promise<App> {
  const url = parseUrlOptions(location.search);
  for (const e of url.errors) notify(e, 'error');
  const stored = loadSettings(localStorage);
  if (stored.warning) notify(stored.warning, 'error');
  loadingProgress('Loading the MuJoCo physics engine…', 0);
  const bytes = await fetchWithProgress(wasmUrl, (loaded, total) =>
    loadingProgress(`Loading the MuJoCo physics engine… ${(loaded / 1e6).toFixed(1)}${total ? ` / ${(total / 1e6).toFixed(1)}` : ''} MB`, total ? loaded / total : undefined),
  );
  loadingProgress('Compiling the physics engine…');
  const mj = await loadMujocoFromBytes(bytes);
  const emulator = url.device === 'emulated' ? await SpidarEmulator.create(await fetchSpidarCore(), { clock: url.manualClock ? 'manual' : 'realtime', seed: url.seed }) : undefined;
  emulator?.installAsNavigatorSerial(navigator);
  loadingProgress('Building the two humans…');
  const app = new App(mj, stored.settings, url, emulator);
  app.start();
  loadingProgress('Starting Sim β, the prediction worker…');
  await app.predictor.whenReady();
  loadingDone();
  return app;
}

const url = parseUrlOptions(location.search);
let app: App | undefined;
const ready = boot().then(
  (a) => {
    app = a;
  },
  (e: unknown) => {
    const msg = e instanceof Error ? e.message : String(e);
    showFatal(`The virtual human could not start.\n\n${msg}\n\nReload the page to try again; if it keeps failing, check that the server is running (npm start).`);
    throw e;
  },
);
const need = (): App => {
  if (!app) throw new Error('rvh is not ready yet: await rvh.ready');
  return app;
};
installAutomation(
  {
    seed: url.seed,
    manualClock: url.manualClock,
    step: (n) => need().step(n),
    events: () => need().world.mind?.events() ?? [],
    state: () => need().world.state(),
    reset: () => need().world.reset(),
    punch: (p) => {
      const punch = need().world.punch({ hand: p.hand, target: p.target, duration: p.duration, peakSpeedMps: need().settings.punchPeakSpeedMps });
      return { arriveS: punch.startS + punch.durationS };
    },
    getSettings: () => ({ ...need().settings }),
    applySettings: (patch) => need().applySettings(patch),
    screenPoint: (p) => need().screenPoint(p),
    compareSimBeta: (steps) => need().compareSimBeta(steps),
    spidar: () => need().spidarApi,
  },
  ready,
);

// The replay of the last exchange on the page: it keeps Sim α's recent frames, and while a replay plays, Sim α is
// paused and the view poses every geom from the recorded frame (with that moment's prediction overlay).
import { notify } from '../ui/messages';
import type { View } from '../render/view';
import type { SimAlpha } from '../game/sim-alpha';
import type { Stepper } from '../game/stepper';
import { REPLAY_TEXT, ReplayPlayer, ReplayRecorder, type ReplayFrame } from './replay';

export interface ReplayParts {
  view: View;
  stepper: Stepper;
  alpha: () => SimAlpha;
  /** The prediction overlay is drawn. */
  overlay: () => boolean;
}

export class ReplayController {
  /** Sim α's recent frames (the world records one each step). */
  readonly recorder = new ReplayRecorder();
  private player: ReplayPlayer | undefined;
  private pausedBefore = false;

  constructor(private readonly p: ReplayParts) {}

  get playing(): boolean {
    return this.player !== undefined;
  }

  /** Replay the last exchange; the number of frames, 0 if there is nothing to replay (the page says so). */
  start(): number {
    const starts = (this.p.alpha().mind?.events() ?? []).flatMap((e) => (e.kind === 'prediction' ? [e.t] : []));
    const frames = this.recorder.lastExchange(starts);
    if (!frames.length) {
      notify(REPLAY_TEXT.nothing, 'info');
      return 0;
    }
    if (!this.player) this.pausedBefore = this.p.stepper.paused;
    this.p.stepper.paused = true;
    this.player = new ReplayPlayer(frames);
    document.body.classList.add('replaying');
    return frames.length;
  }

  stop(): void {
    if (!this.player) return;
    this.player = undefined;
    this.p.stepper.paused = this.pausedBefore;
    document.body.classList.remove('replaying');
  }

  /** The frame loop: pose the replay's frame at nowMs; false when none plays (it ends when its frames do). */
  frame(nowMs: number, timeScale: number): boolean {
    const f = this.player?.frameAt(nowMs, timeScale);
    if (this.player && !f) this.stop();
    if (!f) return false;
    this.pose(f);
    return true;
  }

  /** rvh.replay.show: hold frame i and draw it now; its time, its bodies, and how far the drawn geoms are from them, m. */
  show(i: number): { t: number; bodies: ReplayFrame['bodies']; drawnErrorM: number } {
    if (!this.player) throw new Error('no replay is playing: call rvh.replay.start() first');
    const f = this.player.hold(i);
    this.pose(f);
    this.p.view.render();
    return { t: f.t, bodies: f.bodies, drawnErrorM: this.p.view.drawnDistance(this.allGeoms(), f.xpos) };
  }

  private pose(f: ReplayFrame): void {
    const overlay = this.p.overlay();
    this.p.view.setGaze(f.gaze);
    this.p.view.poseGeoms(this.allGeoms(), f.xpos, f.xmat);
    this.p.view.setOverlay(overlay ? f.paths : [], overlay ? f.contact : undefined);
  }

  private allGeoms(): number[] {
    return this.p
      .alpha()
      .sim.geoms()
      .map((_g, i) => i);
  }
}

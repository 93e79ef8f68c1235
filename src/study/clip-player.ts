// The study's view and its replay of a clip: the user's fixed camera (the same for every clip), the avatar hidden,
// the VH's meshes posed from the recorded geoms frame by frame; nothing is re-simulated.
import { DEFAULT_SCENE } from '../body/mjcf';
import { SimAlpha } from '../game/sim-alpha';
import type { Mujoco } from '../physics/load-mujoco';
import { avatarEye } from '../render/eye';
import { View } from '../render/view';
import { shownUntilS } from './clip';
import type { RecordedClip } from './record';
import { el } from './study-dom';

export interface ReplayCheck {
  frames: number;
  /** The largest distance between a drawn VH mesh and its recorded geom position, m. */
  maxDifference: number;
  avatarMeshesDrawn: number;
}

export class ClipPlayer {
  private readonly view: View;
  /** The play() in progress; a newer one, or stop(), ends it. */
  private playing = 0;

  constructor(mj: Mujoco) {
    // A world in its starting pose builds the meshes and places the camera; the clips then pose the meshes.
    const stage = new SimAlpha(mj, DEFAULT_SCENE);
    this.view = new View(el('view') as HTMLCanvasElement, {
      shadows: false,
      camera: 'user',
      screen: { widthM: 1.6, heightM: 1.2, bottomM: 0.5, distanceM: 1.2 },
      showAvatar: false,
    });
    this.view.build(stage.sim, avatarEye(stage.bodyPos('avatar', 'head'), 'user'), stage.bodyPos('vh', 'chest'));
    this.view.update(stage.sim);
    stage.dispose();
    window.addEventListener('resize', () => this.view.render());
  }

  /** Play a clip once, in real time, up to the trial's share of the punch (or until stop()). */
  play(clip: RecordedClip, occlusion: number): Promise<void> {
    const endS = shownUntilS(clip, occlusion);
    const last = clip.frames.reduce((n, f, i) => (f.t <= endS ? i : n), 0);
    const playing = ++this.playing;
    return new Promise((resolve) => {
      const t0 = performance.now();
      const draw = () => {
        if (playing !== this.playing) return resolve();
        const i = Math.min(last, Math.floor((performance.now() - t0) / 1000 / clip.dtS));
        this.poseFrame(clip, i);
        this.view.render();
        if (i < last) requestAnimationFrame(draw);
        else resolve();
      };
      requestAnimationFrame(draw);
    });
  }

  /** The clip playing stops where it is. */
  stop(): void {
    this.playing++;
  }

  /** Every frame of a clip drawn as a trial draws it, without the clock, each compared with its recording. */
  replayCheck(clip: RecordedClip): ReplayCheck {
    let maxDifference = 0;
    clip.geomFrames.forEach((frame, i) => {
      this.poseFrame(clip, i);
      this.view.render();
      maxDifference = Math.max(maxDifference, this.view.drawnDistance(clip.geomIds, frame.xpos));
    });
    return { frames: clip.geomFrames.length, maxDifference, avatarMeshesDrawn: this.view.visibleMeshes('avatar') };
  }

  private poseFrame(clip: RecordedClip, i: number): void {
    this.view.setGaze(clip.geomFrames[i].gaze);
    this.view.poseGeoms(clip.geomIds, clip.geomFrames[i].xpos, clip.geomFrames[i].xmat);
  }
}

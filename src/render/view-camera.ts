// The view's camera: where it sits for each view, its projection (the life-size off-axis frustum for the
// projector), and where a world point lands on the page.
import * as THREE from 'three';
import type { Vec3 } from '../math/vec';
import { toThree } from './frames';
import { offAxisFrustum, type ProjectionScreen } from './projection';

/** user: the avatar's view; side: an onlooker's; projector: life-size through the calibrated screen. */
export type CameraMode = 'user' | 'side' | 'projector';

/** The page rectangle a canvas takes (its client rect), CSS px. */
export type PageRect = Pick<DOMRectReadOnly, 'left' | 'top' | 'width' | 'height'>;

export class ViewCamera {
  readonly camera = new THREE.PerspectiveCamera(70, 1, 0.02, 50);
  private eyeAt: Vec3 = [0, 0, 0];

  constructor(
    private mode: CameraMode,
    private screen: ProjectionScreen,
  ) {}

  /** The avatar's eye (MuJoCo world) the camera was last placed from. */
  get eye(): Vec3 {
    return this.eyeAt;
  }

  choose(mode: CameraMode, screen: ProjectionScreen): void {
    this.mode = mode;
    this.screen = screen;
    this.applyProjection();
  }

  /** Place the camera for the two humans' eye and chest (MuJoCo world). */
  place(avatarEye: Vec3, vhChest: Vec3): void {
    this.eyeAt = avatarEye;
    if (this.mode === 'projector') {
      // Straight at the screen plane (the avatar faces −x); the frustum does the off-axis part.
      this.camera.position.copy(toThree(avatarEye));
      this.camera.lookAt(toThree([avatarEye[0] - 1, avatarEye[1], avatarEye[2]]));
      this.applyProjection();
    } else if (this.mode === 'user') {
      this.camera.position.copy(toThree(avatarEye));
      this.camera.lookAt(toThree([vhChest[0], vhChest[1], (vhChest[2] + avatarEye[2]) / 2]));
    } else {
      const mid = toThree([(avatarEye[0] + vhChest[0]) / 2, 0, 1.1]);
      this.camera.position.copy(mid.clone().add(new THREE.Vector3(0, 0.4, 2.6)));
      this.camera.lookAt(mid);
    }
    // Picking and screenPoint use the camera's matrices before the next frame draws.
    this.camera.updateMatrixWorld();
  }

  /** The canvas's width over its height. */
  setAspect(aspect: number): void {
    this.camera.aspect = aspect;
    this.applyProjection();
  }

  /** Where a MuJoCo world point falls on the page, for a canvas at `rect`, CSS px. */
  screenPoint(p: Vec3, rect: PageRect): { x: number; y: number } {
    const v = toThree(p).project(this.camera);
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  }

  /**
   * Each camera's projection, set whenever it is chosen: the life-size frustum for the projector (the eye's right
   * is the world's +y for the avatar, which faces −x), else the perspective camera's own (a view chosen after the
   * projector's once kept its off-axis frustum).
   */
  private applyProjection(): void {
    if (this.mode !== 'projector') {
      this.camera.updateProjectionMatrix();
      return;
    }
    const f = offAxisFrustum(this.screen, this.eyeAt[1], this.eyeAt[2], this.camera.near);
    this.camera.projectionMatrix.makePerspective(f.left, f.right, f.top, f.bottom, f.near, this.camera.far);
    this.camera.projectionMatrixInverse.copy(this.camera.projectionMatrix).invert();
  }
}

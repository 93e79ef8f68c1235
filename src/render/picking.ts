// The pointer's ray from the camera, and the body it meets: the mouse input aims along the ray, and a click picks
// a VH body to punch.
import * as THREE from 'three';
import type { HumanId, Role } from '../body/roles';
import { fromThree } from './frames';

export interface PickedPoint {
  human: HumanId;
  role: Role;
  /** MuJoCo world point on the surface. */
  point: [number, number, number];
  /** Unit ray direction (MuJoCo world). */
  dir: [number, number, number];
}

export class Picker {
  private readonly raycaster = new THREE.Raycaster();

  constructor(private readonly camera: THREE.Camera) {}

  /** The pointer's ray in MuJoCo world coordinates (ndc in [-1, 1]²). */
  pointerRay(ndcX: number, ndcY: number): { origin: [number, number, number]; dir: [number, number, number] } {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.camera);
    const { origin, direction } = this.raycaster.ray;
    const o = fromThree(origin);
    const tip = fromThree(origin.clone().add(direction));
    return { origin: o, dir: [tip[0] - o[0], tip[1] - o[1], tip[2] - o[2]] };
  }

  /** The nearest of a human's meshes (userData.role: its body) under the pointer, if any. */
  pick(ndcX: number, ndcY: number, human: HumanId, meshes: THREE.Object3D[]): PickedPoint | undefined {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.camera);
    const hit = this.raycaster.intersectObjects(meshes, false)[0];
    if (!hit) return undefined;
    const o = fromThree(this.raycaster.ray.origin);
    const p = fromThree(hit.point);
    const len = Math.hypot(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
    return {
      human,
      role: hit.object.userData.role as Role,
      point: p,
      dir: [(p[0] - o[0]) / len, (p[1] - o[1]) / len, (p[2] - o[2]) / len],
    };
  }
}

// The prediction overlay: the extrapolated user-hand paths (one per ensemble member: the fan) and the predicted
// contact point, drawn in the MuJoCo-frame group.
import * as THREE from 'three';

export class PredictionOverlay {
  private readonly handPath = new THREE.LineSegments(
    new THREE.BufferGeometry(),
    new THREE.LineBasicMaterial({ color: 0xffd040 }),
  );
  private readonly contactMark = new THREE.Mesh(
    new THREE.SphereGeometry(0.025, 16, 10),
    new THREE.MeshBasicMaterial({ color: 0xff3030 }),
  );

  constructor(world: THREE.Object3D) {
    // Its geometry changes every frame; a bounding sphere computed once would cull it wrongly.
    this.handPath.frustumCulled = false;
    world.add(this.handPath, this.contactMark);
  }

  /** The paths (MuJoCo world points) and the contact point; none: nothing drawn. */
  set(paths: readonly (readonly ArrayLike<number>[])[], contact: ArrayLike<number> | undefined): void {
    const segments = paths.flatMap((path) => path.slice(1).flatMap((p, i) => [path[i], p]));
    const flat = new Float32Array(segments.length * 3);
    segments.forEach((p, i) => flat.set([p[0], p[1], p[2]], 3 * i));
    this.handPath.geometry.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    this.handPath.visible = segments.length > 0;
    this.contactMark.visible = contact !== undefined;
    if (contact) this.contactMark.position.set(contact[0], contact[1], contact[2]);
  }
}

// The one place where MuJoCo's z-up world meets three.js's y-up world.
import * as THREE from 'three';

/** A group whose children are placed in MuJoCo world coordinates (z up, metres). */
export function mujocoFrameGroup(): THREE.Group {
  const g = new THREE.Group();
  g.rotation.x = -Math.PI / 2;
  g.updateMatrixWorld();
  return g;
}

/** MuJoCo world point → three.js world point. */
export function toThree(p: ArrayLike<number>): THREE.Vector3 {
  return new THREE.Vector3(p[0], p[2], -p[1]);
}

/** three.js world point → MuJoCo world point. */
export function fromThree(v: THREE.Vector3): [number, number, number] {
  return [v.x, -v.z, v.y];
}

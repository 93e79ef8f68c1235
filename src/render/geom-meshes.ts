// The collision geoms as meshes, one per MuJoCo geom (ellipsoids; the torque VH's soles are boxes; the floor): the
// physics display draws them, and they stay posed while hidden, for picking and the replay's check of what is drawn.
import * as THREE from 'three';
import type { HumanId, Role } from '../body/roles';
import type { Sim } from '../physics/sim';
import { fromThree } from './frames';

interface GeomMesh {
  mesh: THREE.Mesh;
  geom: number;
  /** The geom's half-axes, the unit shape's scale (1, 1, 1 for the floor, whose plane has its size). */
  size: Float64Array;
  human?: HumanId;
  /** Drawn in the physics display. */
  shown: boolean;
}

export class GeomMeshes {
  private meshes: GeomMesh[] = [];
  private readonly m4 = new THREE.Matrix4();

  constructor(private readonly world: THREE.Object3D) {}

  get count(): number {
    return this.meshes.length;
  }

  /**
   * Replace the meshes with the sim's geoms'. fromAvatarEyes: the camera sits at the avatar's eyes, which see
   * its own body see-through; showAvatar false: the avatar is not drawn.
   */
  build(sim: Sim, fromAvatarEyes: boolean, showAvatar: boolean): void {
    for (const { mesh } of this.meshes) {
      this.world.remove(mesh);
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    this.meshes = [];
    const sphere = new THREE.SphereGeometry(1, 32, 20);
    const box = new THREE.BoxGeometry(2, 2, 2);
    sim.geoms().forEach((g, i) => {
      let shown = true;
      const colour = new THREE.Color(g.rgba[0], g.rgba[1], g.rgba[2]);
      let mesh: THREE.Mesh;
      if (g.type === sim.geomTypePlane) {
        mesh = new THREE.Mesh(
          new THREE.PlaneGeometry(2 * g.size[0], 2 * g.size[1]),
          new THREE.MeshStandardMaterial({ color: colour, roughness: 0.95 }),
        );
        mesh.receiveShadow = true;
      } else {
        const ownView = g.body?.human === 'avatar' && fromAvatarEyes;
        const material = new THREE.MeshStandardMaterial({
          color: colour,
          roughness: 0.6,
          transparent: ownView,
          opacity: ownView ? 0.55 : 1,
        });
        mesh = new THREE.Mesh(g.type === sim.geomTypeBox ? box : sphere, material);
        mesh.castShadow = true;
        mesh.receiveShadow = !ownView;
        mesh.userData = { human: g.body?.human, role: g.body?.role };
        // From the avatar's eyes its own head and chest would fill the screen; the user sees their arms.
        const hidden = g.body?.human === 'avatar' && !showAvatar;
        shown = !hidden && !(ownView && (g.body?.role === 'head' || g.body?.role === 'chest'));
      }
      mesh.matrixAutoUpdate = false;
      this.world.add(mesh);
      const size = g.type === sim.geomTypePlane ? new Float64Array([1, 1, 1]) : g.size;
      this.meshes.push({ mesh, geom: i, size, human: g.body?.human, shown });
    });
  }

  /** The physics display draws the humans' geoms; the floor is always drawn. */
  setDisplay(physics: boolean): void {
    for (const m of this.meshes) m.mesh.visible = m.human === undefined || (physics && m.shown);
  }

  /** Pose every mesh from all geoms' poses (3 and 9 numbers per geom). */
  pose(xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    for (const { mesh, geom, size } of this.meshes) {
      const [p, r] = [3 * geom, 9 * geom];
      const [sx, sy, sz] = [size[0], size[1], size[2]];
      this.m4.set(
        xmat[r] * sx,
        xmat[r + 1] * sy,
        xmat[r + 2] * sz,
        xpos[p],
        xmat[r + 3] * sx,
        xmat[r + 4] * sy,
        xmat[r + 5] * sz,
        xpos[p + 1],
        xmat[r + 6] * sx,
        xmat[r + 7] * sy,
        xmat[r + 8] * sz,
        xpos[p + 2],
        0,
        0,
        0,
        1,
      );
      mesh.matrix.copy(this.m4);
    }
  }

  /** The VH's head geom and its half-axes. */
  vhHead(): { geom: number; size: Float64Array } | undefined {
    return this.meshes.find((m) => m.human === 'vh' && m.mesh.userData.role === 'head');
  }

  /** A human's meshes, for picking. */
  of(human: HumanId): THREE.Mesh[] {
    return this.meshes.filter((m) => m.mesh.userData.human === human).map((m) => m.mesh);
  }

  /** The materials of a body's meshes. */
  materialsOf(human: HumanId, role: Role): THREE.MeshStandardMaterial[] {
    return this.meshes
      .filter(({ mesh }) => mesh.userData.human === human && mesh.userData.role === role)
      .map(({ mesh }) => mesh.material as THREE.MeshStandardMaterial);
  }

  /** How many of a human's meshes are drawn. */
  visible(human: HumanId): number {
    return this.meshes.filter((m) => m.mesh.visible && m.human === human).length;
  }

  /**
   * The largest distance between where some geoms' meshes are drawn (their world transforms, read back into MuJoCo's
   * frame) and the positions given: a replay's check against its recording, m.
   */
  drawnDistance(geoms: readonly number[], xpos: ArrayLike<number>): number {
    const at = new THREE.Vector3();
    return Math.max(
      0,
      ...geoms.map((g, k) => {
        const m = this.meshes.find((e) => e.geom === g);
        if (!m) return Infinity;
        const p = fromThree(at.setFromMatrixPosition(m.mesh.matrixWorld));
        return Math.hypot(p[0] - xpos[3 * k], p[1] - xpos[3 * k + 1], p[2] - xpos[3 * k + 2]);
      }),
    );
  }
}

// The three.js view: one mesh per MuJoCo geom (ellipsoids, floor), posed from geom_xpos/xmat every frame.
import * as THREE from 'three';
import type { HumanId, Role } from '../body/roles';
import type { Sim } from '../physics/sim';
import { fromThree, mujocoFrameGroup, toThree } from './frames';
import type { Quality } from './adaptive-quality';
import { offAxisFrustum, type ProjectionScreen } from './projection';

export interface ViewOptions {
  shadows: boolean;
  /** user: the avatar's view; side: an onlooker's; projector: life-size through the calibrated screen. */
  camera: 'user' | 'side' | 'projector';
  screen: ProjectionScreen;
  /** Draw the avatar (default); the legibility study's clips show the VH alone, as the paper's did. */
  showAvatar?: boolean;
}

export interface PickedPoint {
  human: HumanId;
  role: Role;
  /** MuJoCo world point on the surface. */
  point: [number, number, number];
  /** Unit ray direction (MuJoCo world). */
  dir: [number, number, number];
}

/** How long a hit body glows, ms, and in what colour. */
const FLASH_MS = 400;
const FLASH_COLOUR = 0xff2010;

export class View {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(70, 1, 0.02, 50);
  private readonly world = mujocoFrameGroup();
  private meshes: { mesh: THREE.Mesh; geom: number; size: Float64Array }[] = [];
  private readonly raycaster = new THREE.Raycaster();
  private readonly sun: THREE.DirectionalLight;
  private readonly m4 = new THREE.Matrix4();
  private readonly handPath = new THREE.LineSegments(
    new THREE.BufferGeometry(),
    new THREE.LineBasicMaterial({ color: 0xffd040 }),
  );
  private readonly contactMark = new THREE.Mesh(
    new THREE.SphereGeometry(0.025, 16, 10),
    new THREE.MeshBasicMaterial({ color: 0xff3030 }),
  );

  constructor(
    readonly canvas: HTMLCanvasElement,
    private opts: ViewOptions,
  ) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.scene.background = new THREE.Color(0x20242b);
    this.scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x40382f, 1.1));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    this.sun.position.set(1.5, 4, 2.5);
    this.sun.target.position.set(0.4, 0.8, 0);
    this.sun.shadow.mapSize.set(1024, 1024);
    Object.assign(this.sun.shadow.camera, { left: -2, right: 2, top: 2, bottom: -2, near: 0.5, far: 10 });
    this.scene.add(this.sun, this.sun.target, this.world);
    this.handPath.frustumCulled = false;
    this.world.add(this.handPath, this.contactMark);
    this.setOptions(opts);
  }

  setOptions(opts: ViewOptions): void {
    this.opts = opts;
    this.applyProjection();
    this.renderer.shadowMap.enabled = opts.shadows;
    this.sun.castShadow = opts.shadows;
    this.scene.traverse((o) => {
      if (o instanceof THREE.Mesh) (o.material as THREE.Material).needsUpdate = true;
    });
  }

  /** Build meshes for the sim's geoms (on load and whenever the model is regenerated). */
  build(sim: Sim, avatarEyeM: [number, number, number], vhChestM: [number, number, number]): void {
    for (const { mesh } of this.meshes) {
      this.world.remove(mesh);
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    this.meshes = [];
    const sphere = new THREE.SphereGeometry(1, 32, 20);
    sim.geoms().forEach((g, i) => {
      const colour = new THREE.Color(g.rgba[0], g.rgba[1], g.rgba[2]);
      let mesh: THREE.Mesh;
      if (g.type === sim.geomTypePlane) {
        mesh = new THREE.Mesh(
          new THREE.PlaneGeometry(2 * g.size[0], 2 * g.size[1]),
          new THREE.MeshStandardMaterial({ color: colour, roughness: 0.95 }),
        );
        mesh.receiveShadow = true;
      } else {
        const ownView = g.body?.human === 'avatar' && this.opts.camera !== 'side';
        const material = new THREE.MeshStandardMaterial({
          color: colour,
          roughness: 0.6,
          transparent: ownView,
          opacity: ownView ? 0.55 : 1,
        });
        mesh = new THREE.Mesh(sphere, material);
        mesh.castShadow = true;
        mesh.receiveShadow = !ownView;
        mesh.userData = { human: g.body?.human, role: g.body?.role };
        // From the avatar's eyes its own head and chest would fill the screen; the user sees their arms.
        const hidden = g.body?.human === 'avatar' && this.opts.showAvatar === false;
        mesh.visible = !hidden && !(ownView && (g.body?.role === 'head' || g.body?.role === 'chest'));
      }
      mesh.matrixAutoUpdate = false;
      this.world.add(mesh);
      this.meshes.push({ mesh, geom: i, size: g.type === sim.geomTypePlane ? new Float64Array([1, 1, 1]) : g.size });
    });
    this.placeCamera(avatarEyeM, vhChestM);
  }

  private eye: [number, number, number] = [0, 0, 0];

  private placeCamera(avatarEye: [number, number, number], vhChest: [number, number, number]): void {
    this.eye = avatarEye;
    if (this.opts.camera === 'projector') {
      // Straight at the screen plane (the avatar faces −x); the frustum does the off-axis part.
      this.camera.position.copy(toThree(avatarEye));
      this.camera.lookAt(toThree([avatarEye[0] - 1, avatarEye[1], avatarEye[2]]));
      this.applyProjection();
    } else if (this.opts.camera === 'user') {
      this.camera.position.copy(toThree(avatarEye));
      this.camera.lookAt(toThree([vhChest[0], vhChest[1], (vhChest[2] + avatarEye[2]) / 2]));
    } else {
      const mid = toThree([(avatarEye[0] + vhChest[0]) / 2, 0, 1.1]);
      this.camera.position.copy(mid.clone().add(new THREE.Vector3(0, 0.4, 2.6)));
      this.camera.lookAt(mid);
    }
    // Picking and rvh.screenPoint use the camera's matrices before the next frame draws.
    this.camera.updateMatrixWorld();
  }

  /**
   * The prediction overlay: the extrapolated user-hand paths (one per ensemble member: the fan) and the predicted
   * contact point (MuJoCo world).
   */
  setOverlay(paths: readonly (readonly ArrayLike<number>[])[], contact: ArrayLike<number> | undefined): void {
    const segments = paths.flatMap((path) => path.slice(1).flatMap((p, i) => [path[i], p]));
    const flat = new Float32Array(segments.length * 3);
    segments.forEach((p, i) => flat.set([p[0], p[1], p[2]], 3 * i));
    this.handPath.geometry.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    this.handPath.visible = segments.length > 0;
    this.contactMark.visible = contact !== undefined;
    if (contact) this.contactMark.position.set(contact[0], contact[1], contact[2]);
  }

  /** Pose every mesh from the sim's current geom poses. */
  update(sim: Sim): void {
    const { xpos, xmat } = sim.geomPoses();
    this.pose(xpos, xmat);
  }

  /** Pose every mesh from geom positions (3 per geom) and rotation matrices (9 per geom). */
  private pose(xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    for (const { mesh, geom, size } of this.meshes) this.poseMesh(mesh, size, xpos, xmat, 3 * geom, 9 * geom);
    this.world.updateMatrixWorld(true);
  }

  /** Pose the meshes of some geoms (a recorded clip's): positions and rotation matrices in the order of `geoms`. */
  poseGeoms(geoms: readonly number[], xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    geoms.forEach((g, k) => {
      const m = this.meshes.find((e) => e.geom === g);
      if (m) this.poseMesh(m.mesh, m.size, xpos, xmat, 3 * k, 9 * k);
    });
    this.world.updateMatrixWorld(true);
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

  /**
   * Flash a body's meshes (a punch that landed on it) for FLASH_MS and at least two drawn frames, so a page
   * drawing a few frames a second still shows it.
   */
  flash(human: HumanId, role: Role): void {
    for (const { mesh } of this.meshes) {
      const d = mesh.userData as { human?: HumanId; role?: Role };
      if (d.human !== human || d.role !== role) continue;
      const m = mesh.material as THREE.MeshStandardMaterial;
      const colour = this.flashing.get(m)?.colour ?? m.color.getHex();
      m.color.setHex(FLASH_COLOUR);
      this.flashing.set(m, { untilMs: performance.now() + FLASH_MS, frames: 0, colour });
    }
  }
  /** Glowing materials: until when, frames drawn so far, and their own colour to go back to. */
  private readonly flashing = new Map<
    THREE.MeshStandardMaterial,
    { untilMs: number; frames: number; colour: number }
  >();

  private fadeFlashes(): void {
    const now = performance.now();
    for (const [m, f] of this.flashing) {
      if (++f.frames > 2 && now > f.untilMs) {
        m.color.setHex(f.colour);
        this.flashing.delete(m);
      }
    }
  }

  /** How many meshes of a human would be drawn. */
  visibleMeshes(human: HumanId): number {
    return this.meshes.filter(({ mesh }) => mesh.visible && (mesh.userData as { human?: HumanId }).human === human)
      .length;
  }

  private poseMesh(
    mesh: THREE.Mesh,
    size: ArrayLike<number>,
    xpos: ArrayLike<number>,
    xmat: ArrayLike<number>,
    p: number,
    r: number,
  ): void {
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

  resize(): void {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (
      this.canvas.width !== Math.floor(w * this.renderer.getPixelRatio()) ||
      this.canvas.height !== Math.floor(h * this.renderer.getPixelRatio())
    ) {
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / Math.max(h, 1);
      this.camera.updateProjectionMatrix();
      this.applyProjection();
    }
  }

  /**
   * Each camera's projection, set whenever it is chosen: the life-size frustum for the projector (the eye's right
   * is the world's +y for the avatar, which faces −x), else the perspective camera's own (a view chosen after the
   * projector's once kept its off-axis frustum).
   */
  private applyProjection(): void {
    if (this.opts.camera !== 'projector') {
      this.camera.updateProjectionMatrix();
      return;
    }
    const f = offAxisFrustum(this.opts.screen, this.eye[1], this.eye[2], this.camera.near);
    this.camera.projectionMatrix.makePerspective(f.left, f.right, f.top, f.bottom, f.near, this.camera.far);
    this.camera.projectionMatrixInverse.copy(this.camera.projectionMatrix).invert();
  }

  /** Draw a frame; its wall time, ms (adaptive quality reads it). */
  render(): number {
    const t0 = performance.now();
    this.resize();
    this.fadeFlashes();
    this.renderer.render(this.scene, this.camera);
    return performance.now() - t0;
  }

  /** The drawing quality: the pixel ratio, and shadows (only where the settings want them). */
  setQuality(q: Quality): void {
    if (q.pixelRatio !== this.renderer.getPixelRatio()) this.renderer.setPixelRatio(q.pixelRatio);
    const shadows = q.shadows && this.opts.shadows;
    if (shadows !== this.sun.castShadow) {
      this.renderer.shadowMap.enabled = shadows;
      this.sun.castShadow = shadows;
      this.scene.traverse((o) => {
        if (o instanceof THREE.Mesh) (o.material as THREE.Material).needsUpdate = true;
      });
    }
  }

  get pixelRatio(): number {
    return this.renderer.getPixelRatio();
  }

  /** The pointer's ray in MuJoCo world coordinates (ndc in [-1, 1]²). */
  pointerRay(ndcX: number, ndcY: number): { origin: [number, number, number]; dir: [number, number, number] } {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.camera);
    const { origin, direction } = this.raycaster.ray;
    const o = fromThree(origin);
    const tip = fromThree(origin.clone().add(direction));
    return { origin: o, dir: [tip[0] - o[0], tip[1] - o[1], tip[2] - o[2]] };
  }

  /** The VH body under the pointer, if any. */
  pickVh(ndcX: number, ndcY: number): PickedPoint | undefined {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.camera);
    const hits = this.raycaster.intersectObjects(
      this.meshes.filter((m) => m.mesh.userData.human === 'vh').map((m) => m.mesh),
      false,
    );
    const hit = hits[0];
    if (!hit) return undefined;
    const o = fromThree(this.raycaster.ray.origin);
    const p = fromThree(hit.point);
    const len = Math.hypot(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
    return {
      human: 'vh',
      role: hit.object.userData.role as Role,
      point: p,
      dir: [(p[0] - o[0]) / len, (p[1] - o[1]) / len, (p[2] - o[2]) / len],
    };
  }

  dispose(): void {
    this.renderer.dispose();
  }
}

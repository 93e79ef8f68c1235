// The three.js view: the two humans drawn as figures (figure.ts) or as their collision ellipsoids (one mesh per
// MuJoCo geom), and the floor, all posed from geom_xpos/xmat every frame. The ellipsoids stay posed while hidden:
// picking and the replay check use them.
import * as THREE from 'three';
import { HUMANS, type HumanId, type Role } from '../body/roles';
import type { Vec3 } from '../math/vec';
import type { Sim } from '../physics/sim';
import { Figure, type FigureGeom } from './figure';
import { FIGURE_STYLES } from './figure-style';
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
  /** figure (default): the humans as people; physics: the ellipsoids MuJoCo simulates. */
  display?: 'figure' | 'physics';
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
  /** One per geom; `shown`: drawn in the physics display. */
  private meshes: { mesh: THREE.Mesh; geom: number; size: Float64Array; human?: HumanId; shown: boolean }[] = [];
  private figures: Figure[] = [];
  /** Every geom's latest pose (3 and 9 numbers per geom): a clip poses only some geoms. */
  private xpos = new Float64Array(0);
  private xmat = new Float64Array(0);
  private gaze: Vec3 | undefined;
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
    this.applyDisplay();
    this.scene.traverse((o) => {
      if (o instanceof THREE.Mesh) (o.material as THREE.Material).needsUpdate = true;
    });
  }

  /** The figures, or the ellipsoids the physics display draws (the floor is always drawn). */
  private applyDisplay(): void {
    const physics = this.opts.display === 'physics';
    for (const m of this.meshes) m.mesh.visible = m.human === undefined || (physics && m.shown);
    for (const f of this.figures) f.group.visible = !physics && (f.human === 'vh' || this.opts.showAvatar !== false);
  }

  /** Build meshes for the sim's geoms (on load and whenever the model is regenerated). */
  build(sim: Sim, avatarEyeM: [number, number, number], vhChestM: [number, number, number]): void {
    for (const { mesh } of this.meshes) {
      this.world.remove(mesh);
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    this.meshes = [];
    for (const f of this.figures) {
      this.world.remove(f.group);
      f.dispose();
    }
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
        const ownView = g.body?.human === 'avatar' && this.opts.camera !== 'side';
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
        const hidden = g.body?.human === 'avatar' && this.opts.showAvatar === false;
        shown = !hidden && !(ownView && (g.body?.role === 'head' || g.body?.role === 'chest'));
      }
      mesh.matrixAutoUpdate = false;
      this.world.add(mesh);
      const size = g.type === sim.geomTypePlane ? new Float64Array([1, 1, 1]) : g.size;
      this.meshes.push({ mesh, geom: i, size, human: g.body?.human, shown });
    });
    this.figures = HUMANS.map((human) => {
      const geoms: FigureGeom[] = sim
        .geoms()
        .flatMap((g, geom) => (g.body?.human === human ? [{ geom, role: g.body.role, size: g.size }] : []));
      const armsOnly = human === 'avatar' && this.opts.camera !== 'side';
      return new Figure(human, geoms, { style: FIGURE_STYLES[human], armsOnly });
    });
    for (const f of this.figures) this.world.add(f.group);
    this.xpos = new Float64Array(3 * this.meshes.length);
    this.xmat = new Float64Array(9 * this.meshes.length);
    this.applyDisplay();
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
    this.xpos.set(xpos.subarray(0, this.xpos.length));
    this.xmat.set(xmat.subarray(0, this.xmat.length));
    this.pose();
  }

  /** Pose the meshes of some geoms (a recorded clip's): positions and rotation matrices in the order of `geoms`. */
  poseGeoms(geoms: readonly number[], xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    geoms.forEach((g, k) => {
      for (let i = 0; i < 3; i++) this.xpos[3 * g + i] = xpos[3 * k + i];
      for (let i = 0; i < 9; i++) this.xmat[9 * g + i] = xmat[9 * k + i];
    });
    this.pose();
  }

  /**
   * Where the VH looks (MuJoCo world): the avatar's threatening hand, or its head (figure-gaze.ts's gazeTarget);
   * undefined: straight ahead. The avatar's figure looks at the VH's head.
   */
  setGaze(p: ArrayLike<number> | undefined): void {
    this.gaze = p ? [p[0], p[1], p[2]] : undefined;
  }

  /** Pose the ellipsoids and the figures from the latest geom poses. */
  private pose(): void {
    const [xpos, xmat] = [this.xpos, this.xmat];
    for (const { mesh, geom, size } of this.meshes) this.poseMesh(mesh, size, xpos, xmat, 3 * geom, 9 * geom);
    const vhHead = this.meshes.find((m) => m.human === 'vh' && m.mesh.userData.role === 'head');
    const headAt = vhHead && ([xpos[3 * vhHead.geom], xpos[3 * vhHead.geom + 1], xpos[3 * vhHead.geom + 2]] as Vec3);
    for (const f of this.figures) {
      f.setGaze(f.human === 'vh' ? this.gaze : headAt);
      f.pose(xpos, xmat);
      if (f.human === 'avatar' && this.opts.camera !== 'side' && vhHead && headAt) {
        f.fadeNearSight(xpos, xmat, this.eye, headAt, Math.max(vhHead.size[1], vhHead.size[2]));
      }
    }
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
    const materials = this.meshes
      .filter(({ mesh }) => mesh.userData.human === human && mesh.userData.role === role)
      .map(({ mesh }) => mesh.material as THREE.MeshStandardMaterial);
    for (const f of this.figures) if (f.human === human) materials.push(...f.materialsOf(role));
    for (const m of materials) {
      m.emissive.setHex(FLASH_COLOUR);
      this.flashing.set(m, { untilMs: performance.now() + FLASH_MS, frames: 0 });
    }
  }
  /** Glowing materials: until when, and frames drawn so far. */
  private readonly flashing = new Map<THREE.MeshStandardMaterial, { untilMs: number; frames: number }>();

  private fadeFlashes(): void {
    const now = performance.now();
    for (const [m, f] of this.flashing) {
      if (++f.frames > 2 && now > f.untilMs) {
        m.emissive.setHex(0);
        this.flashing.delete(m);
      }
    }
  }

  /** How many meshes of a human would be drawn (figure parts or ellipsoids). */
  visibleMeshes(human: HumanId): number {
    const ellipsoids = this.meshes.filter((m) => m.mesh.visible && m.human === human).length;
    return ellipsoids + this.figures.reduce((n, f) => n + (f.human === human ? f.drawn().meshes : 0), 0);
  }

  /** Triangles drawn for a human's figure (0 in the physics display). */
  figureTriangles(human: HumanId): number {
    return this.figures.reduce((n, f) => n + (f.human === human ? f.drawn().triangles : 0), 0);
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
    for (const f of this.figures) f.dispose();
    this.renderer.dispose();
  }
}

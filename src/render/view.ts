// The three.js view: the two humans drawn as figures (figure.ts) or as their collision geoms (geom-meshes.ts), and
// the floor, all posed from geom_xpos/xmat every frame; the camera (view-camera.ts), picking (picking.ts), the
// prediction overlay (prediction-overlay.ts) and hit flashes (flashes.ts) are parts of it.
import * as THREE from 'three';
import { HUMANS, type HumanId, type Role } from '../body/roles';
import type { Vec3 } from '../math/vec';
import type { Sim } from '../physics/sim';
import type { Quality } from './adaptive-quality';
import { Figure, type FigureGeom } from './figure';
import { FIGURE_STYLES } from './figure-style';
import { Flashes } from './flashes';
import { mujocoFrameGroup } from './frames';
import { GeomMeshes } from './geom-meshes';
import { Picker, type PickedPoint } from './picking';
import { PredictionOverlay } from './prediction-overlay';
import type { ProjectionScreen } from './projection';
import { ViewCamera, type CameraMode } from './view-camera';

export type { PickedPoint } from './picking';

export interface ViewOptions {
  shadows: boolean;
  camera: CameraMode;
  screen: ProjectionScreen;
  /** Draw the avatar (default); the legibility study's clips show the VH alone, as the paper's did. */
  showAvatar?: boolean;
  /** figure (default): the humans as people; physics: the ellipsoids MuJoCo simulates. */
  display?: 'figure' | 'physics';
}

export class View {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  private readonly world = mujocoFrameGroup();
  private readonly viewCamera: ViewCamera;
  private readonly picker: Picker;
  private readonly overlay = new PredictionOverlay(this.world);
  private readonly flashes = new Flashes();
  private readonly geomMeshes = new GeomMeshes(this.world);
  private figures: Figure[] = [];
  /** Every geom's latest pose (3 and 9 numbers per geom): a clip poses only some geoms. */
  private xpos = new Float64Array(0);
  private xmat = new Float64Array(0);
  private gaze: Vec3 | undefined;
  private readonly sun: THREE.DirectionalLight;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private opts: ViewOptions,
  ) {
    this.viewCamera = new ViewCamera(opts.camera, opts.screen);
    this.camera = this.viewCamera.camera;
    this.picker = new Picker(this.camera);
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
    this.setOptions(opts);
  }

  setOptions(opts: ViewOptions): void {
    this.opts = opts;
    this.viewCamera.choose(opts.camera, opts.screen);
    this.setShadows(opts.shadows);
    this.applyDisplay();
  }

  /** The camera sits at the avatar's eyes (the user's and the projector's views). */
  private get fromAvatarEyes(): boolean {
    return this.opts.camera !== 'side';
  }

  /** The figures, or the ellipsoids the physics display draws (the floor is always drawn). */
  private applyDisplay(): void {
    const physics = this.opts.display === 'physics';
    this.geomMeshes.setDisplay(physics);
    for (const f of this.figures) f.group.visible = !physics && (f.human === 'vh' || this.opts.showAvatar !== false);
  }

  /** Build meshes for the sim's geoms (on load and whenever the model is regenerated). */
  build(sim: Sim, avatarEyeM: [number, number, number], vhChestM: [number, number, number]): void {
    for (const f of this.figures) {
      this.world.remove(f.group);
      f.dispose();
    }
    this.geomMeshes.build(sim, this.fromAvatarEyes, this.opts.showAvatar !== false);
    this.figures = HUMANS.map((human) => {
      const geoms: FigureGeom[] = sim
        .geoms()
        .flatMap((g, geom) => (g.body?.human === human ? [{ geom, role: g.body.role, size: g.size }] : []));
      const armsOnly = human === 'avatar' && this.fromAvatarEyes;
      return new Figure(human, geoms, { style: FIGURE_STYLES[human], armsOnly });
    });
    for (const f of this.figures) this.world.add(f.group);
    this.xpos = new Float64Array(3 * this.geomMeshes.count);
    this.xmat = new Float64Array(9 * this.geomMeshes.count);
    this.applyDisplay();
    this.viewCamera.place(avatarEyeM, vhChestM);
  }

  /**
   * The prediction overlay: the extrapolated user-hand paths (one per ensemble member: the fan) and the predicted
   * contact point (MuJoCo world).
   */
  setOverlay(paths: readonly (readonly ArrayLike<number>[])[], contact: ArrayLike<number> | undefined): void {
    this.overlay.set(paths, contact);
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
    this.geomMeshes.pose(xpos, xmat);
    const vhHead = this.geomMeshes.vhHead();
    const headAt = vhHead && ([xpos[3 * vhHead.geom], xpos[3 * vhHead.geom + 1], xpos[3 * vhHead.geom + 2]] as Vec3);
    for (const f of this.figures) {
      f.setGaze(f.human === 'vh' ? this.gaze : headAt);
      f.pose(xpos, xmat);
      if (f.human === 'avatar' && this.fromAvatarEyes && vhHead && headAt) {
        f.fadeNearSight(xpos, xmat, this.viewCamera.eye, headAt, Math.max(vhHead.size[1], vhHead.size[2]));
      }
    }
    this.world.updateMatrixWorld(true);
  }

  /**
   * The largest distance between where some geoms' meshes are drawn and the positions given: a replay's check
   * against its recording, m.
   */
  drawnDistance(geoms: readonly number[], xpos: ArrayLike<number>): number {
    return this.geomMeshes.drawnDistance(geoms, xpos);
  }

  /** Flash a body's meshes and figure parts: a punch landed on it. */
  flash(human: HumanId, role: Role): void {
    const materials = this.geomMeshes.materialsOf(human, role);
    for (const f of this.figures) if (f.human === human) materials.push(...f.materialsOf(role));
    this.flashes.start(materials);
  }

  /** How many meshes of a human would be drawn (figure parts or ellipsoids). */
  visibleMeshes(human: HumanId): number {
    const ellipsoids = this.geomMeshes.visible(human);
    return ellipsoids + this.figures.reduce((n, f) => n + (f.human === human ? f.drawn().meshes : 0), 0);
  }

  /** Triangles drawn for a human's figure (0 in the physics display). */
  figureTriangles(human: HumanId): number {
    return this.figures.reduce((n, f) => n + (f.human === human ? f.drawn().triangles : 0), 0);
  }

  resize(): void {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (
      this.canvas.width !== Math.floor(w * this.renderer.getPixelRatio()) ||
      this.canvas.height !== Math.floor(h * this.renderer.getPixelRatio())
    ) {
      this.renderer.setSize(w, h, false);
      this.viewCamera.setAspect(w / Math.max(h, 1));
    }
  }

  /** Draw a frame; its wall time, ms (adaptive quality reads it). */
  render(): number {
    const t0 = performance.now();
    this.resize();
    this.flashes.fade();
    this.renderer.render(this.scene, this.camera);
    return performance.now() - t0;
  }

  /** The drawing quality: the pixel ratio, and shadows (only where the settings want them). */
  setQuality(q: Quality): void {
    if (q.pixelRatio !== this.renderer.getPixelRatio()) this.renderer.setPixelRatio(q.pixelRatio);
    const shadows = q.shadows && this.opts.shadows;
    if (shadows !== this.sun.castShadow) this.setShadows(shadows);
  }

  /** Shadows on or off; every material then recompiles (its shader depends on them). */
  private setShadows(on: boolean): void {
    this.renderer.shadowMap.enabled = on;
    this.sun.castShadow = on;
    this.scene.traverse((o) => {
      if (o instanceof THREE.Mesh) (o.material as THREE.Material).needsUpdate = true;
    });
  }

  get pixelRatio(): number {
    return this.renderer.getPixelRatio();
  }

  /** The pointer's ray in MuJoCo world coordinates (ndc in [-1, 1]²). */
  pointerRay(ndcX: number, ndcY: number): { origin: [number, number, number]; dir: [number, number, number] } {
    return this.picker.pointerRay(ndcX, ndcY);
  }

  /** The VH body under the pointer, if any. */
  pickVh(ndcX: number, ndcY: number): PickedPoint | undefined {
    return this.picker.pick(ndcX, ndcY, 'vh', this.geomMeshes.of('vh'));
  }

  /** Where a world point (MuJoCo frame) falls on the page, CSS px (client coordinates). */
  screenPoint(p: Vec3): { x: number; y: number } {
    return this.viewCamera.screenPoint(p, this.canvas.getBoundingClientRect());
  }

  dispose(): void {
    for (const f of this.figures) f.dispose();
    this.renderer.dispose();
  }
}

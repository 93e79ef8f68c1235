// One human drawn as a person: each link's shapes (figure-parts.ts) rigid on its collision geom's pose, the neck
// and abdomen as tubes recomputed between two frames each frame, eyes that follow a gaze target, and, for the
// user's own arms, a fade near the line of sight. Drawing only: it reads geom poses and changes nothing.
import * as THREE from 'three';
import type { LinkName } from '../body/params';
import { linkOfRole, type HumanId, type Role } from '../body/roles';
import type { Vec3 } from '../math/vec';
import { bridgeIndices, bridgeVertices, type PlacedRing } from './figure-geometry';
import { eyeTurn, headTurn, lookAngles } from './figure-gaze';
import {
  abdomenRings,
  eyeParts,
  eyePlacement,
  glovePlacement,
  jointRadii,
  linkParts,
  neckRings,
  type ColouredPart,
  type LinkSizes,
  type LocalRing,
} from './figure-parts';
import { sightClearanceM, sightOpacity } from './figure-sight';
import type { FigureStyle } from './figure-style';

export interface FigureGeom {
  geom: number;
  role: Role;
  /** The geom's half-axes (forward, left, up), m. */
  size: ArrayLike<number>;
}

export interface FigureOptions {
  style: FigureStyle;
  /** The user's own view of themselves: only forearms and gloves, fading near the line of sight. */
  armsOnly: boolean;
}

/** Links drawn in the user's own view. */
const ARMS_ONLY: ReadonlySet<LinkName> = new Set(['forearm', 'hand']);
const BRIDGE_RINGS = 5;
const BRIDGE_SEGMENTS = 14;

/** One geometry from coloured parts: their triangles in one buffer, the colour per vertex. */
function mergeParts(parts: readonly ColouredPart[]): THREE.BufferGeometry {
  const positions: number[] = [];
  const colours: number[] = [];
  const indices: number[] = [];
  const c = new THREE.Color();
  for (const { data, colour } of parts) {
    const base = positions.length / 3;
    positions.push(...data.positions);
    c.setHex(colour);
    for (let i = 0; i < data.positions.length / 3; i++) colours.push(c.r, c.g, c.b);
    for (const i of data.indices) indices.push(base + i);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  g.setIndex(indices);
  g.computeVertexNormals();
  g.computeBoundingSphere();
  return g;
}

/** The rotation matrix rows of geom `g` and its position, from MuJoCo's flat arrays. */
function geomMatrix(out: THREE.Matrix4, xpos: ArrayLike<number>, xmat: ArrayLike<number>, g: number): THREE.Matrix4 {
  const [p, r] = [3 * g, 9 * g];
  return out.set(
    xmat[r],
    xmat[r + 1],
    xmat[r + 2],
    xpos[p],
    xmat[r + 3],
    xmat[r + 4],
    xmat[r + 5],
    xpos[p + 1],
    xmat[r + 6],
    xmat[r + 7],
    xmat[r + 8],
    xpos[p + 2],
    0,
    0,
    0,
    1,
  );
}

/** A point given in geom g's frame, in the world. */
export function geomPoint(xpos: ArrayLike<number>, xmat: ArrayLike<number>, g: number, local: ArrayLike<number>): Vec3 {
  const [p, r] = [3 * g, 9 * g];
  const out: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    out[i] = xpos[p + i] + xmat[r + 3 * i] * local[0] + xmat[r + 3 * i + 1] * local[1] + xmat[r + 3 * i + 2] * local[2];
  }
  return out;
}

/** Where a limb's drawn segment starts and ends: its geom's centre ± its half-length along the geom's z. */
export function limbEnds(
  xpos: ArrayLike<number>,
  xmat: ArrayLike<number>,
  g: number,
  halfLengthM: number,
): { proximal: Vec3; distal: Vec3 } {
  return {
    proximal: geomPoint(xpos, xmat, g, [0, 0, halfLengthM]),
    distal: geomPoint(xpos, xmat, g, [0, 0, -halfLengthM]),
  };
}

interface Bridge {
  mesh: THREE.Mesh;
  from: { geom: number; ring: LocalRing };
  to: { geom: number; ring: LocalRing };
  buffer: Float32Array;
}

export class Figure {
  /** Children placed in MuJoCo world coordinates (the View's MuJoCo-frame group holds it). */
  readonly group = new THREE.Group();
  private readonly parts: { mesh: THREE.Mesh; geom: number; role: Role; size: ArrayLike<number> }[] = [];
  private readonly bridges: Bridge[] = [];
  private readonly materials = new Map<Role, THREE.MeshStandardMaterial>();
  private readonly eyes: { mesh: THREE.Mesh; centre: Vec3 }[] = [];
  private gaze: Vec3 | undefined;
  private readonly m = new THREE.Matrix4();
  private readonly turn = new THREE.Matrix4();

  constructor(
    readonly human: HumanId,
    geoms: readonly FigureGeom[],
    private readonly opts: FigureOptions,
  ) {
    const sizes: LinkSizes = {};
    const byRole = new Map<Role, FigureGeom>();
    for (const g of geoms) {
      sizes[linkOfRole(g.role)] = g.size;
      byRole.set(g.role, g);
    }
    // Left and right limbs are mirror images and every part is symmetric in y: one geometry per link.
    const shared = new Map<LinkName, THREE.BufferGeometry>();
    for (const g of geoms) {
      const link = linkOfRole(g.role);
      if (opts.armsOnly && !ARMS_ONLY.has(link)) continue;
      let geometry = shared.get(link);
      if (!geometry) {
        geometry = mergeParts(linkParts(link, sizes, opts.style));
        shared.set(link, geometry);
      }
      const mesh = this.addMesh(geometry, this.material(g.role));
      this.parts.push({ mesh, geom: g.geom, role: g.role, size: g.size });
      if (g.role === 'head') this.addEyes(mesh, g.size);
    }
    const [waist, chest, head] = [byRole.get('waist'), byRole.get('chest'), byRole.get('head')];
    if (!opts.armsOnly && waist && chest && head) {
      const neck = neckRings(chest.size, head.size);
      this.addBridge('head', chest.geom, neck.chest, head.geom, neck.head, opts.style.skin);
      const abdomen = abdomenRings(waist.size, chest.size);
      this.addBridge('waist', waist.geom, abdomen.waist, chest.geom, abdomen.chest, opts.style.shirt);
    }
  }

  private material(role: Role): THREE.MeshStandardMaterial {
    let m = this.materials.get(role);
    if (!m) {
      m = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.7, transparent: this.opts.armsOnly });
      this.materials.set(role, m);
    }
    return m;
  }

  private addMesh(geometry: THREE.BufferGeometry, material: THREE.Material, parent: THREE.Object3D = this.group) {
    const mesh = new THREE.Mesh(geometry, material);
    mesh.matrixAutoUpdate = false;
    mesh.castShadow = true;
    mesh.receiveShadow = !this.opts.armsOnly;
    parent.add(mesh);
    return mesh;
  }

  private addEyes(head: THREE.Mesh, size: ArrayLike<number>): void {
    const { radius, centre } = eyePlacement(size);
    const geometry = mergeParts(eyeParts(radius, this.opts.style));
    const material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.35 });
    for (const side of [1, -1]) {
      const mesh = this.addMesh(geometry, material, head);
      mesh.castShadow = false;
      this.eyes.push({ mesh, centre: [centre[0], side * centre[1], centre[2]] });
    }
  }

  private addBridge(
    role: Role,
    fromGeom: number,
    from: LocalRing,
    toGeom: number,
    to: LocalRing,
    colour: number,
  ): void {
    const buffer = new Float32Array(3 * BRIDGE_RINGS * BRIDGE_SEGMENTS);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(buffer, 3));
    const c = new THREE.Color(colour);
    const colours = new Float32Array(buffer.length);
    for (let i = 0; i < colours.length; i += 3) colours.set([c.r, c.g, c.b], i);
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    geometry.setIndex(bridgeIndices(BRIDGE_RINGS, BRIDGE_SEGMENTS));
    const mesh = this.addMesh(geometry, this.material(role));
    // Its vertices are world positions, recomputed each frame; its bounds would be too.
    mesh.frustumCulled = false;
    this.bridges.push({ mesh, from: { geom: fromGeom, ring: from }, to: { geom: toGeom, ring: to }, buffer });
  }

  /** Look at this point (MuJoCo world), or straight ahead. */
  setGaze(p: ArrayLike<number> | undefined): void {
    this.gaze = p ? [p[0], p[1], p[2]] : undefined;
  }

  /** Pose every part from all geoms' poses (3 numbers per geom, 9 per rotation, indexed by geom id). */
  pose(xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    for (const p of this.parts) {
      geomMatrix(p.mesh.matrix, xpos, xmat, p.geom);
      if (p.role === 'head') this.turnHead(p.mesh.matrix, xpos, xmat, p.geom, p.size);
    }
    for (const b of this.bridges) this.poseBridge(b, xpos, xmat);
  }

  /** The head's drawn turn towards the gaze (about the top of the neck) and each eye's turn in its socket. */
  private turnHead(
    matrix: THREE.Matrix4,
    xpos: ArrayLike<number>,
    xmat: ArrayLike<number>,
    g: number,
    size: ArrayLike<number>,
  ): void {
    const local = (target: Vec3, from: Vec3): Vec3 => {
      const r = 9 * g;
      const d = [0, 1, 2].map((i) => target[i] - geomPoint(xpos, xmat, g, from)[i]);
      return [0, 1, 2].map((i) => xmat[r + i] * d[0] + xmat[r + 3 + i] * d[1] + xmat[r + 6 + i] * d[2]) as Vec3;
    };
    const pivot: Vec3 = [0, 0, -0.6 * size[2]];
    const head = this.gaze ? headTurn(lookAngles(local(this.gaze, [0, 0, 0]))) : { yaw: 0, pitch: 0 };
    this.turn.makeRotationFromEuler(new THREE.Euler(0, -head.pitch, head.yaw, 'ZYX'));
    this.m.makeTranslation(pivot[0], pivot[1], pivot[2]).multiply(this.turn);
    this.m.multiply(new THREE.Matrix4().makeTranslation(-pivot[0], -pivot[1], -pivot[2]));
    matrix.multiply(this.m);
    const headRot = new THREE.Matrix3().setFromMatrix4(this.turn).transpose();
    for (const eye of this.eyes) {
      let angles = { yaw: 0, pitch: 0 };
      if (this.gaze) {
        const d = new THREE.Vector3(...local(this.gaze, eye.centre)).applyMatrix3(headRot);
        angles = eyeTurn(lookAngles([d.x, d.y, d.z]));
      }
      eye.mesh.matrix
        .makeRotationFromEuler(new THREE.Euler(0, -angles.pitch, angles.yaw, 'ZYX'))
        .setPosition(eye.centre[0], eye.centre[1], eye.centre[2]);
    }
  }

  private poseBridge(b: Bridge, xpos: ArrayLike<number>, xmat: ArrayLike<number>): void {
    const place = (geom: number, ring: LocalRing): PlacedRing => {
      const axis = (i: number): Vec3 => [xmat[9 * geom + i], xmat[9 * geom + 3 + i], xmat[9 * geom + 6 + i]];
      return {
        centre: geomPoint(xpos, xmat, geom, ring.centre),
        u: axis(0),
        v: axis(1),
        w: axis(2),
        rx: ring.rx,
        ry: ring.ry,
      };
    };
    bridgeVertices(
      place(b.from.geom, b.from.ring),
      place(b.to.geom, b.to.ring),
      BRIDGE_RINGS,
      BRIDGE_SEGMENTS,
      b.buffer,
    );
    const geometry = b.mesh.geometry;
    (geometry.getAttribute('position') as THREE.BufferAttribute).needsUpdate = true;
    geometry.computeVertexNormals();
  }

  /**
   * The user's own arms: each forearm and glove fades as it nears the line of sight from the eye to the VH's head
   * (a sphere of headRadiusM at head), so it never hides the face. All MuJoCo world.
   */
  fadeNearSight(xpos: ArrayLike<number>, xmat: ArrayLike<number>, eye: Vec3, head: Vec3, headRadiusM: number): void {
    const sizes: LinkSizes = {};
    for (const p of this.parts) sizes[linkOfRole(p.role)] = p.size;
    const radii = jointRadii(sizes);
    for (const p of this.parts) {
      const link = linkOfRole(p.role);
      let clearance: number;
      if (link === 'hand') {
        const glove = glovePlacement(p.size);
        const [c, a] = [glove.centre, glove.halfAxes];
        const top = geomPoint(xpos, xmat, p.geom, [c[0], c[1], c[2] + 0.5 * a[2]]);
        const bottom = geomPoint(xpos, xmat, p.geom, [c[0], c[1], c[2] - 0.5 * a[2]]);
        clearance = sightClearanceM(eye, head, headRadiusM, top, bottom, Math.max(a[0], a[1]));
      } else {
        const ends = limbEnds(xpos, xmat, p.geom, p.size[2]);
        clearance = sightClearanceM(eye, head, headRadiusM, ends.proximal, ends.distal, radii.elbow);
      }
      const m = p.mesh.material as THREE.MeshStandardMaterial;
      m.opacity = sightOpacity(clearance);
      m.depthWrite = m.opacity > 0.99;
    }
  }

  /** The materials of a role's parts (the View makes them glow on a hit). */
  materialsOf(role: Role): THREE.MeshStandardMaterial[] {
    const m = this.materials.get(role);
    return m ? [m] : [];
  }

  /** Meshes drawn now, and their triangles. */
  drawn(): { meshes: number; triangles: number } {
    let meshes = 0;
    let triangles = 0;
    if (!this.group.visible) return { meshes, triangles };
    this.group.traverseVisible((o) => {
      if (!(o instanceof THREE.Mesh)) return;
      meshes++;
      triangles += ((o.geometry as THREE.BufferGeometry).index?.count ?? 0) / 3;
    });
    return { meshes, triangles };
  }

  dispose(): void {
    const geometries = new Set<THREE.BufferGeometry>();
    const materials = new Set<THREE.Material>();
    this.group.traverse((o) => {
      if (!(o instanceof THREE.Mesh)) return;
      geometries.add(o.geometry as THREE.BufferGeometry);
      materials.add(o.material as THREE.Material);
    });
    for (const g of geometries) g.dispose();
    for (const m of materials) m.dispose();
  }
}

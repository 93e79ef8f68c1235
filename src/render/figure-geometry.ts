// The figure's pure geometry: closed ring stacks (a body part is a stack of elliptic rings along its local z, closed
// at both ends), the profiles of capsules and ellipsoids, and the open tubes that bridge two parts whose frames move
// apart (the neck, the abdomen), recomputed each frame from both frames.
import type { Vec3 } from '../math/vec';

/** One ring of a stack: its height on the part's z axis, half-widths along x and y, and its centre's x offset, m. */
export interface Ring {
  z: number;
  rx: number;
  ry: number;
  x?: number;
}

/** Triangles as flat arrays (3 numbers per vertex, 3 indices per triangle, counter-clockwise seen from outside). */
export interface MeshData {
  positions: number[];
  indices: number[];
}

/**
 * A closed surface: `rings` from the top (largest z) down, `segments` vertices each, closed by a pole vertex at
 * `topZ` above the first ring and one at `bottomZ` below the last. `squareness` > 2 makes the rings superellipses
 * (a boxier torso); 2 is an ellipse.
 */
export function ringStack(
  rings: readonly Ring[],
  topZ: number,
  bottomZ: number,
  segments: number,
  squareness = 2,
): MeshData {
  const e = 2 / squareness;
  const last = rings[rings.length - 1];
  return grid(
    rings.length,
    segments,
    (i, th) => {
      const [c, s, r] = [Math.cos(th), Math.sin(th), rings[i]];
      return [(r.x ?? 0) + r.rx * Math.sign(c) * Math.abs(c) ** e, r.ry * Math.sign(s) * Math.abs(s) ** e, r.z];
    },
    [rings[0].x ?? 0, 0, topZ],
    [last.x ?? 0, 0, bottomZ],
  );
}

/**
 * The closed surface of a grid: `rows` rings of `segments` vertices (`at(row, angle)`, rows from the top down,
 * angles counter-clockwise seen from above), a pole above the first row and one below the last.
 */
export function grid(
  rows: number,
  segments: number,
  at: (row: number, angleRad: number) => Vec3,
  top: Vec3,
  bottom: Vec3,
): MeshData {
  const positions: number[] = [];
  for (let i = 0; i < rows; i++) {
    for (let j = 0; j < segments; j++) positions.push(...at(i, (2 * Math.PI * j) / segments));
  }
  const pole = rows * segments;
  positions.push(...top, ...bottom);
  const indices: number[] = [];
  const v = (i: number, j: number) => i * segments + (j % segments);
  for (let j = 0; j < segments; j++) {
    indices.push(pole, v(0, j), v(0, j + 1));
    for (let i = 0; i + 1 < rows; i++) {
      indices.push(v(i, j), v(i + 1, j), v(i, j + 1), v(i, j + 1), v(i + 1, j), v(i + 1, j + 1));
    }
    indices.push(pole + 1, v(rows - 1, j + 1), v(rows - 1, j));
  }
  return { positions, indices };
}

/** An ellipsoid centred at `c` with half-axes `a`, as a ring stack of `rings` rings. */
export function ellipsoid(c: Vec3, a: Vec3, segments: number, rings: number): MeshData {
  const rs: Ring[] = [];
  for (let i = 1; i <= rings; i++) {
    const phi = (Math.PI * i) / (rings + 1);
    rs.push({ z: c[2] + a[2] * Math.cos(phi), rx: a[0] * Math.sin(phi), ry: a[1] * Math.sin(phi), x: c[0] });
  }
  return shift(ringStack(rs, c[2] + a[2], c[2] - a[2], segments), [0, c[1], 0]);
}

/**
 * A tapered capsule along z: a sphere of radius rTop centred at zTop, one of radius rBottom at zBottom (zTop >
 * zBottom), and the tube between. Its ends centred on joints make two limbs meeting there one rounded joint.
 */
export function capsule(
  zTop: number,
  rTop: number,
  zBottom: number,
  rBottom: number,
  segments: number,
  capRings: number,
): MeshData {
  const rs: Ring[] = [];
  for (let i = 1; i <= capRings; i++) {
    const phi = (Math.PI / 2) * (i / capRings);
    rs.push({ z: zTop + rTop * Math.cos(phi), rx: rTop * Math.sin(phi), ry: rTop * Math.sin(phi) });
  }
  for (let i = 0; i < capRings; i++) {
    const phi = (Math.PI / 2) * (1 + i / capRings);
    rs.push({ z: zBottom + rBottom * Math.cos(phi), rx: rBottom * Math.sin(phi), ry: rBottom * Math.sin(phi) });
  }
  return ringStack(rs, zTop + rTop, zBottom - rBottom, segments);
}

/** A profile sampled from functions of t ∈ [0, 1] (0 = bottom, 1 = top) between two heights: rings top first. */
export function profile(
  zBottom: number,
  zTop: number,
  rings: number,
  at: (t: number) => { rx: number; ry: number; x?: number },
): Ring[] {
  const out: Ring[] = [];
  for (let i = rings - 1; i >= 0; i--) {
    const t = (i + 0.5) / rings;
    out.push({ z: zBottom + t * (zTop - zBottom), ...at(t) });
  }
  return out;
}

export function shift(m: MeshData, d: Vec3): MeshData {
  return { positions: m.positions.map((v, i) => v + d[i % 3]), indices: m.indices };
}

/** Edges used by a triangle list, each as "a,b" in its triangle's direction. */
function directedEdges(indices: readonly number[]): string[] {
  const out: string[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    out.push(`${a},${b}`, `${b},${c}`, `${c},${a}`);
  }
  return out;
}

/**
 * Whether the surface is closed and consistently oriented: every directed edge occurs once and its reverse once
 * (so no holes, no flipped triangle).
 */
export function isWatertight(m: MeshData): boolean {
  const edges = directedEdges(m.indices);
  const set = new Set(edges);
  if (set.size !== edges.length) return false;
  return edges.every((e) => {
    const [a, b] = e.split(',');
    return set.has(`${b},${a}`);
  });
}

/** Signed volume (positive when the triangles face outward), m³. */
export function signedVolume(m: MeshData): number {
  const p = m.positions;
  let v = 0;
  for (let t = 0; t < m.indices.length; t += 3) {
    const [a, b, c] = [3 * m.indices[t], 3 * m.indices[t + 1], 3 * m.indices[t + 2]];
    v +=
      (p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) -
        p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
        p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c])) /
      6;
  }
  return v;
}

/** A ring placed in the world: its centre, its x and y axes (unit), its normal (unit, along the tube), radii. */
export interface PlacedRing {
  centre: Vec3;
  u: Vec3;
  v: Vec3;
  w: Vec3;
  rx: number;
  ry: number;
}

/** Triangles of an open tube of `rings` rings × `segments`, in the bridge's vertex order (from ring A to ring B). */
export function bridgeIndices(rings: number, segments: number): number[] {
  const out: number[] = [];
  const at = (i: number, j: number) => i * segments + (j % segments);
  for (let i = 0; i + 1 < rings; i++) {
    for (let j = 0; j < segments; j++) {
      out.push(at(i, j), at(i, j + 1), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  return out;
}

/**
 * Vertices of the tube from ring A to ring B (`out`, 3 × rings × segments): the centre line is the Hermite curve
 * leaving A along its normal and arriving at B along its normal, so the tube bends smoothly when the frames turn;
 * axes and radii blend linearly. The first ring is A and the last is B exactly.
 */
export function bridgeVertices(a: PlacedRing, b: PlacedRing, rings: number, segments: number, out: Float32Array): void {
  const len = Math.hypot(b.centre[0] - a.centre[0], b.centre[1] - a.centre[1], b.centre[2] - a.centre[2]);
  let k = 0;
  for (let i = 0; i < rings; i++) {
    const t = i / (rings - 1);
    const h00 = 2 * t ** 3 - 3 * t ** 2 + 1;
    const h10 = t ** 3 - 2 * t ** 2 + t;
    const h01 = -2 * t ** 3 + 3 * t ** 2;
    const h11 = t ** 3 - t ** 2;
    const c = [0, 1, 2].map((d) => h00 * a.centre[d] + h10 * len * a.w[d] + h01 * b.centre[d] + h11 * len * b.w[d]);
    const u = unitLerp(a.u, b.u, t);
    const v = unitLerp(a.v, b.v, t);
    const rx = a.rx + t * (b.rx - a.rx);
    const ry = a.ry + t * (b.ry - a.ry);
    for (let j = 0; j < segments; j++) {
      const th = (2 * Math.PI * j) / segments;
      const cx = rx * Math.cos(th);
      const sy = ry * Math.sin(th);
      for (let d = 0; d < 3; d++) out[k++] = c[d] + cx * u[d] + sy * v[d];
    }
  }
}

function unitLerp(a: Vec3, b: Vec3, t: number): Vec3 {
  const m: Vec3 = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];
  const n = Math.hypot(m[0], m[1], m[2]) || 1;
  return [m[0] / n, m[1] / n, m[2] / n];
}

import * as THREE from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, generateSceneMjcf } from '../body/mjcf';
import type { LinkName } from '../body/params';
import { HUMANS, linkOfRole, SIDES, type HumanId, type Role } from '../body/roles';
import { dist, type Vec3 } from '../math/vec';
import { nodeMujoco } from '../physics/node-mujoco';
import { Sim } from '../physics/sim';
import { Figure, geomPoint, limbEnds, type FigureGeom } from './figure';
import { gazeTarget } from './figure-gaze';
import {
  bridgeVertices,
  capsule,
  ellipsoid,
  isWatertight,
  signedVolume,
  type MeshData,
  type PlacedRing,
} from './figure-geometry';
import { glovePlacement, linkParts, type LinkSizes } from './figure-parts';
import { FADED_OPACITY, sightClearanceM, sightOpacity } from './figure-sight';
import { FIGURE_STYLES } from './figure-style';

let sim: Sim;
beforeAll(async () => {
  sim = new Sim(await nodeMujoco(), generateSceneMjcf(DEFAULT_SCENE));
  // A guard pose: the limbs bent, so a segment's ends are not trivially vertical.
  for (let i = 0; i < 300; i++) sim.step();
});
afterAll(() => sim.dispose());

function geomsOf(human: HumanId): FigureGeom[] {
  return sim.geoms().flatMap((g, geom) => (g.body?.human === human ? [{ geom, role: g.body.role, size: g.size }] : []));
}
const geomOf = (human: HumanId, role: Role) => geomsOf(human).find((g) => g.role === role) as FigureGeom;
const origin = (human: HumanId, role: Role): Vec3 => {
  const o = sim.origin(sim.bodyId(human, role), new Float64Array(3));
  return [o[0], o[1], o[2]];
};

describe('figure geometry', () => {
  it('closes every part: each edge shared by two triangles in opposite directions, facing outward', () => {
    const shapes: MeshData[] = [
      capsule(0.2, 0.05, -0.2, 0.03, 12, 4),
      ellipsoid([0.1, 0.2, 0.3], [0.1, 0.05, 0.2], 10, 6),
    ];
    const sizes: LinkSizes = {};
    for (const g of geomsOf('vh')) sizes[linkOfRole(g.role)] = g.size;
    for (const link of Object.keys(sizes) as LinkName[]) {
      for (const p of linkParts(link, sizes, FIGURE_STYLES.vh)) shapes.push(p.data);
    }
    expect(shapes.length).toBeGreaterThan(20);
    for (const m of shapes) {
      expect(isWatertight(m)).toBe(true);
      expect(signedVolume(m)).toBeGreaterThan(0);
    }
    // A capsule's volume is close to its cylinder and two hemispheres'.
    const c = capsule(0.1, 0.05, -0.1, 0.05, 32, 12);
    expect(signedVolume(c)).toBeCloseTo(Math.PI * 0.05 ** 2 * 0.2 + (4 / 3) * Math.PI * 0.05 ** 3, 3);
  });

  it('ends each limb segment on the joints the physics places (its own and its child’s body origin)', () => {
    const { xpos, xmat } = sim.geomPoses();
    const chains: [LinkName, LinkName][] = [
      ['upper_arm', 'forearm'],
      ['forearm', 'hand'],
      ['thigh', 'shank'],
      ['shank', 'foot'],
    ];
    for (const human of HUMANS) {
      for (const side of SIDES) {
        for (const [link, child] of chains) {
          const g = geomOf(human, `${side}_${link}` as Role);
          const ends = limbEnds(xpos, xmat, g.geom, g.size[2]);
          expect(dist(ends.proximal, origin(human, g.role))).toBeLessThan(1e-9);
          expect(dist(ends.distal, origin(human, `${side}_${child}` as Role))).toBeLessThan(1e-9);
        }
      }
    }
  });

  it('puts each glove on its hand: the fist round the hand’s ellipsoid, reaching the wrist', () => {
    const { xpos, xmat } = sim.geomPoses();
    for (const side of SIDES) {
      const hand = geomOf('vh', `${side}_hand`);
      const glove = glovePlacement(hand.size);
      const centre = geomPoint(xpos, xmat, hand.geom, glove.centre);
      const handCentre: Vec3 = [xpos[3 * hand.geom], xpos[3 * hand.geom + 1], xpos[3 * hand.geom + 2]];
      expect(dist(centre, handCentre)).toBeLessThan(hand.size[2] / 2);
      // Thicker than the hand every way, and as long.
      for (let i = 0; i < 2; i++) expect(glove.halfAxes[i]).toBeGreaterThan(hand.size[i]);
      expect(glove.halfAxes[2] + Math.abs(glove.centre[2])).toBeGreaterThan(0.9 * hand.size[2]);
    }
  });

  it('bridges two rings exactly, bending between them, and poses every part on its geom', () => {
    const a: PlacedRing = { centre: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], w: [0, 0, 1], rx: 0.05, ry: 0.04 };
    const b: PlacedRing = { centre: [0.05, 0, 0.1], u: [0, 0, -1], v: [0, 1, 0], w: [1, 0, 0], rx: 0.04, ry: 0.04 };
    const [rings, segments] = [5, 8];
    const out = new Float32Array(3 * rings * segments);
    bridgeVertices(a, b, rings, segments, out);
    for (let j = 0; j < segments; j++) {
      const th = (2 * Math.PI * j) / segments;
      const at = (i: number) => [
        out[3 * (i * segments + j)],
        out[3 * (i * segments + j) + 1],
        out[3 * (i * segments + j) + 2],
      ];
      const ringA = [0.05 * Math.cos(th), 0.04 * Math.sin(th), 0];
      const ringB = [0.05, 0.04 * Math.sin(th), 0.1 - 0.04 * Math.cos(th)];
      for (let d = 0; d < 3; d++) {
        expect(at(0)[d]).toBeCloseTo(ringA[d], 6);
        expect(at(rings - 1)[d]).toBeCloseTo(ringB[d], 6);
      }
    }

    const { xpos, xmat } = sim.geomPoses();
    const figure = new Figure('vh', geomsOf('vh'), { style: FIGURE_STYLES.vh, armsOnly: false });
    figure.pose(xpos, xmat);
    figure.group.updateMatrixWorld(true);
    const meshes: THREE.Mesh[] = [];
    for (const o of figure.group.children) if (o instanceof THREE.Mesh && o.frustumCulled) meshes.push(o as THREE.Mesh);
    expect(meshes.length).toBe(geomsOf('vh').length);
    const p = new THREE.Vector3();
    geomsOf('vh').forEach((g, k) => {
      if (g.role === 'head') return; // turned a little for the gaze
      p.setFromMatrixPosition(meshes[k].matrixWorld);
      expect(dist([p.x, p.y, p.z], [xpos[3 * g.geom], xpos[3 * g.geom + 1], xpos[3 * g.geom + 2]])).toBeLessThan(1e-6);
    });
    const drawn = figure.drawn();
    expect(drawn.triangles, 'a modest triangle count').toBeLessThan(6000);
    expect(drawn.meshes).toBe(geomsOf('vh').length + 2 + 2);
    figure.dispose();
  });

  it('keeps only forearms and gloves for the user’s own view', () => {
    const own = new Figure('avatar', geomsOf('avatar'), { style: FIGURE_STYLES.avatar, armsOnly: true });
    expect(own.drawn().meshes).toBe(4);
    own.dispose();
  });
});

describe('gaze and line of sight', () => {
  const vhHead: Vec3 = [0, 0, 1.6];
  const avatarHead: Vec3 = [0.8, 0, 1.6];
  it('looks at the hand coming fastest, at a near hand, else at the avatar’s head', () => {
    const still = { pos: [0.55, 0.2, 1.3], vel: [0, 0, 0] };
    const coming = { pos: [0.6, -0.2, 1.5], vel: [-3, 0.5, 0.3] };
    const leaving = { pos: [0.5, 0.2, 1.5], vel: [2, 0, 0] };
    expect(gazeTarget(vhHead, [still, coming], avatarHead)).toEqual(coming.pos);
    expect(gazeTarget(vhHead, [still, leaving], avatarHead)).toEqual(avatarHead);
    const near = { pos: [0.25, 0, 1.55], vel: [0, 0, 0] };
    expect(gazeTarget(vhHead, [coming, near], avatarHead)).toEqual(near.pos);
    // Slow: it would take longer than a punch to arrive.
    expect(gazeTarget(vhHead, [{ pos: [0.6, 0, 1.6], vel: [-0.3, 0, 0] }], avatarHead)).toEqual(avatarHead);
  });

  it('fades a part on the line of sight to the head, not one clear of it or behind the eye', () => {
    const eye: Vec3 = [1.1, 0, 1.65];
    const onLine = sightClearanceM(eye, vhHead, 0.11, [0.6, 0, 1.62], [0.55, 0, 1.62], 0.05);
    expect(onLine).toBeLessThan(0);
    expect(sightOpacity(onLine)).toBe(FADED_OPACITY);
    const low = sightClearanceM(eye, vhHead, 0.11, [0.7, 0.25, 1.2], [0.6, 0.25, 1.25], 0.05);
    expect(low).toBeGreaterThan(0.08);
    expect(sightOpacity(low)).toBe(1);
    expect(sightClearanceM(eye, vhHead, 0.11, [1.3, 0, 1.65], [1.2, 0, 1.65], 0.05)).toBe(Infinity);
    const edge = sightOpacity(0.04);
    expect(edge).toBeGreaterThan(FADED_OPACITY);
    expect(edge).toBeLessThan(1);
  });
});

import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { nodeMujoco } from './node-mujoco';
import type { Mujoco } from './load-mujoco';
import { COMMITTED_SCENES } from '../body/committed-scenes';
import { layout, defaultDistanceM } from '../body/layout';
import { DEFAULT_SCENE, generateSceneMjcf, hinges, mirrorAxis, type SceneOptions } from '../body/mjcf';
import { BODY_PARAMS, type LinkName } from '../body/params';
import { HUMANS, humanRoles, linkOfRole } from '../body/roles';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

function compile(opts: SceneOptions) {
  const model = mj.MjModel.from_xml_string(generateSceneMjcf(opts));
  const name = (type: number, i: number) => mj.mj_id2name(model, type, i);
  return {
    model,
    name,
    body: mj.mjtObj.mjOBJ_BODY.value,
    joint: mj.mjtObj.mjOBJ_JOINT.value,
    geom: mj.mjtObj.mjOBJ_GEOM.value,
  };
}

describe('generated MJCF', () => {
  it('is what is committed under models/', () => {
    for (const [file, opts] of Object.entries(COMMITTED_SCENES)) {
      const committed = readFileSync(new URL(`../../models/${file}`, import.meta.url), 'utf8');
      expect(committed === generateSceneMjcf(opts), `models/${file} is stale: run npm run model`).toBe(true);
    }
  });

  it('has 17 bodies and 36 hinge DOF plus a free root per human (full body)', () => {
    const { model, name, body, joint } = compile(DEFAULT_SCENE);
    for (const human of HUMANS) {
      const bodies = Array.from({ length: model.nbody }, (_, b) => name(body, b)).filter((n) =>
        n.startsWith(`${human}/`),
      );
      expect(bodies).toHaveLength(17);
      const joints = Array.from({ length: model.njnt }, (_, j) => ({
        n: name(joint, j),
        t: (model.jnt_type as Int32Array)[j],
      })).filter((j) => j.n.startsWith(`${human}/`));
      expect(joints.filter((j) => j.t === mj.mjtJoint.mjJNT_HINGE.value)).toHaveLength(36);
      expect(joints.filter((j) => j.t === mj.mjtJoint.mjJNT_FREE.value)).toHaveLength(1);
    }
    expect(model.nv).toBe(2 * (36 + 6));
    expect(model.nu).toBe(72);
    model.delete();
  });

  it('upper-body mode has the 9 bodies and 20 DOF above the pelvis', () => {
    const { model } = compile({ ...DEFAULT_SCENE, upperBody: true });
    expect(model.nbody).toBe(1 + 2 * 9);
    expect(model.nv).toBe(2 * (20 + 6));
    model.delete();
  });

  it('gives every body its Table 2 mass (within 1 %) and the total of 94 % of the weight', () => {
    for (const weightKg of [65, 80]) {
      const { model, name, body } = compile({ ...DEFAULT_SCENE, weightKg });
      const masses = model.body_mass as Float64Array;
      for (let b = 1; b < model.nbody; b++) {
        const role = name(body, b).split('/')[1] as never;
        const expected = (BODY_PARAMS.links[linkOfRole(role)].massPercent / 100) * weightKg;
        expect(Math.abs(masses[b] - expected) / expected).toBeLessThan(0.01);
      }
      const total = Array.from(masses).reduce((s, m) => s + m, 0);
      expect(total).toBeCloseTo(2 * 0.94 * weightKg, 6);
      model.delete();
    }
  });

  it('builds ellipsoids whose inertia is M/20 (l_y² + l_z²) from Table 2 axes', () => {
    const { model, name, body } = compile(DEFAULT_SCENE);
    const inertia = model.body_inertia as Float64Array;
    const masses = model.body_mass as Float64Array;
    const b = Array.from({ length: model.nbody }, (_, i) => name(body, i)).indexOf('vh/chest');
    const [left, up, fwd] = BODY_PARAMS.links.chest.axesRatio.map((r) => r * 1.7);
    const sorted = Array.from(inertia.slice(3 * b, 3 * b + 3)).sort((x, y) => x - y);
    const expected = [
      (masses[b] / 20) * (left ** 2 + fwd ** 2),
      (masses[b] / 20) * (fwd ** 2 + up ** 2),
      (masses[b] / 20) * (left ** 2 + up ** 2),
    ].sort((x, y) => x - y);
    sorted.forEach((v, i) => expect(v).toBeCloseTo(expected[i], 9));
    model.delete();
  });

  it('gives every hinge its Table 3–5 range', () => {
    const { model, name, joint } = compile(DEFAULT_SCENE);
    const range = model.jnt_range as Float64Array;
    let checked = 0;
    for (let j = 0; j < model.njnt; j++) {
      const n = name(joint, j);
      const info = hinges(n.startsWith('vh/') ? 'vh' : 'avatar', false).find((h) => h.name === n);
      if (!info) continue;
      const dof = BODY_PARAMS.joints[info.joint].dofs.find((d) => d.name === info.dof)!;
      expect(range[2 * j]).toBeCloseTo((dof.rangeDeg[0] * Math.PI) / 180, 9);
      expect(range[2 * j + 1]).toBeCloseTo((dof.rangeDeg[1] * Math.PI) / 180, 9);
      checked++;
    }
    expect(checked).toBe(72);
    model.delete();
  });

  it('mirrors rotation axes so + is the same motion on both sides', () => {
    expect(mirrorAxis([0, 0, -1])).toEqual([-0, 0, 1]);
    expect(mirrorAxis([0, -1, 0])).toEqual([-0, -1, -0]);
    const { model, name, joint } = compile(DEFAULT_SCENE);
    const axis = model.jnt_axis as Float64Array;
    const idx = (n: string) => Array.from({ length: model.njnt }, (_, j) => name(joint, j)).indexOf(n);
    const l = idx('vh/left_shoulder_horizontal_adduction');
    const r = idx('vh/right_shoulder_horizontal_adduction');
    expect([axis[3 * l], axis[3 * l + 1], axis[3 * l + 2]]).toEqual([0, 0, -1]);
    expect([axis[3 * r], axis[3 * r + 1], axis[3 * r + 2]]).toEqual([0, 0, 1]);
    model.delete();
  });

  it('lets no human collide with itself, only with the other human and the floor', () => {
    const { model, name, geom } = compile(DEFAULT_SCENE);
    const ct = model.geom_contype as Int32Array;
    const ca = model.geom_conaffinity as Int32Array;
    const owner = (g: number) => name(geom, g).split('/')[0];
    const collides = (a: number, b: number) => (ct[a] & ca[b]) !== 0 || (ct[b] & ca[a]) !== 0;
    for (let a = 0; a < model.ngeom; a++) {
      for (let b = a + 1; b < model.ngeom; b++) {
        expect(collides(a, b), `${name(geom, a)} vs ${name(geom, b)}`).toBe(owner(a) !== owner(b));
      }
    }
    model.delete();
  });

  it('places the head top at the body height and the avatar at a reach distance of about 0.8 m', () => {
    for (const h of [1.6, 1.7, 1.85]) {
      const l = layout(h);
      expect(l.headCentreHeightM + (BODY_PARAMS.links.head.axesRatio[1] * h) / 2).toBeCloseTo(h, 9);
    }
    expect(defaultDistanceM(1.7)).toBeGreaterThan(0.65);
    expect(defaultDistanceM(1.7)).toBeLessThan(0.85);
    expect(defaultDistanceM(1.9)).toBeGreaterThan(defaultDistanceM(1.7));
  });

  it('lists every body of the role table', () => {
    const links = new Set(humanRoles(false).map(linkOfRole));
    expect([...links].sort()).toEqual(Object.keys(BODY_PARAMS.links).sort() as LinkName[]);
  });
});

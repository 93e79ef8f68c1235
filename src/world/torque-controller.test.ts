import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { humanRoles } from '../body/roles';
import { BALANCE } from '../control/gains';
import { reachTargets, type Reach } from '../control/reach';
import { dist } from '../math/vec';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { FALL_SHARE, pushChest, recoveredByStepping, RETURN_WITHIN_M } from './push-trial';
import { NO_COMMANDS, World } from './world';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

const TORQUE: SceneOptions = { ...DEFAULT_SCENE, vhControl: 'torque' };

/**
 * After each step: the largest applied wrench component on any VH body and the most any motor exceeded its limit
 * (issue 12: torque control never applies a wrench and no motor is ever over its strength).
 */
function motorWatch(world: World) {
  const sim = world.sim;
  const vhBodies = humanRoles(false).map((r) => sim.bodyId('vh', r));
  const limits = hinges('vh', false).map((h) => ({ a: sim.actuatorId(h.name), limit: strengthNm(h, TORQUE) }));
  const w = new Float64Array(6);
  const worst = { wrench: 0, overLimitNm: -Infinity };
  const sample = () => {
    for (const b of vhBodies) {
      sim.appliedWrench(b, w);
      for (const x of w) worst.wrench = Math.max(worst.wrench, Math.abs(x));
    }
    const f = sim.actuatorForces();
    for (const { a, limit } of limits) worst.overLimitNm = Math.max(worst.overLimitNm, Math.abs(f[a]) - limit);
  };
  return { worst, sample };
}

describe('torque control', () => {
  it('moves the VH by joint torques only: zero xfrc_applied on the VH and no motor above its limit, every step', () => {
    const world = new World(mj, TORQUE);
    const watch = motorWatch(world);
    const head0 = world.bodyPos('vh', 'head');
    const reach = (t: number) => ({
      vh: {
        bodyTargets: [
          {
            role: 'right_hand' as const,
            pos: [head0[0] + 0.3, -0.1, head0[2] - 0.1] as const,
            vel: [0, 0, 0] as const,
          },
        ]
          .filter(() => t > 0.1)
          .map((b) => ({
            ...b,
            pos: [...b.pos] as [number, number, number],
            vel: [...b.vel] as [number, number, number],
          })),
      },
      avatar: { bodyTargets: [] },
    });
    for (let i = 0; i < 400; i++) {
      world.step(reach);
      watch.sample();
    }
    expect(watch.worst.wrench).toBe(0);
    expect(watch.worst.overLimitNm).toBeLessThanOrEqual(1e-9);
    // The motors did the work: the reaching hand moved towards its target.
    expect(world.bodyPos('vh', 'right_hand')[0]).toBeGreaterThan(head0[0] + 0.1);
    world.dispose();
  });
});

describe('balance on its own feet', () => {
  it('stands in guard for 60 s on its motors alone, head within 5 cm, no applied wrench, no motor over its limit', () => {
    const world = new World(mj, TORQUE);
    const watch = motorWatch(world);
    const head0 = world.bodyPos('vh', 'head');
    let worstHeadM = 0;
    const steps = Math.round(60 / TORQUE.timestepS);
    for (let i = 0; i < steps; i++) {
      world.step(() => NO_COMMANDS);
      watch.sample();
      worstHeadM = Math.max(worstHeadM, dist(world.bodyPos('vh', 'head'), head0));
    }
    expect(world.time).toBeGreaterThanOrEqual(60 - 1e-9);
    expect(watch.worst.wrench).toBe(0);
    expect(watch.worst.overLimitNm).toBeLessThanOrEqual(1e-9);
    expect(worstHeadM).toBeLessThan(0.05);
    world.dispose();
  }, 240_000);

  it.each([0.002, 0.004])('stands at Sim β’s coarser step too (Δt1 = %s s): the joint dampers are implicit', (dt) => {
    const world = new World(mj, { ...TORQUE, timestepS: dt });
    const z0 = world.bodyPos('vh', 'waist')[2];
    const head0 = world.bodyPos('vh', 'head');
    let lowest = z0;
    for (let i = 0; i < Math.round(3 / dt); i++) {
      world.step(() => NO_COMMANDS);
      lowest = Math.min(lowest, world.bodyPos('vh', 'waist')[2]);
    }
    expect(lowest).toBeGreaterThan(0.97 * z0);
    expect(dist(world.bodyPos('vh', 'head'), head0)).toBeLessThan(0.02);
    world.dispose();
  });

  it('steps back only as far as planted feet allow: the chest and head go with the waist, and the VH stays put', () => {
    const world = new World(mj, TORQUE);
    for (let i = 0; i < 300; i++) world.step(() => NO_COMMANDS);
    const z0 = world.bodyPos('vh', 'waist')[2];
    const com0 = world.centreOfMass('vh');
    const t0 = world.time;
    // The mind's step back (0.2 m along the punch in 0.1 s): moved on alone, the trunk leaned out over the heels
    // and the VH staggered back 27 cm.
    const reaches: Reach[] = (['waist', 'chest', 'head'] as const).map((role) => {
      const at = world.bodyPos('vh', role);
      return { role, from: at, to: [at[0] - 0.2, at[1], at[2]], t0, tf: t0 + 0.1 };
    });
    let lowest = z0;
    for (let i = 0; i < Math.round(2 / TORQUE.timestepS); i++) {
      world.step((t) => ({ vh: { bodyTargets: reachTargets(reaches, t) }, avatar: { bodyTargets: [] } }));
      lowest = Math.min(lowest, world.bodyPos('vh', 'waist')[2]);
    }
    expect(lowest).toBeGreaterThan(0.97 * z0);
    expect(dist(world.centreOfMass('vh'), com0)).toBeLessThan(BALANCE.comShiftMaxM + 0.01);
    world.dispose();
  });

  // In place (no step) it recovers from 5 N·s forwards (not 7), 21 sideways (not 25) and 25 backwards (not 30)
  // (docs/body-strength.md); the tests push at or a little under those.
  it.each([
    ['forwards', 4, [1, 0, 0]],
    ['sideways', 21, [0, 1, 0]],
    ['backwards', 18, [-1, 0, 0]],
  ] as const)('recovers from a push to the chest %s of %d N·s', (_, impulseNs, dir) => {
    const o = pushChest(mj, TORQUE, [...dir], impulseNs);
    // The push moved it, it did not fall, and it came back to where it stood without a step.
    expect(o.furthestM).toBeGreaterThan(0.01);
    expect(o.lowestShare).toBeGreaterThan(FALL_SHARE);
    expect(o.endM).toBeLessThan(RETURN_WITHIN_M);
    expect(o.steps).toBe(0);
  });

  // Caught by one step (`npm run bench -- torque`, docs/body-strength.md): forwards up to 35 N·s, backwards and to
  // either side up to 40.
  it.each([
    ['forwards', [1, 0, 0]],
    ['backwards and to the left', [-Math.SQRT1_2, Math.SQRT1_2, 0]],
    ['backwards and to the right', [-Math.SQRT1_2, -Math.SQRT1_2, 0]],
  ] as const)('steps when a push is too large for its ankles and hips: 30 N·s %s, one step, then at rest', (_, dir) => {
    const o = pushChest(mj, TORQUE, [...dir], 30, 6);
    expect(o.steps).toBe(1);
    expect(recoveredByStepping(o)).toBe(true);
    expect(o.endM).toBeGreaterThan(0.05);
  });

  it('steps back into guard once its body is over one foot: 40 N·s backwards, one step, then the other foot beside it', () => {
    const o = pushChest(mj, TORQUE, [-1, 0, 0], 40, 6);
    expect(o.steps).toBe(1);
    expect(o.returns).toBe(1);
    expect(recoveredByStepping(o)).toBe(true);
    expect(o.endsInGuard).toBe(true);
  });
});

import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import { PUNCH_STOP_CONTACT_N } from '../input/punch';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { NO_COMMANDS } from '../world/world';
import { SimAlpha } from './sim-alpha';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

describe('Sim α standing', () => {
  it.each([false, true])('holds the guard without drifting (upper body: %s)', (upperBody) => {
    const w = new SimAlpha(mj, { ...DEFAULT_SCENE, upperBody });
    w.run(5000);
    const settled = w.snapshot();
    w.run(20000);
    const later = w.snapshot();
    for (const h of ['vh', 'avatar'] as const) {
      for (const role of ['head', 'waist', 'left_hand', 'right_hand'] as const) {
        const a = settled[h][role].pos;
        const b = later[h][role].pos;
        expect(
          Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]),
          `${h} ${role} moved between 5 s and 25 s`,
        ).toBeLessThan(0.002);
      }
    }
    w.dispose();
  });
});

/** Pressing on at the hand's 250 N to the end of its way out, the fist gave a held guard 54–57 N·s. */
const IMPULSE_BOUND_NS = 15;

describe('a user punch', () => {
  it.each(['torque', 'pelvis hold'] as const)(
    'goes home once the VH’s guard has stopped it, as a punch does, instead of pressing on (%s)',
    (vhControl) => {
      const w = new SimAlpha(mj, { ...DEFAULT_SCENE, vhControl });
      w.run(300);
      // Through the guarding forearm to the chest behind it: the forearm is in the way.
      const fa = w.bodyPos('vh', 'right_forearm');
      const p = w.punch({ hand: 'left', target: [fa[0] - 0.15, fa[1], fa[2]], peakSpeedMps: 5 });
      let stopS: number | undefined;
      let impulseNs = 0;
      while (w.time < p.startS + p.durationS + p.returnS) {
        const contacts = w.tick().filter((c) => c.avatarRole === 'left_hand');
        for (const c of contacts) impulseNs += Math.hypot(...c.forceOnAvatarN) * w.timestep;
        if (stopS === undefined && contacts.some((c) => c.normalForceN >= PUNCH_STOP_CONTACT_N)) stopS = w.time;
        // Stopped, the user's hand goes home: away from the VH (+x).
        const going = stopS !== undefined && w.time > stopS + 0.005 && w.time < stopS + p.returnS - 0.005;
        if (going) expect(w.userHand('left').vel[0]).toBeGreaterThan(0);
      }
      expect(stopS).toBeLessThan(p.startS + p.durationS);
      expect(impulseNs).toBeLessThan(IMPULSE_BOUND_NS);
      w.dispose();
    },
  );
});

describe('a VH that falls', () => {
  it('is stood up in guard once it has lain FALLEN_RESET_S, and the page is told', () => {
    const w = new SimAlpha(mj, { ...DEFAULT_SCENE, vhControl: 'torque' });
    w.run(300);
    const standing = w.bodyPos('vh', 'waist')[2];
    const falls: number[] = [];
    w.onFallen = (t) => falls.push(t);
    // 300 N·s to the chest in 10 ms: far beyond any push it recovers (docs/body-strength.md).
    for (let i = 0; i < 10; i++)
      w.world.step(() => NO_COMMANDS, { human: 'vh', role: 'chest', forceN: [-30000, 0, 0] });
    let lowest = standing;
    for (let i = 0; i < 6000 && falls.length === 0; i++) {
      w.tick();
      lowest = Math.min(lowest, w.bodyPos('vh', 'waist')[2]);
    }
    expect(lowest).toBeLessThan(0.7 * standing);
    expect(falls).toHaveLength(1);
    // The time it lay fallen until, not the reset world's 0.
    expect(falls[0]).toBeGreaterThan(0.3 + 1);
    expect(Math.abs(w.bodyPos('vh', 'waist')[2] - standing)).toBeLessThan(0.01);
    w.run(2000);
    expect(falls).toHaveLength(1);
    expect(Math.abs(w.bodyPos('vh', 'waist')[2] - standing)).toBeLessThan(0.01);
    w.dispose();
  });
});

describe('the threat targets', () => {
  it('are the guard over the VH’s feet where they now stand: a balance step takes them along', () => {
    const w = new SimAlpha(mj, { ...DEFAULT_SCENE, vhControl: 'torque' });
    w.run(300);
    const feet = () => {
      const l = w.bodyPos('vh', 'left_foot');
      const r = w.bodyPos('vh', 'right_foot');
      return [(l[0] + r[0]) / 2, (l[1] + r[1]) / 2];
    };
    const feet0 = feet();
    const head0 = w.vhTargets.head.pos;
    // 40 N·s backwards in 10 ms: one balance step back, then the other foot beside it (torque-controller.test.ts).
    for (let i = 0; i < 10; i++) w.world.step(() => NO_COMMANDS, { human: 'vh', role: 'chest', forceN: [-4000, 0, 0] });
    w.run(4000);
    const moved = [feet()[0] - feet0[0], feet()[1] - feet0[1]];
    expect(Math.hypot(moved[0], moved[1])).toBeGreaterThan(0.05);
    const head = w.vhTargets.head.pos;
    expect(head[0] - head0[0]).toBeCloseTo(moved[0], 6);
    expect(head[1] - head0[1]).toBeCloseTo(moved[1], 6);
    expect(head[2]).toBe(head0[2]);
    w.dispose();
  });
});

import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { SimAlpha } from './sim-alpha';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

// physics/sim.test.ts's contact force, seen through a punch in Sim α (physics/ may not import game/).
describe('physics boundary', () => {
  it('gives the contact force on the avatar pushing it away from the VH', () => {
    const w = new SimAlpha(mj, DEFAULT_SCENE);
    w.run(100);
    const head = w.bodyPos('vh', 'head');
    w.punch({ hand: 'right', target: [head[0], head[1], head[2]], duration: 0.2 });
    let seen = false;
    for (let i = 0; i < 300 && !seen; i++) {
      for (const c of w.tick()) {
        // Whatever the fist meets first (the guard or the head): it snaps back from there (input/punch.ts).
        if (c.avatarRole !== 'right_hand' || c.normalForceN < 5) continue;
        seen = true;
        // The VH is at −x of the avatar, so the VH pushes the avatar's fist towards +x.
        expect(c.forceOnAvatarN[0]).toBeGreaterThan(0);
        expect(Math.hypot(...c.forceOnAvatarN)).toBeGreaterThanOrEqual(c.normalForceN - 1e-9);
      }
    }
    expect(seen).toBe(true);
    w.dispose();
  });
});

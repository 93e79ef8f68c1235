import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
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

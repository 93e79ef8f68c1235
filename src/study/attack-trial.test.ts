import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { attackTrials } from './attack-trial';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

describe('the 8 attacks of section 4.3, answered (manual clock, seeded)', () => {
  it.each([
    ['torque', 17],
    ['torque', 23],
    ['pelvis hold', 17],
  ] as const)('%s, seed %i: none lands, none throws the VH', async (vhControl, seed) => {
    const out = await attackTrials(mj, { ...DEFAULT_SCENE, vhControl }, seed);
    expect(out).toHaveLength(8);
    for (const o of out) {
      expect(o.landed, `${o.attack} landed`).toBe(false);
      // Fallen: the waist below 0.7 of its standing height (issue 12).
      expect(o.fell, `${o.attack} threw the VH (waist at ${o.lowestShare.toFixed(2)})`).toBe(false);
    }
  });
});

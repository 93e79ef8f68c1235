import { beforeAll, describe, expect, it } from 'vitest';
import { legAngles } from '../body/leg-ik';
import { DEFAULT_SCENE } from '../body/mjcf';
import { SIDES } from '../body/roles';
import { rotateInverse } from '../math/vec';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { NO_COMMANDS, World } from './world';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

describe('the leg’s inverse kinematics', () => {
  it('gives back the joint angles MuJoCo’s own kinematics put each ankle at, standing', () => {
    const world = new World(mj, { ...DEFAULT_SCENE, vhControl: 'torque' });
    const sim = world.sim;
    const deg = (name: string) => (sim.actuatorAngle(sim.actuatorId(`vh/${name}`)) * 180) / Math.PI;
    for (let i = 0; i < 300; i++) world.step(() => NO_COMMANDS);
    const q = world.bodyQuat('vh', 'waist');
    for (const side of SIDES) {
      const hip = sim.origin(sim.bodyId('vh', `${side}_thigh`), new Float64Array(3));
      const ankle = sim.origin(sim.bodyId('vh', `${side}_foot`), new Float64Array(3));
      const d = rotateInverse(q, [ankle[0] - hip[0], ankle[1] - hip[1], ankle[2] - hip[2]]);
      const a = legAngles(d, 0.3961, 0.3961, side);
      const toDeg = (r: number) => (r * 180) / Math.PI;
      expect(Math.abs(toDeg(a.hipFlexionRad) - deg(`${side}_hip_flexion`))).toBeLessThan(0.2);
      expect(Math.abs(toDeg(a.hipAbductionRad) - deg(`${side}_hip_abduction`))).toBeLessThan(0.2);
      expect(Math.abs(toDeg(a.kneeFlexionRad) - Math.abs(deg(`${side}_knee_flexion`)))).toBeLessThan(0.2);
    }
    world.dispose();
  });
});

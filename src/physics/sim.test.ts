import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, generateSceneMjcf } from '../body/mjcf';
import type { Mujoco } from './load-mujoco';
import { nodeMujoco } from './node-mujoco';
import { DivergenceError, ModelError, Sim } from './sim';
import { ContactLog } from './contact-log';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

describe('physics boundary', () => {
  it('reports a bad model with MuJoCo’s message', () => {
    expect(() => new Sim(mj, '<mujoco><worldbody><geom type="sphere"/></worldbody>')).toThrow(ModelError);
    expect(
      () => new Sim(mj, '<mujoco><worldbody><body><geom type="ellipsoid" size="0.1"/></body></worldbody></mujoco>'),
    ).toThrow(/ellipsoid|size/i);
  });

  it('gives body velocities that match finite differences of positions', () => {
    const sim = new Sim(mj, generateSceneMjcf(DEFAULT_SCENE));
    const hand = sim.bodyId('vh', 'left_hand');
    sim.addWrench(hand, [5, -3, 8], [0, 0, 0]);
    for (let i = 0; i < 20; i++) sim.step();
    const p0 = Float64Array.from(sim.pos(hand, new Float64Array(3)));
    const v0 = Float64Array.from(sim.vel(hand, new Float64Array(3)));
    sim.step();
    const p1 = sim.pos(hand, new Float64Array(3));
    const v1 = sim.vel(hand, new Float64Array(3));
    for (let i = 0; i < 3; i++) expect((p1[i] - p0[i]) / sim.timestep).toBeCloseTo((v0[i] + v1[i]) / 2, 2);
    expect(Math.hypot(...v1)).toBeGreaterThan(0.01);
    sim.dispose();
  });

  it('restores the exact integration state', () => {
    const sim = new Sim(mj, generateSceneMjcf(DEFAULT_SCENE));
    for (let i = 0; i < 50; i++) sim.step();
    const s = sim.getState();
    expect(s.length).toBe(sim.stateSize);
    const head = sim.bodyId('vh', 'head');
    for (let i = 0; i < 30; i++) sim.step();
    const after = Float64Array.from(sim.pos(head, new Float64Array(3)));
    sim.setState(s);
    for (let i = 0; i < 30; i++) sim.step();
    expect(Array.from(sim.pos(head, new Float64Array(3)))).toEqual(Array.from(after));
    expect(() => sim.setState(new Float64Array(3))).toThrow(/needs/);
    sim.dispose();
  });

  it('turns a blow-up into a DivergenceError', () => {
    const sim = new Sim(mj, generateSceneMjcf(DEFAULT_SCENE));
    const hand = sim.bodyId('vh', 'left_hand');
    expect(() => {
      for (let i = 0; i < 100; i++) {
        sim.addWrench(hand, [1e30, 0, 0], [0, 0, 0]);
        sim.step();
      }
    }).toThrow(DivergenceError);
    sim.dispose();
  });

  it('turns a blow-up in the very first step, at t = 0, into a DivergenceError', () => {
    const sim = new Sim(mj, generateSceneMjcf(DEFAULT_SCENE));
    const hand = sim.bodyId('vh', 'left_hand');
    const start = sim.getState();
    // MuJoCo resets the data to t = 0 and then integrates once: time reads Δt, as after a good first step.
    const blowUp = () => {
      sim.beginStep();
      sim.addWrench(hand, [1e30, 0, 0], [0, 0, 0]);
      sim.endStep();
    };
    expect(blowUp).toThrow(new DivergenceError(0));
    // Again after the page's reset, and from a restored t = 0 state (Sim β's rollouts), where the counters that
    // MuJoCo left at 1 must not hide the next one.
    sim.reset();
    expect(blowUp).toThrow(DivergenceError);
    sim.setState(start);
    expect(blowUp).toThrow(DivergenceError);
    // A bad position (caught in mj_step1), restored at t = 0; the state's first number is the time.
    const badPos = Float64Array.from(start);
    badPos[1] = NaN;
    sim.setState(badPos);
    expect(() => sim.step()).toThrow(DivergenceError);
    // A good first step from the same restored state, after all that, is not one.
    sim.setState(start);
    expect(() => sim.step()).not.toThrow();
    expect(sim.time).toBeCloseTo(sim.timestep, 12);
    sim.dispose();
  });

  it('logs each touching pair once, with its first time and peak force', () => {
    const log = new ContactLog();
    const f: [number, number, number] = [0, 0, 0];
    log.record(0.1, [{ vhRole: 'head', avatarRole: 'right_hand', pos: [0, 0, 0], normalForceN: 5, forceOnAvatarN: f }]);
    log.record(0.2, [
      { vhRole: 'head', avatarRole: 'right_hand', pos: [0, 0, 0], normalForceN: 9, forceOnAvatarN: f },
      { vhRole: 'chest', avatarRole: 'left_hand', pos: [0, 0, 0], normalForceN: 1, forceOnAvatarN: f },
    ]);
    expect(log.touched()).toEqual([
      { vh: 'head', avatar: 'right_hand', firstContactS: 0.1, peakNormalForceN: 9 },
      { vh: 'chest', avatar: 'left_hand', firstContactS: 0.2, peakNormalForceN: 1 },
    ]);
  });
});

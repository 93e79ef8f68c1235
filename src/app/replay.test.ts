import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SCENE } from '../body/mjcf';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { SimAlpha } from '../game/sim-alpha';
import {
  EXCHANGE_GAP_S,
  EXCHANGE_LEAD_S,
  EXCHANGE_MAX_S,
  EXCHANGE_MIN_S,
  exchangeStartS,
  REPLAY_KEEP_S,
  ReplayPlayer,
  ReplayRecorder,
  type ReplayFrame,
} from './replay';
import { FRAME_S } from '../game/stepper';

const frame = (t: number): ReplayFrame => ({
  t,
  xpos: new Float64Array(3),
  xmat: new Float64Array(9),
  bodies: { vh: {}, avatar: {} },
  paths: [],
  gaze: [0, 0, 0],
});

describe('the replay player', () => {
  const frames = Array.from({ length: 30 }, (_, i) => frame(1 + i * FRAME_S));

  it('shows the frame of the elapsed wall time, slowed by the time scale, and ends after the last', () => {
    const p = new ReplayPlayer(frames);
    expect(p.frameAt(1000, 1)?.t).toBe(frames[0].t);
    expect(p.frameAt(1000 + 10.5 * FRAME_S * 1000, 1)?.t).toBe(frames[10].t);
    expect(p.frameAt(1000 + 10.5 * FRAME_S * 4000, 0.25)?.t).toBe(frames[10].t);
    expect(p.frameAt(1000 + 31 * FRAME_S * 1000, 1)).toBeUndefined();
  });

  it('holds a chosen frame', () => {
    const p = new ReplayPlayer(frames);
    expect(p.hold(7).t).toBe(frames[7].t);
    expect(p.frameAt(1e9, 1)?.t).toBe(frames[7].t);
    expect(p.hold(99).t).toBe(frames[29].t);
  });
});

describe('the last exchange', () => {
  it('opens before the first of the last threat’s back-to-back predictions, not the last one', () => {
    const renewed = [2, 3, 3.01, 3.02, 3.03, 3.2];
    expect(exchangeStartS(renewed, 0, 4)).toBeCloseTo(3 - EXCHANGE_LEAD_S, 9);
    // A threat after a pause is a new exchange.
    expect(exchangeStartS([1, 1 + EXCHANGE_GAP_S + 0.1], 0, 4)).toBeCloseTo(1.5 - EXCHANGE_LEAD_S, 9);
  });
  it('spans at least EXCHANGE_MIN_S, reaching back when the threat was just now', () => {
    expect(exchangeStartS([3.9], 0, 4)).toBeCloseTo(4 - EXCHANGE_MIN_S, 9);
    expect(exchangeStartS([], 0, 4)).toBeCloseTo(4 - EXCHANGE_MAX_S, 9);
  });
});

describe('the replay recorder', () => {
  let mj: Mujoco;
  beforeAll(async () => {
    mj = await nodeMujoco();
  });

  it('keeps a frame every FRAME_S of Sim α, exact copies of its geoms and bodies, and finds the last exchange', () => {
    const w = new SimAlpha(mj, DEFAULT_SCENE);
    const rec = new ReplayRecorder();
    const kept: { t: number; xpos: number[]; head: number[] }[] = [];
    w.onStep = () => {
      rec.sample(w);
      const last = rec.lastExchange([]).at(-1);
      if (last && last.t === w.time && kept.at(-1)?.t !== w.time)
        kept.push({ t: w.time, xpos: [...w.sim.geomPoses().xpos], head: w.bodyPos('vh', 'head') });
    };
    w.run(Math.round((REPLAY_KEEP_S + 2) / w.timestep));
    const all = rec.lastExchange([]);
    const frameS = Math.round(FRAME_S / w.timestep) * w.timestep;
    expect(all.length).toBe(Math.floor(EXCHANGE_MAX_S / frameS + 1e-9) + 1);
    for (let i = 1; i < all.length; i++) expect(all[i].t - all[i - 1].t).toBeCloseTo(frameS, 9);
    const k = kept.find((f) => f.t === all[5].t);
    expect(k && [...all[5].xpos]).toEqual(k?.xpos);
    expect(all[5].bodies.vh.head).toEqual(k?.head);
    // An exchange opens EXCHANGE_LEAD_S before its prediction; one older than what is kept is not used.
    const triggerS = w.time - 1.5;
    const exchange = rec.lastExchange([1, triggerS]);
    expect(exchange[0].t).toBeGreaterThanOrEqual(triggerS - EXCHANGE_LEAD_S - 1e-9);
    expect(exchange[0].t).toBeLessThan(triggerS - EXCHANGE_LEAD_S + frameS);
    expect(exchange.at(-1)?.t).toBeGreaterThan(w.time - frameS);
    // A reset starts a new recording.
    w.reset();
    w.run(100);
    expect(rec.lastExchange([]).every((f) => f.t <= w.time)).toBe(true);
    w.dispose();
  });
});

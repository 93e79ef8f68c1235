import { beforeAll, describe, expect, it } from 'vitest';
import { SimAlpha } from './sim-alpha';
import { DEFAULT_SCENE } from '../body/mjcf';
import type { HumanId, Role } from '../body/roles';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { World } from '../world/world';
import { resultProblem } from '../mind/result-check';
import { runRollout, type PredictionRequest, type PredictionResult } from '../mind/sim-beta';

let mj: Mujoco;
beforeAll(async () => {
  mj = await nodeMujoco();
});

const RECORD: { human: HumanId; role: Role }[] = [
  { human: 'vh', role: 'head' },
  { human: 'vh', role: 'left_hand' },
  { human: 'vh', role: 'chest' },
  { human: 'avatar', role: 'left_hand' },
  { human: 'avatar', role: 'right_hand' },
  { human: 'avatar', role: 'head' },
];

/** A right-hand punch at the VH's head from Sim α's state now, predicted by a Sim β at Δt1 = 2 ms. */
function predictHeadPunch(alpha: SimAlpha, id: number, otherHands: PredictionRequest['handPlans'] = {}) {
  const head = alpha.bodyPos('vh', 'head');
  const punch = alpha.punch({ hand: 'right', target: [head[0] + 0.05, head[1], head[2]], duration: 0.25 });
  const beta = new World(mj, { ...DEFAULT_SCENE, timestepS: 0.002 });
  try {
    return runRollout(beta, {
      id,
      state: alpha.getState(),
      realTimeS: alpha.time,
      vhReaches: [],
      handPlans: { ...otherHands, right: { kind: 'punch', punch, home: alpha.guardHands.avatar.right } },
      horizonS: 0.5,
      mediumWindowS: 0.15,
    });
  } finally {
    beta.dispose();
  }
}

describe('Sim β', () => {
  it.each([
    ['the pelvis hold', DEFAULT_SCENE],
    ['torque control', { ...DEFAULT_SCENE, vhControl: 'torque' as const }],
  ])('reproduces Sim α’s own trajectory from the same state under the same controls, with %s', (_, scene) => {
    const alpha = new SimAlpha(mj, scene);
    alpha.run(200);
    const head = alpha.bodyPos('vh', 'head');
    // Aimed short of the VH, so no contact stops the prediction early.
    const punch = alpha.punch({ hand: 'left', target: [head[0] + 0.25, head[1] + 0.1, head[2] - 0.05], duration: 0.3 });
    const reaches = [
      {
        role: 'right_hand' as Role,
        from: alpha.bodyPos('vh', 'right_hand'),
        to: [0.45, -0.05, 1.45] as [number, number, number],
        t0: alpha.time,
        tf: alpha.time + 0.4,
      },
    ];
    alpha.mind = { update: () => reaches, reset: () => undefined, snapshot: () => undefined } as never;
    const state = alpha.getState();
    const t0 = alpha.time;

    const beta = new World(mj, scene);
    const fromBeta = runRollout(beta, {
      id: 1,
      state,
      realTimeS: t0,
      vhReaches: reaches,
      handPlans: {
        left: { kind: 'punch', punch, home: alpha.guardHands.avatar.left },
        right: { kind: 'hold', pos: alpha.guardHands.avatar.right },
      },
      horizonS: 0.5,
      mediumWindowS: 10,
      record: RECORD,
    }).trajectory!;
    expect(fromBeta.length).toBe(500);

    let worst = 0;
    for (let i = 0; i < 500; i++) {
      alpha.tick();
      const a = RECORD.flatMap((b) => alpha.bodyPos(b.human, b.role));
      a.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - fromBeta[i][k]))));
    }
    expect(worst).toBeLessThan(1e-9);
    // The motion was real: the punching hand travelled.
    expect(Math.hypot(fromBeta[499][9] - fromBeta[0][9], fromBeta[499][10] - fromBeta[0][10])).toBeGreaterThan(0.1);
    alpha.dispose();
    beta.dispose();
  });

  it('finds and classifies the contact of a punch and stops at the high one', () => {
    const alpha = new SimAlpha(mj, DEFAULT_SCENE);
    alpha.run(200);
    const r = predictHeadPunch(alpha, 7);
    expect(r.stoppedBy).toBe('high');
    expect(r.decision).toMatchObject({ vhRole: 'head', userRole: 'right_hand', pattern: 1, importance: 'high' });
    expect(r.decision!.predictedTimeS).toBeGreaterThan(alpha.time);
    expect(r.decision!.predictedTimeS).toBeLessThan(alpha.time + 0.3);
    // The local position of the contact lies on the head's ellipsoid surface (half-axes from Table 2).
    const [x, y, z] = r.decision!.vhLocal;
    const [hx, hy, hz] = [0.111 * 0.85, 0.0949 * 0.85, 0.14 * 0.85];
    expect((x / hx) ** 2 + (y / hy) ** 2 + (z / hz) ** 2).toBeGreaterThan(0.8);
    expect((x / hx) ** 2 + (y / hy) ** 2 + (z / hz) ** 2).toBeLessThan(1.2);
    expect(r.lookAheadS).toBeCloseTo(r.decision!.predictedTimeS - alpha.time, 9);
    // The mind's check passes the real result and refuses corrupted copies of it (a faulty worker's).
    const req = { id: 7, realTimeS: alpha.time, horizonS: 0.5 } as PredictionRequest;
    expect(resultProblem(req, r)).toBeUndefined();
    const bad = (change: (x: PredictionResult) => void) => {
      const copy = structuredClone(r);
      change(copy);
      return resultProblem(req, copy);
    };
    expect(bad((x) => (x.decision!.pos[0] = NaN))).toMatch(/not finite/);
    expect(bad((x) => (x.contacts[0].vhRole = 'tail' as Role))).toMatch(/unknown body/);
    expect(bad((x) => (x.contacts[0].predictedTimeS += 2))).toMatch(/outside the horizon/);
    expect(bad((x) => (x.lookAheadS = Infinity))).toMatch(/look-ahead/);
    expect(bad((x) => (x.id = 8))).toMatch(/request 8/);
    expect(bad((x) => x.handPath.push([0, NaN, 0]))).toMatch(/hand path/);
    alpha.dispose();
  });

  it('leaves out a pair already touching when it starts: a glove resting on the VH is Sim α’s present', () => {
    const alpha = new SimAlpha(mj, DEFAULT_SCENE);
    alpha.run(200);
    // The avatar's left glove pressed against the VH's right glove, and held there.
    const rest = alpha.bodyPos('vh', 'right_hand');
    alpha.input = { name: 'test', handTarget: (side) => (side === 'left' ? { pos: rest, vel: [0, 0, 0] } : undefined) };
    alpha.run(300);
    const touching = new Set(alpha.contacts.map((c) => `${c.vhRole}|${c.avatarRole}`));
    expect(touching.has('right_hand|left_hand')).toBe(true);
    const r = predictHeadPunch(alpha, 3, { left: { kind: 'hold', pos: rest } });
    expect(r.contacts.filter((c) => touching.has(`${c.vhRole}|${c.userRole}`))).toEqual([]);
    expect(r.decision).toMatchObject({ vhRole: 'head', userRole: 'right_hand', pattern: 1 });
    expect(r.decision!.predictedTimeS).toBeGreaterThan(alpha.time);
    alpha.dispose();
  });

  it('refuses a state from a different model', () => {
    const beta = new World(mj, DEFAULT_SCENE);
    expect(() =>
      runRollout(beta, {
        id: 1,
        state: new Float64Array(10),
        realTimeS: 0,
        vhReaches: [],
        handPlans: {},
        horizonS: 0.1,
        mediumWindowS: 0.1,
      }),
    ).toThrow(/same model/);
    beta.dispose();
  });
});

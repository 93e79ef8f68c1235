import { describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, generateSceneMjcf, hinges, strengthNm, type SceneOptions } from '../body/mjcf';
import { standingJointGains } from '../body/posture';
import { JOINT_STRENGTH_NM } from '../body/strength';
import { BALANCE } from './gains';
import type { FootPrint } from './stepping';
import { balanceForce, footWrenches, type Sole } from './torque-controller';
import type { TorqueRig } from './torque-rig';

const TORQUE: SceneOptions = { ...DEFAULT_SCENE, vhControl: 'torque' };
const HOLD: SceneOptions = { ...DEFAULT_SCENE, vhControl: 'pelvis hold' };

describe('the VH’s motors', () => {
  it('gives every VH hinge a motor limited to its strength, its damper implicit; the avatar keeps its posture actuators', () => {
    const xml = generateSceneMjcf(TORQUE);
    for (const h of hinges('vh', false)) {
      const r = strengthNm(h, TORQUE).toString();
      const kd = standingJointGains(h.joint, TORQUE.heightM, TORQUE.weightKg).kdNmsPerRad;
      expect(kd).toBeGreaterThan(0);
      expect(xml).toContain(
        `<general name="${h.name}" joint="${h.name}" gainprm="1" biastype="affine" biasprm="0 0 -${kd}" forcerange="-${r} ${r}"/>`,
      );
    }
    for (const h of hinges('avatar', false)) expect(xml).toContain(`<position name="${h.name}"`);
    expect(xml.match(/<general /g)).toHaveLength(hinges('vh', false).length);
  });

  it('has a strength for every dof of the parameter table and scales it with mass × height²', () => {
    for (const h of hinges('vh', false)) expect(JOINT_STRENGTH_NM[h.joint][h.dof]).toBeGreaterThan(0);
    const knee = hinges('vh', false).find((h) => h.joint === 'knee')!;
    expect(strengthNm(knee, { ...TORQUE, weightKg: 130 })).toBeCloseTo(2 * strengthNm(knee, TORQUE), 9);
    expect(strengthNm(knee, { ...TORQUE, heightM: 1.7 * 1.1 })).toBeCloseTo(1.21 * strengthNm(knee, TORQUE), 9);
  });

  it('runs the full-body VH on its motors by default; the pelvis hold (position actuators) is paper mode and upper bodies', () => {
    expect(generateSceneMjcf(DEFAULT_SCENE)).toContain('<general ');
    expect(generateSceneMjcf(HOLD)).not.toContain('<general ');
    expect(generateSceneMjcf({ ...TORQUE, upperBody: true })).not.toContain('<general ');
  });
});

describe('the balance formulas', () => {
  // Soles 12 cm long, 6 cm wide, their centres 4 cm ahead of the ankles.
  const sole = { heelM: 0.02, toeM: 0.1, halfWidthM: 0.03 };
  const rig = {
    massKg: 65,
    gravityMps2: 9.81,
    sole,
    comTarget: [0.02, 0, 0.93],
    balance: BALANCE,
  } as unknown as TorqueRig;

  it('asks the ground for the weight, and a spring and damper on the centre of mass', () => {
    const f = balanceForce(rig, [0.03, -0.01, 0.93], [0.1, 0, 0], [0, 0, 0]);
    expect(f[2]).toBeCloseTo(65 * 9.81, 9);
    expect(f[0]).toBeCloseTo(BALANCE.comKp * -0.01 - BALANCE.comKd * 0.1, 9);
    expect(f[1]).toBeCloseTo(BALANCE.comKp * 0.01, 9);
    // A waist target moves the centre of mass, never beyond what planted feet allow.
    const far = balanceForce(rig, [0.02, 0, 0.93], [0, 0, 0], [-1, 0, 0]);
    expect(far[0]).toBeCloseTo(-BALANCE.comKp * BALANCE.comShiftMaxM, 9);
  });

  const prints: [FootPrint, FootPrint] = [
    { ankle: [0, 0.15, 0.03], yawRad: 0 },
    { ankle: [0, -0.15, 0.03], yawRad: 0 },
  ];
  const soles: [Sole, Sole] = [{ centre: [0.04, 0.15, 0.03] }, { centre: [0.04, -0.15, 0.03] }];

  it('shares the weight by where the centre of pressure must be, and keeps it on the soles', () => {
    const even = footWrenches(rig, prints, soles, [0.04, 0, 0.93], [0, 0, 600]);
    expect(even[0].force).toEqual([0, 0, 300]);
    expect(even[1].force).toEqual([0, 0, 300]);
    expect(even[0].torque[1]).toBeCloseTo(0, 9);
    const left = footWrenches(rig, prints, soles, [0.04, 0.075, 0.93], [0, 0, 600]);
    expect(left[0].force[2]).toBeCloseTo(450, 9);
    // A push to the right is the weight shifted to the left foot (the centre of pressure left of the centre of mass).
    const pushRight = footWrenches(rig, prints, soles, [0.04, 0, 0.93], [0, -60, 600]);
    expect(pushRight[0].force[2]).toBeGreaterThan(300);
    // Each foot keeps some weight, so friction holds it.
    const far = footWrenches(rig, prints, soles, [0.04, 0.5, 0.93], [0, 0, 600]);
    expect(far[1].force[2]).toBeCloseTo(600 * BALANCE.minFootLoadShare, 9);
    // The centre of mass 5 cm ahead of the soles: the ground's moment tips it back (−y), the load on the toes;
    // capped where the centre of pressure reaches the sole's front.
    const ahead = footWrenches(rig, prints, soles, [0.09, 0, 0.93], [0, 0, 600]);
    expect(ahead[0].torque[1]).toBeCloseTo(-0.5 * 600 * 0.05, 9);
    const tooFar = footWrenches(rig, prints, soles, [0.3, 0, 0.93], [0, 0, 600]);
    expect(tooFar[0].torque[1]).toBeCloseTo(-300 * 0.06, 9);
  });
});

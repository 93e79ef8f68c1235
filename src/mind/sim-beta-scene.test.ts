import { describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, generateSceneMjcf } from '../body/mjcf';
import { simBetaScene } from './sim-beta-scene';

const noSlipOf = (xml: string) => Number(/noslip_iterations="(\d+)"/.exec(xml)?.[1]);

describe('Sim β’s scene', () => {
  it('is Sim α’s at Δt1, without the no-slip pass at a coarser step and with it at Sim α’s own', () => {
    expect(noSlipOf(generateSceneMjcf(DEFAULT_SCENE))).toBeGreaterThan(0);
    const coarse = simBetaScene(DEFAULT_SCENE, 0.004);
    expect(coarse).toEqual({ ...DEFAULT_SCENE, timestepS: 0.004, noSlip: false });
    expect(noSlipOf(generateSceneMjcf(coarse))).toBe(0);
    const exact = simBetaScene(DEFAULT_SCENE, DEFAULT_SCENE.timestepS);
    expect(noSlipOf(generateSceneMjcf(exact))).toBe(noSlipOf(generateSceneMjcf(DEFAULT_SCENE)));
  });
});

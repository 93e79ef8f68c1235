// Sim β's scene: Sim α's, stepped at Δt1. At a coarser step than Sim α's it also leaves out the no-slip pass, which
// costs a quarter of a step: it holds the standing humans against a creep of 1 mm/s over tens of seconds, and a
// rollout lasts half a second (the same 0.5 s rollout differs from Sim α by 3.95 mm with it and without it, Node,
// Δt1 = 4 ms). At Δt1 = Δt0 Sim β keeps it, so that the fidelity check can be bit-exact.
import type { SceneOptions } from '../body/mjcf';
import { DEFAULT_MIND_PARAMS } from './params';

export function simBetaScene(
  alpha: SceneOptions,
  timestepS: number = DEFAULT_MIND_PARAMS.simBetaTimestepS,
): SceneOptions {
  return { ...alpha, timestepS, noSlip: Math.abs(timestepS - alpha.timestepS) < 1e-12 && alpha.noSlip !== false };
}

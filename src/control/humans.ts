// Both humans' controllers for one step: the single entry point Sim α and Sim β share.
import type { SceneOptions } from '../body/mjcf';
import type { HumanId } from '../body/roles';
import type { BodyView } from '../physics/body-view';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from './gains';
import { buildRig, controlHuman, type HumanCommand, type HumanRig } from './human-controller';

export type Rigs = Record<HumanId, HumanRig>;

/** Build both rigs; call right after the sim is reset to the guard stance (the pelvis targets come from it). */
export function rigHumans(view: BodyView, scene: SceneOptions, gains: ControlGains = DEFAULT_CONTROL_GAINS): Rigs {
  const opts = {
    upperBody: scene.upperBody,
    heightM: scene.heightM,
    weightKg: scene.weightKg,
    gravityMps2: view.gravityMps2,
  };
  return { vh: buildRig(view, 'vh', opts, gains), avatar: buildRig(view, 'avatar', opts, gains) };
}

export function controlBoth(view: BodyView, rigs: Rigs, vh: HumanCommand, avatar: HumanCommand): void {
  view.clearWrenches();
  controlHuman(view, rigs.vh, vh);
  controlHuman(view, rigs.avatar, avatar);
}

// Both humans' controllers for one step: the single entry point Sim α and Sim β share.
import { vhOnTorques, type SceneOptions } from '../body/mjcf';
import type { HumanId } from '../body/roles';
import type { BodyView } from '../physics/body-view';
import { BALANCE, DEFAULT_CONTROL_GAINS, type ControlGains } from './gains';
import { buildRig, controlHuman, type HumanCommand, type HumanRig } from './human-controller';
import { controlTorque } from './torque-controller';
import { buildTorqueRig, type TorqueRig } from './torque-rig';

export type Rigs = Record<HumanId, HumanRig> & {
  /** The VH's motor rig when it runs on joint torques (SceneOptions.vhControl = 'torque'). */
  vhTorque?: TorqueRig;
};

/** Build both rigs; call right after the sim is reset to the guard stance (the pelvis targets come from it). */
export function rigHumans(view: BodyView, scene: SceneOptions, gains: ControlGains = DEFAULT_CONTROL_GAINS): Rigs {
  const opts = {
    upperBody: scene.upperBody,
    heightM: scene.heightM,
    weightKg: scene.weightKg,
    gravityMps2: view.gravityMps2,
  };
  const vh = buildRig(view, 'vh', opts, gains);
  return {
    vh,
    avatar: buildRig(view, 'avatar', opts, gains),
    vhTorque: vhOnTorques(scene) ? buildTorqueRig(view, vh, scene, BALANCE) : undefined,
  };
}

export function controlBoth(view: BodyView, rigs: Rigs, vh: HumanCommand, avatar: HumanCommand): void {
  view.clearWrenches();
  if (rigs.vhTorque) controlTorque(view, rigs.vhTorque, vh);
  else controlHuman(view, rigs.vh, vh);
  controlHuman(view, rigs.avatar, avatar);
}

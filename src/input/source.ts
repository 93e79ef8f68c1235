// The input-source interface: per hand, a target position and velocity at time t (mouse, SPIDAR-H, script).
import type { Side } from '../body/roles';
import type { Vec3 } from '../math/vec';

export interface HandTarget {
  pos: Vec3;
  vel: Vec3;
}

export interface InputSource {
  readonly name: string;
  /** The user's hand target at simulation time t, world frame; undefined = hold the guard position. */
  handTarget(hand: Side, t: number): HandTarget | undefined;
  /** Sim α's step at time t begins (once a step, before any handTarget for it): a source with moves starts them. */
  update?(t: number): void;
}

/** No user input: both hands stay in guard. */
export const IDLE_SOURCE: InputSource = { name: 'idle', handTarget: () => undefined };

// A study clip: the VH's motion in one recorded attack, as pose trajectories of its bodies (paper 4.3's clips show
// the VH alone; the avatar is not stored).
import type { Role } from '../body/roles';
import type { Quat, Vec3 } from '../math/vec';
import type { Condition } from './design';
import { attackKey, type Attack } from './regions';

export interface BodyPose {
  /** Centre of mass, world frame, m. */
  pos: Vec3;
  /** MuJoCo's (w x y z). */
  quat: Quat;
}

export interface ClipFrame {
  /** Sim α time, s. */
  t: number;
  /** The VH's bodies only, by role. */
  bodies: Partial<Record<Role, BodyPose>>;
}

export interface Clip {
  id: string;
  attack: Attack;
  condition: Condition;
  seed: number;
  /** Time between frames, s. */
  dtS: number;
  punchStartS: number;
  /** When the avatar's fist is due at the region. */
  contactDueS: number;
  /** The first touch of the two humans after the punch started (a block or a hit), if any. */
  firstContactS?: number;
  frames: ClipFrame[];
}

/** The id of the recording a trial shows (design.ts: (attack, condition, variation) names one recording). */
export const clipId = (attack: Attack, condition: Condition, variation: number): string =>
  `${attackKey(attack)}/${condition}/${variation}`;

/**
 * When a clip stops at a share of the punch shown: that share of the way from the punch start to when the fist is
 * due; 1 plays the whole clip.
 */
export function shownUntilS(clip: Clip, occlusion: number): number {
  return occlusion >= 1
    ? clip.frames[clip.frames.length - 1].t
    : clip.punchStartS + occlusion * (clip.contactDueS - clip.punchStartS);
}

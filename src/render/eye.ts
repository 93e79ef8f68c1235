// Where the user's camera sits, from the avatar's head: the page's views and the study's fixed camera share it.
import type { ViewOptions } from './view';

/** The user camera sits this far behind the avatar's head (along +x, away from the VH), m. */
const USER_VIEW_BEHIND_HEAD_M = 0.3;
/** The avatar's eyes relative to its head's centre (it faces −x), m. */
const EYE_AHEAD_OF_HEAD_M = 0.06;
const EYE_ABOVE_HEAD_M = 0.03;

/**
 * The user's viewpoint at the avatar's eyes: for the projector exactly there (life-size needs the true eye), for
 * the other views a little behind the head so the avatar's own arms are in view.
 */
export function avatarEye(avatarHead: ArrayLike<number>, camera: ViewOptions['camera']): [number, number, number] {
  const eye: [number, number, number] = [
    avatarHead[0] - EYE_AHEAD_OF_HEAD_M,
    avatarHead[1],
    avatarHead[2] + EYE_ABOVE_HEAD_M,
  ];
  if (camera !== 'projector') eye[0] += EYE_AHEAD_OF_HEAD_M + USER_VIEW_BEHIND_HEAD_M;
  return eye;
}

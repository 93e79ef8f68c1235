// Where Sim α's VH looks now (figure-gaze.ts's rule on its bodies): the page draws it live, and the replay
// and the study's clips record it, so a replayed VH looks where it looked.
import { hand, SIDES } from '../body/roles';
import type { Vec3 } from '../math/vec';
import { gazeTarget } from './figure-gaze';
import type { SimAlpha } from '../game/sim-alpha';

export function vhGaze(alpha: SimAlpha): Vec3 {
  const hands = SIDES.map((s) => ({ pos: alpha.bodyPos('avatar', hand(s)), vel: alpha.bodyVel('avatar', hand(s)) }));
  return gazeTarget(alpha.bodyPos('vh', 'head'), hands, alpha.bodyPos('avatar', 'head'));
}

// The fall watch: a VH on its own feet can fall (a balance its motors cannot keep). Lying FALLEN_RESET_S, it is
// stood up, as a person would get up.
import { FALL_SHARE } from '../world/push-trial';

/** How long the VH lies fallen (waist below FALL_SHARE of its standing height) before both humans are reset, s. */
export const FALLEN_RESET_S = 1;

export class FallWatch {
  /** Since when the waist has been below FALL_SHARE of its standing height, s. */
  private fallenSinceS: number | undefined;

  /** standingWaistZ: the VH's waist height standing in guard, m. */
  constructor(private readonly standingWaistZ: number) {}

  /** The waist's height at time t; true when the VH has lain fallen FALLEN_RESET_S and must be stood up. */
  update(tS: number, waistZ: number): boolean {
    if (waistZ >= FALL_SHARE * this.standingWaistZ) {
      this.fallenSinceS = undefined;
      return false;
    }
    this.fallenSinceS ??= tS;
    return tS - this.fallenSinceS >= FALLEN_RESET_S;
  }

  reset(): void {
    this.fallenSinceS = undefined;
  }
}

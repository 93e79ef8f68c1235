// SPIDAR-H as an input source: the avatar's hands follow the calibrated grips (src/input/source.ts).
import type { Side } from '../../body/roles';
import type { Vec3 } from '../../math/vec';
import type { HandTarget, InputSource } from '../../input/source';
import type { SpidarDriver } from './driver';

export class SpidarSource implements InputSource {
  readonly name = 'SPIDAR-H';

  constructor(
    private readonly driver: () => SpidarDriver | undefined,
    /** The avatar's guard hands, world: where a grip at its calibrated home puts the hand. */
    private readonly guardHands: () => Record<Side, Vec3>,
  ) {}

  handTarget(hand: Side, _t: number): HandTarget | undefined {
    return this.driver()?.handTarget(hand, this.guardHands()[hand]);
  }
}

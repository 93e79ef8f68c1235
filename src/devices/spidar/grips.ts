// The grips from STATE: encoder counts → wire lengths → the core's position solve (device frame), each grip's
// velocity from consecutive readings, the latency probes' stamps, and the world hand targets through the calibration.
import type { Side } from '../../body/roles';
import type { HandTarget } from '../../input/source';
import { RateMeter } from '../../math/rate-meter';
import { norm, scale, sub, type Vec3 } from '../../math/vec';
import { gripToWorld, lengthsFromCounts, velocityToWorld, type Calibration } from './calibration';
import type { MessageFields } from './codec';
import type { SpidarCore } from './core';
import { HAND_INDEX, HANDS, positionStatusName, WIRES_PER_HAND, type PositionStatus } from './protocol';

/** Grip positions closer than this are the same reading (an encoder count is 31 µm), m. */
const SAME_POSITION_M = 1e-6;
/** Consecutive STATE more than this far apart give no velocity (the device paused or frames were lost), µs. */
const VELOCITY_MAX_GAP_US = 50_000;
const ZERO: Vec3 = [0, 0, 0];

export interface HandSample {
  status: PositionStatus | 'unknown';
  /** Last readable grip centre, device frame, m. */
  posDevice?: Vec3;
  velDevice: Vec3;
  timeUs?: number;
  /** performance.now() when a STATE first brought this position, and when Sim α first used it (latency probes). */
  receivedWallMs?: number;
  firstUseWallMs?: number;
}

/** A grip's velocity, device frame, m/s, from its previous reading dtUs before; zero without one or across a gap. */
export function gripVelocity(prev: Vec3 | undefined, pos: Vec3, dtUs: number): Vec3 {
  return prev && dtUs > 0 && dtUs <= VELOCITY_MAX_GAP_US ? scale(sub(pos, prev), 1e6 / dtUs) : ZERO;
}

export class GripTracker {
  /** By hand index (protocol.ts HAND_INDEX). */
  readonly hands: HandSample[] = [0, 1].map(() => ({ status: 'unknown', velDevice: ZERO }));
  private readonly rate = new RateMeter();

  constructor(private readonly core: SpidarCore) {}

  /** Some grip has been read. */
  get seen(): boolean {
    return this.hands.some((h) => h.posDevice);
  }

  /** STATE read per second. */
  stateRateHz(): number {
    return this.rate.rate();
  }

  /** One STATE at host time nowMs; returns each hand's grip position if it was readable. */
  update(s: MessageFields['STATE'], cal: Calibration, nowMs: number): (Vec3 | undefined)[] {
    const wall = performance.now();
    this.rate.add(nowMs, 1);
    const readings: (Vec3 | undefined)[] = [];
    for (let hand = 0; hand < HANDS; hand++) {
      const g = {
        anchors: cal.geometry.anchors[hand],
        home: cal.geometry.home[hand],
        metresPerCount: cal.geometry.metresPerCount,
      };
      const counts = s.enc.slice(hand * WIRES_PER_HAND, (hand + 1) * WIRES_PER_HAND);
      const r = this.core.solvePosition(g.anchors, lengthsFromCounts(g, counts), cal.geometry.gripRadiusM);
      const h = this.hands[hand];
      h.status = positionStatusName(r.status);
      if (r.status !== 0) continue;
      const dtUs = h.timeUs === undefined ? 0 : (s.time_us - h.timeUs) >>> 0;
      h.velDevice = gripVelocity(h.posDevice, r.pos, dtUs);
      // The latency probes time a change of position: repeats of the same position keep their stamps.
      if (!h.posDevice || norm(sub(r.pos, h.posDevice)) > SAME_POSITION_M) {
        h.receivedWallMs = wall;
        h.firstUseWallMs = undefined;
      }
      h.posDevice = r.pos;
      h.timeUs = s.time_us;
      readings[hand] = r.pos;
    }
    return readings;
  }

  /** The world hand target of a side from its latest readable grip position; undefined before the first. */
  target(side: Side, cal: Calibration | undefined, guardWorld: Vec3): HandTarget | undefined {
    const h = this.hands[HAND_INDEX[side]];
    if (!cal || !h.posDevice) return undefined;
    return { pos: gripToWorld(cal, HAND_INDEX[side], h.posDevice, guardWorld), vel: velocityToWorld(cal, h.velDevice) };
  }

  /** Sim α used this side's position (the grip-to-hand latency probe: only its first use counts). */
  used(side: Side): void {
    this.hands[HAND_INDEX[side]].firstUseWallMs ??= performance.now();
  }
}

// What the HUD and rvh.spidar show of one driver: the link, the session's counters and latencies, the grips and
// the haptic forces, assembled from the driver's parts.
import type { Side } from '../../body/roles';
import type { Vec3 } from '../../math/vec';
import type { CodecCounters } from './core';
import type { HandSample } from './grips';
import type { HapticForce } from './haptic-force';
import { FLAG } from './protocol';
import type { SerialLink } from './serial-link';
import type { SessionState, SpidarSession } from './session';

export type LinkState = 'connecting' | SessionState | 'lost' | 'closed';

export interface HandStatus {
  /** Position status of the last STATE (§4.3). */
  status: string;
  /** Last readable grip centre, device frame, m. */
  posDevice?: Vec3;
  /** Latency probes: performance.now() when a STATE first brought this position, and when Sim α first used it. */
  receivedWallMs?: number;
  firstUseWallMs?: number;
  /** The haptic force asked for, world frame (FORCE carries it in the device frame), N. */
  forceWorldN: Vec3;
  /** Limited to the max-force setting on the page. */
  clampedHost: boolean;
  /** The device reports it cannot render the force as asked (STATE CLAMPED flag). */
  clampedDevice: boolean;
}

export interface DriverStatus {
  link: LinkState;
  live: boolean;
  failure?: string;
  deviceId?: number;
  protocolVersion?: number;
  armed: boolean;
  stateRateHz: number;
  forceRateHz: number;
  rttMs?: number;
  forceAcceptMs?: number;
  codec: CodecCounters;
  /** Framing errors seen by the page (bad COBS, CRC, too short, oversize) plus unusable frames. */
  frameErrors: number;
  /** rx_errors the device reports in STATE. */
  deviceRxErrors: number;
  naks: number;
  faults: number;
  watchdogTrips: number;
  serialReadErrors: number;
  forcesDropped: number;
  forcesRefused: number;
  hands: Record<Side, HandStatus>;
  tensionsN?: number[];
  calibratedAt: string | null;
  /** performance.now() of the first Sim α step with a haptic force after one without (latency probe). */
  contactOnsetWallMs?: number;
}

/** The driver's parts the status reads. */
export interface StatusParts {
  link: LinkState;
  live: boolean;
  session: SpidarSession | undefined;
  serial: Pick<SerialLink, 'readErrors' | 'dropped'> | undefined;
  /** By hand index. */
  hands: readonly HandSample[];
  haptic: Record<Side, HapticForce>;
  stateRateHz: number;
  forceRateHz: number;
  calibratedAt: string | null;
  contactOnsetWallMs: number | undefined;
}

const SIDE_OF_HAND: Side[] = ['right', 'left'];

export function driverStatus(p: StatusParts): DriverStatus {
  const s = p.session;
  const c = s?.counters();
  const codec = c?.codec ?? { frames: 0, badCobs: 0, badCrc: 0, tooShort: 0, oversize: 0 };
  const st = s?.lastState;
  const hands = Object.fromEntries(
    SIDE_OF_HAND.map((side, i) => {
      const h = p.hands[i];
      const clampedDevice = st ? (st.flags & (i === 0 ? FLAG.CLAMPED_H0 : FLAG.CLAMPED_H1)) !== 0 : false;
      return [
        side,
        {
          status: h.status,
          posDevice: h.posDevice,
          receivedWallMs: h.receivedWallMs,
          firstUseWallMs: h.firstUseWallMs,
          forceWorldN: p.haptic[side].forceN,
          clampedHost: p.haptic[side].clamped,
          clampedDevice,
        },
      ];
    }),
  ) as DriverStatus['hands'];
  return {
    link: p.link,
    live: p.live,
    failure: s?.failure?.en,
    deviceId: s?.info?.device_id,
    protocolVersion: s?.info?.version,
    armed: st ? (st.flags & FLAG.ARMED) !== 0 : false,
    stateRateHz: p.stateRateHz,
    forceRateHz: p.forceRateHz,
    rttMs: s?.rttMs,
    forceAcceptMs: s?.forceAcceptMs,
    codec,
    frameErrors: codec.badCobs + codec.badCrc + codec.tooShort + codec.oversize + (c?.malformed ?? 0),
    deviceRxErrors: st?.rx_errors ?? 0,
    naks: c?.naks ?? 0,
    faults: c?.faults ?? 0,
    watchdogTrips: c?.watchdogTrips ?? 0,
    serialReadErrors: p.serial?.readErrors ?? 0,
    forcesDropped: p.serial?.dropped ?? 0,
    forcesRefused: c?.forcesRefused ?? 0,
    hands,
    tensionsN: st?.tension,
    calibratedAt: p.calibratedAt,
    contactOnsetWallMs: p.contactOnsetWallMs,
  };
}

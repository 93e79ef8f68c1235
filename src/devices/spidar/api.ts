// rvh.spidar (docs/automation.md): the SPIDAR-H link for the e2e tests, evaluation tools and the console,
// and, with device=emulated, the emulated device's test hooks.
import type { Calibration } from './calibration';
import type { SpidarEmulator } from './emulator/emulator';
import type { HostStatus, SpidarHostApi } from './host';

/** The emulator's test hooks (hands are 'left' / 'right', positions in the device frame, m). */
export type SpidarEmulatorApi = Pick<
  SpidarEmulator,
  | 'moveGrip'
  | 'grip'
  | 'home'
  | 'unplug'
  | 'replug'
  | 'setPortBusy'
  | 'openCount'
  | 'injectGarbage'
  | 'setFirmwareVersion'
  | 'received'
  | 'forces'
  | 'tensions'
  | 'achievedForces'
  | 'flags'
  | 'advance'
  | 'deviceTimeMs'
>;

export interface SpidarApi {
  /** Link state, rates, round trip, error counters, per-hand grip status, forces and clamping. */
  status(): HostStatus;
  /** Web Serial's chooser (needs a user gesture in a real browser; the button provides one). */
  connect(): Promise<void>;
  disconnect(): Promise<void>;
  /** The guided calibration: resolves when the held grips were captured as home and saved. */
  calibrate(): Promise<Calibration>;
  calibration(): Calibration | undefined;
  importCalibration(json: unknown): Calibration | Promise<Calibration>;
  /** Present with device=emulated. */
  emulator: SpidarEmulatorApi | undefined;
}

export function spidarApi(host: SpidarHostApi, emulator: SpidarEmulatorApi | undefined): SpidarApi {
  return {
    status: () => host.status(),
    connect: () => host.requestConnect(),
    disconnect: () => host.disconnect(),
    calibrate: () => host.calibrate(),
    calibration: () => host.calibration(),
    importCalibration: (json) => host.importCalibration(json),
    emulator,
  };
}

// The messages between the page and the haptic worker (src/workers/spidar-host.worker.ts), and between the page and
// the emulated device's worker (src/workers/spidar-device.worker.ts). The two workers talk over a MessagePort of
// their own that carries the serial bytes, as a cable would.
import type { Side } from '../../body/roles';
import type { HandTarget } from '../../input/source';
import type { Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import type { Calibration } from './calibration';
import type { DeviceFlags, ReceivedFrame } from './emulator/device';
import type { ContactForce } from './haptic-force';
import type { HostStatus, SpidarHostSettings } from './host';
import type { SerialPortInfo } from './web-serial';

/** The haptic worker's beat: FORCE, polls and retries, ms. */
export const HAPTIC_PERIOD_MS = 2;
/** The haptic worker posts its status (the avatar's hand targets among it) at most this often, ms. */
export const STATUS_PERIOD_MS = 8;
/** The device worker posts its record (frames received, grips, flags) this often, ms. */
export const MIRROR_PERIOD_MS = 20;

/** An error as it crosses to the other side (a DOMException's name and message). */
export type ErrorInfo = { name: string; message: string };

/** What the page's Connect gave the worker: the port the user chose (matched by its USB ids), or why none. */
export type Grant = { info: SerialPortInfo } | { error: ErrorInfo };

export type HostCall =
  | { op: 'connect'; grant?: Grant }
  | { op: 'disconnect' }
  | { op: 'calibrate' }
  | { op: 'importCalibration'; json: unknown }
  | { op: 'unplug' }
  | { op: 'replug' }
  | { op: 'setPortBusy'; busy: boolean };

export type PageToHost =
  | {
      type: 'init';
      module: WebAssembly.Module;
      settings: SpidarHostSettings;
      guard: Record<Side, Vec3>;
      /** The page's localStorage entries the calibration store uses (a worker has no localStorage). */
      stored: Record<string, string>;
      visible: boolean;
      /** With device=emulated: the cable to the device worker and the USB ids its port reports. */
      emulated?: { cable: MessagePort; info: SerialPortInfo; seed: number };
    }
  /** The latest haptic input, posted after the page's Sim α steps. */
  | { type: 'force'; contacts: ContactForce[]; guard: Record<Side, Vec3> }
  | { type: 'settings'; settings: SpidarHostSettings }
  | { type: 'visible'; visible: boolean }
  /** The answer to the worker's `store` request `id`: kept in localStorage, or the error it threw (quota). */
  | { type: 'stored'; id: number; error?: ErrorInfo }
  | { type: 'call'; id: number; call: HostCall };

export interface HostMirror {
  status: HostStatus;
  engaged: boolean;
  live: boolean;
  active: boolean;
  calibration: Calibration | undefined;
  targets: Partial<Record<Side, HandTarget>>;
  /** With device=emulated: how often the port was opened. */
  openCount: number;
}

export type HostToPage =
  | { type: 'mirror'; mirror: HostMirror }
  | { type: 'notify'; text: Label; level: 'info' | 'error' }
  | { type: 'live'; live: boolean; message: Label }
  /** Keep this entry in localStorage (the worker's calibration store writes it) and answer with `stored`. */
  | { type: 'store'; id: number; key: string; value: string }
  | { type: 'reply'; id: number; ok: true; value?: unknown }
  | { type: 'reply'; id: number; ok: false; error: Label; calibration: boolean };

export type PageToDevice =
  | {
      type: 'init';
      module: WebAssembly.Module;
      seed: number;
      deviceId: number;
      cable: MessagePort;
      pageOriginMs: number;
    }
  | { type: 'moveGrip'; hand: number; p: Vec3 }
  /** Where the mouse wants the grips (device frame), for the demo without a device. */
  | { type: 'follow'; grips: (Vec3 | undefined)[] }
  | { type: 'garbage'; bytes: number; direction: 'to-host' | 'to-device' }
  | { type: 'firmware'; version: number }
  | { type: 'advance'; id: number; ms: number };

export interface DeviceMirror {
  deviceTimeMs: number;
  grips: Vec3[];
  flags: DeviceFlags | undefined;
  tensions: number[];
  achieved: Vec3[];
  /** Frames received since the last mirror. */
  frames: ReceivedFrame[];
}

export type DeviceToPage =
  { type: 'ready'; home: Vec3[] } | { type: 'mirror'; mirror: DeviceMirror } | { type: 'advanced'; id: number };

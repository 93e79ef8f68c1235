// The emulated SPIDAR-H as a whole (device=emulated): a fake navigator.serial, its port, and the simulated
// device behind it, with the device clock either following real time (demos) or advanced explicitly in
// lockstep with Sim α (the manual clock, so tests do not depend on wall-clock speed).
import type { Side } from '../../../body/roles';
import type { Vec3 } from '../../../math/vec';
import { seededRandom } from '../../../math/random';
import { HAND_INDEX } from '../protocol';
import { DEVICE_TICK_US, EmulatedSpidar, type DeviceFlags, type ReceivedFrame } from './device';
import { EmulatedSerialPort } from './port';
import { RealTimeTicks } from './real-time';
import { EmulatedSerial } from './serial';

export type EmulatorClock = 'manual' | 'realtime';

export interface EmulatorOptions {
  clock: EmulatorClock;
  seed: number;
  /** What INFO reports as device_id. */
  deviceId?: number;
  /** USB ids the port reports (the "Connect" chooser filters on them). */
  usbVendorId?: number;
  usbProductId?: number;
}

/** "SPD1" as a little-endian u32. */
export const EMULATED_DEVICE_ID = 0x31445053;
/** STMicroelectronics' virtual COM port ids, as a Cortex-M4F board running the core would enumerate. */
export const EMULATED_USB = { usbVendorId: 0x0483, usbProductId: 0x5740 } as const;

/** Let every pending promise continuation (stream reads, writes, the driver's handlers) run. */
function settle(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(0);
  });
}

export interface ForceFrame {
  deviceUs: number;
  wallMs: number;
  seq: number;
  right: Vec3;
  left: Vec3;
}

/** The FORCE frames of a device's received log. */
export function forceFrames(received: readonly ReceivedFrame[]): ForceFrame[] {
  return received
    .filter((f) => f.name === 'FORCE')
    .map((f) => {
      const force = (f.fields as { force: number[][] }).force;
      return { deviceUs: f.deviceUs, wallMs: f.wallMs, seq: f.seq, right: force[0] as Vec3, left: force[1] as Vec3 };
    });
}

export class SpidarEmulator {
  readonly serial: EmulatedSerial;
  private pendingMs = 0;
  private readonly ticks = new RealTimeTicks();
  private timer: ReturnType<typeof setInterval> | undefined;

  private constructor(
    readonly device: EmulatedSpidar,
    readonly port: EmulatedSerialPort,
    readonly clock: EmulatorClock,
  ) {
    this.serial = new EmulatedSerial(port);
    if (clock === 'realtime') this.timer = setInterval(() => this.catchUp(), 1);
  }

  static async create(module: WebAssembly.Module, o: EmulatorOptions): Promise<SpidarEmulator> {
    const device = await EmulatedSpidar.create(module, o.deviceId ?? EMULATED_DEVICE_ID, o.seed);
    const port = new EmulatedSerialPort(
      device,
      {
        usbVendorId: o.usbVendorId ?? EMULATED_USB.usbVendorId,
        usbProductId: o.usbProductId ?? EMULATED_USB.usbProductId,
      },
      seededRandom(o.seed ^ 0x5eed),
    );
    return new SpidarEmulator(device, port, o.clock);
  }

  /** Make this the page's navigator.serial (before anything asks for a port). */
  installAsNavigatorSerial(nav: Navigator): void {
    Object.defineProperty(nav, 'serial', { value: this.serial, configurable: true });
  }

  private catchUp(): void {
    for (let i = this.ticks.due(performance.now()); i > 0; i--) this.device.tick();
  }

  /**
   * Advance the device clock by ms (whole ticks; fractions carry over), letting the page's reads and writes
   * settle before and after: the manual clock's lockstep.
   */
  async advance(ms: number): Promise<void> {
    await settle();
    this.tickFor(ms);
    await settle();
  }

  /** A host has the port open: bytes can flow, so the lockstep must let them settle. */
  get portOpen(): boolean {
    return this.port.isOpen;
  }

  /** Advance the device clock by ms at once: for when no host uses the port, so no byte can pass to settle. */
  tickFor(ms: number): void {
    this.pendingMs += ms;
    while (this.pendingMs >= DEVICE_TICK_US / 1000) {
      this.pendingMs -= DEVICE_TICK_US / 1000;
      this.device.tick();
    }
  }

  get deviceTimeMs(): number {
    return this.device.nowUs / 1000;
  }

  /** For demos: the grips follow where these say (device frame) until a script moves them. */
  followHands(target: (side: Side) => Vec3 | undefined): void {
    this.device.follow = (hand) => target(hand === HAND_INDEX.right ? 'right' : 'left');
  }

  moveGrip(side: Side, p: Vec3): void {
    this.device.moveGrip(HAND_INDEX[side], p);
  }

  grip(side: Side): Vec3 {
    return [...this.device.grips[HAND_INDEX[side]]];
  }

  /** The grip centre where the encoders read zero, device frame. */
  home(side: Side): Vec3 {
    const h = this.device.info.home[HAND_INDEX[side]];
    return [h[0], h[1], h[2]];
  }

  unplug(): void {
    this.port.unplug();
  }

  replug(): void {
    this.port.replug();
  }

  /** Another program holds the port (true): the page's open fails until it lets go (false). */
  setPortBusy(busy: boolean): void {
    this.port.busy = busy;
  }

  /** How often the page tried to open the port. */
  get openCount(): number {
    return this.port.opens;
  }

  injectGarbage(bytes: number, direction: 'to-host' | 'to-device' = 'to-host'): void {
    this.device.injectGarbage(bytes, direction);
  }

  setFirmwareVersion(version: number): void {
    this.device.firmwareVersion = version;
  }

  received(): ReceivedFrame[] {
    return this.device.received.map((f) => ({ ...f }));
  }

  forces(): ForceFrame[] {
    return forceFrames(this.device.received);
  }

  tensions(): number[] {
    return this.device.tensions();
  }

  achievedForces(): Record<Side, Vec3> {
    const f = this.device.achievedForces();
    return { right: f[HAND_INDEX.right], left: f[HAND_INDEX.left] };
  }

  flags(): DeviceFlags | undefined {
    return this.device.flags && { ...this.device.flags };
  }

  dispose(): void {
    if (this.timer) clearInterval(this.timer);
  }
}

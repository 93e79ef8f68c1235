// The page's SPIDAR-H host: finds the port (the Connect button's requestPort, or a port granted before:
// getPorts at start and on every `connect` event), runs one driver at a time, tells the page when the
// avatar's hands can follow the grips, and passes Sim α's steps and the page's visibility to the driver.
import type { Side } from '../../body/roles';
import type { Vec3 } from '../../math/vec';
import { calibrationJson, CalibrationStore, parseCalibration, worldToGrip, type Calibration } from './calibration';
import { SpidarCore } from './core';
import { SpidarDriver, type DriverSettings, type DriverStatus } from './driver';
import type { ContactForce } from './haptic-force';
import { HAND_INDEX } from './protocol';
import { SpidarSource } from './source';
import { parseUsbFilters, portMatches, type SerialLike, type SerialPortLike } from './web-serial';

export interface SpidarHostSettings extends DriverSettings {
  /** USB filters as text ("0483:5740, 2e8a"); empty = any port. */
  usbFilters: string;
}

export interface SpidarHostOptions {
  /** navigator.serial (the browser's or the emulator's); undefined without Web Serial. */
  serial: SerialLike | undefined;
  /** The compiled core, fetched on first use. */
  module: () => Promise<WebAssembly.Module>;
  /** Host time, ms: performance.now(), or simulated time under the manual clock. */
  clock: () => number;
  settings: () => SpidarHostSettings;
  storage: Storage | undefined;
  guardHands: () => Record<Side, Vec3>;
  notify(text: string, level: 'info' | 'error'): void;
  /** The avatar's hands can (true) or can no longer (false) follow the grips. */
  live(live: boolean, why: string): void;
  /** Anything the Connect/Calibrate buttons or the HUD show changed. */
  changed(): void;
}

export type HostStatus = {
  available: boolean;
  link: DriverStatus['link'] | 'disconnected';
  /** The avatar's hand targets from the grips, world, m. */
  targets?: Partial<Record<Side, Vec3>>;
} & Partial<Omit<DriverStatus, 'link'>>;

export class SpidarHost {
  readonly source: SpidarSource;
  private driver: SpidarDriver | undefined;
  private core: Promise<SpidarCore> | undefined;
  private readonly store: CalibrationStore;
  /** The user pressed Disconnect: no automatic reconnection until they press Connect again. */
  private userDisconnected = false;
  /** The page is visible (forces may be on); a driver made while it is hidden starts disarmed. */
  private visible = true;

  constructor(private readonly o: SpidarHostOptions) {
    this.store = new CalibrationStore(o.storage);
    this.source = new SpidarSource(() => this.driver, o.guardHands);
  }

  get available(): boolean {
    return this.o.serial !== undefined;
  }

  /** A driver is connecting or connected (Sim α then steps one at a time so every step reaches it). */
  get engaged(): boolean {
    const l = this.driver?.link;
    return l !== undefined && l !== 'lost' && l !== 'closed' && l !== 'failed';
  }

  /** The avatar's hands follow the grips now. */
  get live(): boolean {
    return this.driver?.live ?? false;
  }

  /** Reconnect to a port granted before, now and whenever one is plugged in. */
  start(): void {
    const serial = this.o.serial;
    if (!serial) return;
    void this.loadCore().catch(() => undefined);
    serial.addEventListener('connect', () => void this.autoConnect());
    serial.addEventListener('disconnect', () => {
      if (this.driver && this.driver.port.connected === false) this.driver.portDisconnected();
    });
    void this.autoConnect();
  }

  private filters() {
    try {
      return parseUsbFilters(this.o.settings().usbFilters);
    } catch (e) {
      this.o.notify(`SPIDAR-H USB filters: ${(e as Error).message}; connecting to any port`, 'error');
      return [];
    }
  }

  private async autoConnect(): Promise<void> {
    if (this.engaged || this.userDisconnected || !this.o.serial) return;
    const filters = this.filters();
    const ports = await this.o.serial.getPorts();
    const port = ports.find((p) => p.connected !== false && portMatches(p.getInfo(), filters));
    if (port && !this.engaged) await this.connect(port);
  }

  /** The Connect button (a user gesture: Web Serial shows its chooser). */
  async requestConnect(): Promise<void> {
    const serial = this.o.serial;
    if (!serial)
      return this.o.notify(
        'This browser has no Web Serial (use Chrome or Edge, over https or localhost); the mouse stays in charge.',
        'error',
      );
    this.userDisconnected = false;
    let port: SerialPortLike;
    try {
      port = await serial.requestPort({ filters: this.filters() });
    } catch (e) {
      const name = (e as DOMException).name;
      if (name === 'NotFoundError')
        return this.o.notify('No SPIDAR-H was chosen (check the USB filters in Settings).', 'info');
      return this.o.notify(`The serial port could not be requested: ${(e as Error).message}`, 'error');
    }
    if (this.engaged) await this.driver?.close();
    await this.connect(port);
  }

  /** The driver's codec instance; fetched once (at start, so a click connects without waiting for it). */
  private loadCore(): Promise<SpidarCore> {
    this.core ??= this.o.module().then((m) => SpidarCore.instantiate(m));
    return this.core;
  }

  private async connect(port: SerialPortLike): Promise<void> {
    let core: SpidarCore;
    try {
      core = await this.loadCore();
    } catch (e) {
      this.core = undefined;
      return this.o.notify(`The SPIDAR-H driver could not load its WebAssembly core: ${(e as Error).message}`, 'error');
    }
    const driver = new SpidarDriver(core, port, this.o.settings(), this.store, this.o.clock, {
      live: (live, why) => {
        if (this.driver === driver) this.o.live(live, why);
      },
      message: (text, level) => this.o.notify(text, level),
      changed: () => this.o.changed(),
    });
    this.driver = driver;
    driver.setVisible(this.visible);
    try {
      await driver.connect();
    } catch (e) {
      driver.link = 'failed';
      this.o.notify((e as Error).message, 'error');
      this.o.changed();
    }
  }

  async disconnect(): Promise<void> {
    this.userDisconnected = true;
    await this.driver?.close();
  }

  afterStep(dtMs: number, contacts: readonly ContactForce[]): void {
    this.driver?.afterStep(dtMs, contacts);
  }

  setVisible(visible: boolean): void {
    this.visible = visible;
    this.driver?.setVisible(visible);
  }

  settingsChanged(): void {
    this.driver?.updateSettings(this.o.settings());
  }

  /** The guided calibration; says on the page how it went. */
  async calibrate(): Promise<Calibration> {
    if (!this.driver) throw new Error('connect the SPIDAR-H first');
    try {
      const cal = await this.driver.calibrate();
      this.o.notify('SPIDAR-H calibrated: the grips’ home is now the avatar’s guard. Saved in this browser.', 'info');
      return cal;
    } catch (e) {
      this.o.notify(`Calibration failed: ${(e as Error).message}`, 'error');
      throw e;
    }
  }

  calibration(): Calibration | undefined {
    return this.driver?.calibration;
  }

  exportCalibration(): string | undefined {
    const cal = this.driver?.calibration;
    return cal && calibrationJson(cal);
  }

  /** Adopt a calibration file; it must belong to the connected device. */
  importCalibration(json: unknown): Calibration {
    const cal = parseCalibration(json);
    const current = this.driver?.calibration;
    if (!current || !this.driver) throw new Error('connect the SPIDAR-H before importing its calibration');
    if (cal.deviceId !== current.deviceId)
      throw new Error(`this calibration is for device ${cal.deviceId}, the connected SPIDAR-H is ${current.deviceId}`);
    this.driver.setCalibration(cal);
    return cal;
  }

  /** The grip position (device frame) that would put the avatar's hand at a world point, if calibrated. */
  worldToGrip(side: Side, pWorld: Vec3): Vec3 | undefined {
    const cal = this.driver?.calibration;
    return cal && worldToGrip(cal, HAND_INDEX[side], pWorld, this.o.guardHands()[side]);
  }

  status(): HostStatus {
    const d = this.driver;
    if (!d) return { available: this.available, link: 'disconnected' };
    const guard = this.o.guardHands();
    const targets = { right: d.target('right', guard.right)?.pos, left: d.target('left', guard.left)?.pos };
    return { available: this.available, ...d.status(), targets };
  }
}

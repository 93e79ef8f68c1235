// The page's SPIDAR-H host: finds the port (the Connect button's requestPort, or a port granted before:
// getPorts at start and on every `connect` event), runs one connection attempt at a time (a `connect` during one
// queues one more), retries a port that would not open with backoff while it stays plugged in, runs one driver at
// a time, tells the page when the avatar's hands can follow the grips, and passes Sim α's steps and the page's
// visibility to the driver. The attempts and the backoff are reconnect.ts; what it says, host-messages.ts.
import type { Side } from '../../body/roles';
import { fill } from '../../i18n/catalog';
import type { Vec3 } from '../../math/vec';
import type { InputSource } from '../../input/source';
import type { Label } from '../../schema/param';
import {
  calibrationJson,
  CalibrationError,
  CalibrationStore,
  parseCalibration,
  type CalibrationStorage,
  worldToGrip,
  type Calibration,
} from './calibration';
import { SpidarCore } from './core';
import { SpidarDriver, type DriverSettings, type DriverStatus } from './driver';
import type { ContactForce } from './haptic-force';
import { labelOf } from './labels';
import { HOST_TEXT, liveMessage } from './host-messages';
import { HAND_INDEX } from './protocol';
import { AttemptQueue, OpenRetry } from './reconnect';
import { OpenError } from './serial-link';
import { SpidarSource } from './source';
import { parseUsbFilters, portMatches, type SerialLike, type SerialPortLike } from './web-serial';

export { OPEN_RETRY_MS } from './reconnect';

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
  storage: CalibrationStorage | undefined;
  guardHands: () => Record<Side, Vec3>;
  notify(text: Label, level: 'info' | 'error'): void;
  /** The avatar's hands can (true) or can no longer (false) follow the grips; `message` says so. */
  live(live: boolean, message: Label): void;
  /** Anything the Connect/Calibrate buttons or the HUD show changed. */
  changed(): void;
}

export type HostStatus = {
  available: boolean;
  /** `retrying`: the port would not open; it is tried again (OPEN_RETRY_MS) while it stays plugged in. */
  link: DriverStatus['link'] | 'disconnected' | 'retrying';
  /** The avatar's hand targets from the grips, world, m. */
  targets?: Partial<Record<Side, Vec3>>;
} & Partial<Omit<DriverStatus, 'link'>>;

/** What the page uses of a SPIDAR-H host: this one (in the page, the manual clock) or the haptic worker's proxy. */
export interface SpidarHostApi {
  readonly source: InputSource;
  readonly available: boolean;
  readonly engaged: boolean;
  readonly live: boolean;
  readonly active: boolean;
  start(): void;
  requestConnect(): Promise<void>;
  disconnect(): Promise<void>;
  afterStep(dtMs: number, contacts: readonly ContactForce[]): void;
  setVisible(visible: boolean): void;
  settingsChanged(): void;
  calibrate(): Promise<Calibration>;
  calibration(): Calibration | undefined;
  exportCalibration(): string | undefined;
  /** Throws (in the page) or rejects (the worker's proxy) with a CalibrationError, changing nothing. */
  importCalibration(json: unknown): Calibration | Promise<Calibration>;
  worldToGrip(side: Side, pWorld: Vec3): Vec3 | undefined;
  status(): HostStatus;
}

export class SpidarHost implements SpidarHostApi {
  readonly source: SpidarSource;
  private driver: SpidarDriver | undefined;
  private core: Promise<SpidarCore> | undefined;
  private readonly store: CalibrationStore;
  /** The user pressed Disconnect: no automatic reconnection until they press Connect again. */
  private userDisconnected = false;
  /** The page is visible (forces may be on); a driver made while it is hidden starts disarmed. */
  private visible = true;
  private readonly attempts = new AttemptQueue();
  private readonly retry: OpenRetry;

  constructor(private readonly o: SpidarHostOptions) {
    this.store = new CalibrationStore(o.storage);
    this.source = new SpidarSource(() => this.driver, o.guardHands);
    this.retry = new OpenRetry(o.clock, { due: (port) => this.retryPort(port), changed: () => o.changed() });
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

  /** Engaged, or waiting to try a port again: the button then stops it (Disconnect). */
  get active(): boolean {
    return this.engaged || this.retry.waiting !== undefined;
  }

  /** Active, or a connection attempt is on its way: work in flight that a manual-clock lockstep must let settle. */
  get busy(): boolean {
    return this.active || this.attempts.running;
  }

  /** Reconnect to a port granted before, now and whenever one is plugged in. */
  start(): void {
    const serial = this.o.serial;
    if (!serial) return;
    void this.loadCore().catch(() => undefined);
    serial.addEventListener('connect', () => void this.autoConnect());
    serial.addEventListener('disconnect', () => this.portsChanged());
    void this.autoConnect();
  }

  /** A port went away: the driver on it is lost at once, and a port being retried is given up. */
  private portsChanged(): void {
    if (this.driver && this.driver.port.connected === false) this.driver.portDisconnected();
    if (this.retry.waiting?.port.connected === false) this.retry.stop();
  }

  private filters() {
    try {
      return parseUsbFilters(this.o.settings().usbFilters);
    } catch (e) {
      this.o.notify(fill(HOST_TEXT.filters, { why: labelOf(e) }), 'error');
      return [];
    }
  }

  /** At start and on every `connect` event; during an attempt it queues one more (several events, one attempt). */
  private autoConnect(): Promise<void> {
    return this.attempts.runOrQueue(() => this.findAndConnect());
  }

  /** A granted port that is plugged in and passes the filters, if none is connected. */
  private async findAndConnect(): Promise<void> {
    if (this.engaged || this.userDisconnected || !this.o.serial) return;
    const filters = this.filters();
    const ports = await this.o.serial.getPorts();
    const port = ports.find((p) => p.connected !== false && portMatches(p.getInfo(), filters));
    if (port && !this.engaged && !this.userDisconnected) await this.connect(port);
  }

  /** The Connect button (a user gesture: Web Serial shows its chooser). */
  async requestConnect(): Promise<void> {
    const serial = this.o.serial;
    if (!serial) return this.o.notify(HOST_TEXT.noWebSerial, 'error');
    this.userDisconnected = false;
    let port: SerialPortLike;
    try {
      port = await serial.requestPort({ filters: this.filters() });
    } catch (e) {
      if ((e as DOMException).name === 'NotFoundError') return this.o.notify(HOST_TEXT.noneChosen, 'info');
      return this.o.notify(fill(HOST_TEXT.requestFailed, { why: labelOf(e) }), 'error');
    }
    this.retry.reset();
    await this.attempts.run(() => this.connect(port));
  }

  /** The driver's codec instance; fetched once (at start, so a click connects without waiting for it). */
  private loadCore(): Promise<SpidarCore> {
    this.core ??= this.o.module().then((m) => SpidarCore.instantiate(m));
    return this.core;
  }

  /** One attempt (always run by this.attempts): release the previous driver's port, then open this one. */
  private async connect(port: SerialPortLike): Promise<void> {
    this.retry.stop();
    let core: SpidarCore;
    try {
      core = await this.loadCore();
    } catch (e) {
      this.core = undefined;
      return this.o.notify(fill(HOST_TEXT.coreFailed, { why: labelOf(e) }), 'error');
    }
    await this.driver?.close();
    const driver = new SpidarDriver(core, port, this.o.settings(), this.store, this.o.clock, {
      live: (live, why) => {
        if (this.driver === driver) this.o.live(live, liveMessage(live, why));
      },
      message: (text, level) => this.o.notify(text, level),
      changed: () => this.o.changed(),
    });
    this.driver = driver;
    driver.setVisible(this.visible);
    try {
      await driver.connect();
      this.retry.reset();
    } catch (e) {
      if (this.driver === driver) this.driver = undefined;
      this.openFailed(port, e);
    }
    // Disconnect pressed while the port was opening.
    if (this.userDisconnected) await driver.close();
    this.o.changed();
  }

  /** A port that would not open: try it again later while it is plugged in, saying so once for the whole run. */
  private openFailed(port: SerialPortLike, e: unknown): void {
    if (port.connected === false || this.userDisconnected) return;
    const why = labelOf(e);
    if (e instanceof OpenError && !e.retryable) return this.o.notify(why, 'error');
    if (this.retry.failures === 0) this.o.notify(fill(HOST_TEXT.retrying, { why }), 'error');
    this.retry.schedule(port, why);
  }

  /** A retry is due: the port again, if it is still granted and plugged in and nothing else is connected. */
  private retryPort(port: SerialPortLike): void {
    void this.attempts.run(async () => {
      if (this.engaged || this.userDisconnected || !this.o.serial) return;
      const present = port.connected !== false && (await this.o.serial.getPorts()).includes(port);
      if (present && !this.engaged && !this.userDisconnected) await this.connect(port);
      else this.o.changed();
    });
  }

  /** The Disconnect button: DISARM and close; no automatic reconnection (nor retries) until Connect. */
  async disconnect(): Promise<void> {
    this.userDisconnected = true;
    this.retry.stop();
    await this.driver?.close();
  }

  afterStep(dtMs: number, contacts: readonly ContactForce[], forceScale = 1): void {
    this.retry.check();
    this.driver?.afterStep(dtMs, contacts, forceScale);
  }

  setVisible(visible: boolean): void {
    this.visible = visible;
    this.driver?.setVisible(visible);
  }

  settingsChanged(): void {
    this.driver?.updateSettings(this.o.settings());
  }

  /** The guided calibration (validated, saved, then applied, or nothing changes); says on the page how it went. */
  async calibrate(): Promise<Calibration> {
    try {
      if (!this.driver) throw new CalibrationError(HOST_TEXT.connectFirst);
      const cal = await this.driver.calibrate();
      this.o.notify(HOST_TEXT.calibrated, 'info');
      return cal;
    } catch (e) {
      this.o.notify(fill(HOST_TEXT.calibrationFailed, { why: labelOf(e) }), 'error');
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

  /**
   * Adopt a calibration file: validated (ranges, and it must belong to the connected device), saved, then
   * applied; a CalibrationError says why if any of it fails, and then nothing has changed. A promise when the
   * save is the page's (the haptic worker).
   */
  importCalibration(json: unknown): Calibration | Promise<Calibration> {
    const cal = parseCalibration(json);
    const current = this.driver?.calibration;
    if (!current || !this.driver) throw new CalibrationError(HOST_TEXT.connectBeforeImport);
    if (cal.deviceId !== current.deviceId)
      throw new CalibrationError(
        fill(HOST_TEXT.otherDevice, { calibrationId: cal.deviceId, connectedId: current.deviceId }),
      );
    const saved = this.driver.setCalibration(cal);
    return saved ? saved.then(() => cal) : cal;
  }

  /** The grip position (device frame) that would put the avatar's hand at a world point, if calibrated. */
  worldToGrip(side: Side, pWorld: Vec3): Vec3 | undefined {
    const cal = this.driver?.calibration;
    return cal && worldToGrip(cal, HAND_INDEX[side], pWorld, this.o.guardHands()[side]);
  }

  status(): HostStatus {
    const d = this.driver;
    const waiting = this.retry.waiting;
    if (waiting && !this.engaged) return { available: this.available, link: 'retrying', failure: waiting.why.en };
    if (!d) return { available: this.available, link: 'disconnected' };
    const guard = this.o.guardHands();
    const targets = { right: d.target('right', guard.right)?.pos, left: d.target('left', guard.left)?.pos };
    return { available: this.available, ...d.status(), targets };
  }
}

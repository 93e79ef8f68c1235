// The page's SPIDAR-H host: finds the port (the Connect button's requestPort, or a port granted before:
// getPorts at start and on every `connect` event), runs one connection attempt at a time (a `connect` during one
// queues one more), retries a port that would not open with backoff while it stays plugged in, runs one driver at
// a time, tells the page when the avatar's hands can follow the grips, and passes Sim α's steps and the page's
// visibility to the driver.
import type { Side } from '../../body/roles';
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
import { HAND_INDEX } from './protocol';
import { OpenError } from './serial-link';
import { SpidarSource } from './source';
import { parseUsbFilters, portMatches, type SerialLike, type SerialPortLike } from './web-serial';

export interface SpidarHostSettings extends DriverSettings {
  /** USB filters as text ("0483:5740, 2e8a"); empty = any port. */
  usbFilters: string;
}

/** A port that would not open is tried again after these waits while it stays plugged in, ms; the last repeats. */
export const OPEN_RETRY_MS = [250, 500, 1000, 2000, 4000] as const;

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
  /** The connection attempt running (and any queued after it); undefined when none is. */
  private attempts: Promise<void> | undefined;
  /** An attempt queued behind the running one (a `connect` event came during it). */
  private queued: Promise<void> | undefined;
  /** The port that would not open, the next try (host time) and why it failed. */
  private retry: { port: SerialPortLike; atMs: number; why: Label; timer: ReturnType<typeof setTimeout> } | undefined;
  /** Failed opens in a row (the backoff's index). */
  private openFailures = 0;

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

  /** Engaged, or waiting to try a port again: the button then stops it (Disconnect). */
  get active(): boolean {
    return this.engaged || this.retry !== undefined;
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
    if (this.retry?.port.connected === false) this.stopRetrying();
  }

  private filters() {
    try {
      return parseUsbFilters(this.o.settings().usbFilters);
    } catch (e) {
      const why = labelOf(e);
      this.o.notify(
        {
          en: `SPIDAR-H USB filters: ${why.en}; connecting to any port.`,
          ja: `SPIDAR-H の USB フィルタ：${why.ja}。どのポートにも接続します。`,
        },
        'error',
      );
      return [];
    }
  }

  /**
   * Run one connection attempt after the one running (if any). Attempts never overlap: two at once would open
   * the same port twice, or close the port the other had just opened.
   */
  private serialised(run: () => Promise<void>): Promise<void> {
    const next = (this.attempts ?? Promise.resolve()).then(run);
    const tail: Promise<void> = next
      .catch(() => undefined)
      .then(() => {
        if (this.attempts === tail) this.attempts = undefined;
      });
    this.attempts = tail;
    return next;
  }

  /** At start and on every `connect` event; during an attempt it queues one more (several events, one attempt). */
  private autoConnect(): Promise<void> {
    if (!this.attempts) return this.serialised(() => this.findAndConnect());
    this.queued ??= this.serialised(() => {
      this.queued = undefined;
      return this.findAndConnect();
    });
    return this.queued;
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
    if (!serial)
      return this.o.notify(
        {
          en: 'This browser has no Web Serial (use Chrome or Edge, over https or localhost); the mouse stays in charge.',
          ja: 'このブラウザには Web Serial がありません（Chrome か Edge で、https か localhost から開いてください）。マウスで操作を続けます。',
        },
        'error',
      );
    this.userDisconnected = false;
    let port: SerialPortLike;
    try {
      port = await serial.requestPort({ filters: this.filters() });
    } catch (e) {
      const name = (e as DOMException).name;
      if (name === 'NotFoundError')
        return this.o.notify(
          {
            en: 'No SPIDAR-H was chosen (check the USB filters in Settings).',
            ja: 'SPIDAR-H が選ばれませんでした（設定の USB フィルタを確かめてください）。',
          },
          'info',
        );
      const why = labelOf(e);
      return this.o.notify(
        {
          en: `The serial port could not be requested: ${why.en}`,
          ja: `シリアルポートを要求できませんでした：${why.ja}`,
        },
        'error',
      );
    }
    this.openFailures = 0;
    await this.serialised(() => this.connect(port));
  }

  /** The driver's codec instance; fetched once (at start, so a click connects without waiting for it). */
  private loadCore(): Promise<SpidarCore> {
    this.core ??= this.o.module().then((m) => SpidarCore.instantiate(m));
    return this.core;
  }

  /** One attempt (always inside serialised): release the previous driver's port, then open this one. */
  private async connect(port: SerialPortLike): Promise<void> {
    this.stopRetrying();
    let core: SpidarCore;
    try {
      core = await this.loadCore();
    } catch (e) {
      this.core = undefined;
      const why = labelOf(e);
      return this.o.notify(
        {
          en: `The SPIDAR-H driver could not load its WebAssembly core: ${why.en}`,
          ja: `SPIDAR-H のドライバが WebAssembly コアを読み込めませんでした：${why.ja}`,
        },
        'error',
      );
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
      this.openFailures = 0;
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
    const waitMs = OPEN_RETRY_MS[Math.min(this.openFailures, OPEN_RETRY_MS.length - 1)];
    if (this.openFailures === 0)
      this.o.notify(
        {
          en: `${why.en} Trying again while the SPIDAR-H stays plugged in (Disconnect stops it).`,
          ja: `${why.ja}SPIDAR-H が接続されている間、再試行します（「切断」で止まります）。`,
        },
        'error',
      );
    this.openFailures++;
    this.retry = { port, atMs: this.o.clock() + waitMs, why, timer: setTimeout(() => this.retryIfDue(), waitMs) };
  }

  /**
   * Try the port again once its time (host time) has come. A timer wakes this in real time; under the manual
   * clock host time moves only with the steps, which call it too (afterStep), so a timer that finds the clock
   * where it left it does not wait again.
   */
  private retryIfDue(): void {
    const r = this.retry;
    if (!r) return;
    const now = this.o.clock();
    if (now < r.atMs) {
      const armedAt = now;
      clearTimeout(r.timer);
      r.timer = setTimeout(() => {
        if (this.o.clock() !== armedAt) this.retryIfDue();
      }, r.atMs - now);
      return;
    }
    this.stopRetrying();
    void this.serialised(async () => {
      if (this.engaged || this.userDisconnected || !this.o.serial) return;
      const present = r.port.connected !== false && (await this.o.serial.getPorts()).includes(r.port);
      if (present && !this.engaged && !this.userDisconnected) await this.connect(r.port);
      else this.o.changed();
    });
  }

  private stopRetrying(): void {
    if (!this.retry) return;
    clearTimeout(this.retry.timer);
    this.retry = undefined;
    this.o.changed();
  }

  /** The Disconnect button: DISARM and close; no automatic reconnection (nor retries) until Connect. */
  async disconnect(): Promise<void> {
    this.userDisconnected = true;
    this.stopRetrying();
    await this.driver?.close();
  }

  afterStep(dtMs: number, contacts: readonly ContactForce[], forceScale = 1): void {
    if (this.retry) this.retryIfDue();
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
      if (!this.driver) throw new CalibrationError(CONNECT_FIRST);
      const cal = await this.driver.calibrate();
      this.o.notify(
        {
          en: 'SPIDAR-H calibrated: the grips’ home is now the avatar’s guard. Saved in this browser.',
          ja: 'SPIDAR-H をキャリブレーションしました。グリップのホームがアバターのガードの位置になりました。このブラウザに保存しました。',
        },
        'info',
      );
      return cal;
    } catch (e) {
      const why = labelOf(e);
      this.o.notify(
        { en: `Calibration failed: ${why.en}.`, ja: `キャリブレーションに失敗しました：${why.ja}。` },
        'error',
      );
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
    if (!current || !this.driver)
      throw new CalibrationError({
        en: 'connect the SPIDAR-H before importing its calibration',
        ja: 'キャリブレーションを読み込む前に SPIDAR-H を接続してください',
      });
    if (cal.deviceId !== current.deviceId)
      throw new CalibrationError({
        en: `this calibration is for device ${cal.deviceId}, the connected SPIDAR-H is ${current.deviceId}`,
        ja: `このキャリブレーションはデバイス ${cal.deviceId} のものです。接続中の SPIDAR-H は ${current.deviceId} です`,
      });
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
    if (this.retry && !this.engaged) return { available: this.available, link: 'retrying', failure: this.retry.why.en };
    if (!d) return { available: this.available, link: 'disconnected' };
    const guard = this.o.guardHands();
    const targets = { right: d.target('right', guard.right)?.pos, left: d.target('left', guard.left)?.pos };
    return { available: this.available, ...d.status(), targets };
  }
}

const CONNECT_FIRST: Label = { en: 'connect the SPIDAR-H first', ja: '先に SPIDAR-H を接続してください' };

/** What the page says when the avatar's hands start or stop following the grips. */
function liveMessage(live: boolean, why: Label): Label {
  return live
    ? { en: 'SPIDAR-H: the avatar’s hands follow the grips.', ja: 'SPIDAR-H：アバターの手がグリップに従います。' }
    : {
        en: `SPIDAR-H: ${why.en}; the mouse drives the avatar’s hands.`,
        ja: `SPIDAR-H：${why.ja}。アバターの手はマウスで動きます。`,
      };
}

// The page's driver for one connected SPIDAR-H: the serial link, the protocol session, the calibration,
// the grips' positions (encoder counts → lengths → WASM position solve → world hand targets: grips.ts), and the
// force path (Sim α contacts → haptic force → device frame → FORCE at the set rate, only while armed:
// force-stream.ts); the guided calibration's collection is calibration-collector.ts, the status driver-status.ts.
import type { Side } from '../../body/roles';
import type { Vec3 } from '../../math/vec';
import type { HandTarget } from '../../input/source';
import { defineCatalog, fill } from '../../i18n/catalog';
import { asLabel, type Label } from '../../i18n/lang';
import {
  CalibrationError,
  defaultCalibration,
  geometryFromInfo,
  type Calibration,
  type CalibrationStore,
} from './calibration';
import { CalibrationCollector } from './calibration-collector';
import type { MessageFields } from './codec';
import type { SpidarCore } from './core';
import { driverStatus, type DriverStatus, type LinkState } from './driver-status';
import { ForceStream } from './force-stream';
import { GripTracker } from './grips';
import type { ContactForce } from './haptic-force';
import { HOST_TEXT } from './host-messages';
import { SerialLink } from './serial-link';
import { SpidarSession, type SessionConfig, type SessionState } from './session';
import type { SerialPortLike } from './web-serial';

export { CALIBRATION_TIMEOUT_MS } from './calibration-collector';
export type { DriverStatus, HandStatus, LinkState } from './driver-status';

export interface DriverSettings extends SessionConfig {
  baudRate: number;
  maxForceN: number;
  forceRateHz: number;
}

/** Without a STATE for this long (or 4 STATE periods, if longer) the avatar falls back to the mouse, ms. */
export const STATE_STALE_MS = 50;
/** Web Serial read buffer, bytes: Chrome's default. */
export const SERIAL_BUFFER_BYTES = 255;

export interface DriverEvents {
  /** The avatar's hands can (true) or can no longer (false) follow the grips. */
  live(live: boolean, why: Label): void;
  message(text: Label, level: 'info' | 'error'): void;
  changed(): void;
}

const DRIVER_TEXT = defineCatalog('spidar driver', {
  // Why the avatar's hands start or stop following the grips.
  streaming: { en: 'STATE streaming', ja: 'STATE を受信中' },
  silent: { en: 'no STATE from the SPIDAR-H', ja: 'SPIDAR-H から STATE が届きません' },
  unplugged: { en: 'the SPIDAR-H was unplugged', ja: 'SPIDAR-H が抜かれました' },
  disconnected: { en: 'disconnected', ja: '切断しました' },
  // Why a calibration being collected was given up.
  calibrationStopped: { en: 'calibration stopped: {why}', ja: 'キャリブレーションを中止しました：{why}' },
  deviceDisconnected: { en: 'the SPIDAR-H was disconnected', ja: 'SPIDAR-H の接続が切れました' },
  connected: {
    en: 'SPIDAR-H connected. Hold both grips at your guard position (home) and press Calibrate.',
    ja: 'SPIDAR-H を接続しました。両方のグリップをガードの位置（ホーム）で持ち、「キャリブレーション」を押してください。',
  },
});

export class SpidarDriver {
  link: LinkState = 'connecting';
  calibration: Calibration | undefined;
  private serial: SerialLink | undefined;
  private session: SpidarSession | undefined;
  private readonly grips: GripTracker;
  private readonly forces = new ForceStream();
  private readonly collector = new CalibrationCollector();
  private wasLive = false;
  private visible = true;
  private settings: DriverSettings;
  private closed: Promise<void> | undefined;

  constructor(
    private readonly core: SpidarCore,
    readonly port: SerialPortLike,
    settings: DriverSettings,
    private readonly store: CalibrationStore,
    private readonly clock: () => number,
    private readonly events: DriverEvents,
  ) {
    this.settings = { ...settings };
    this.grips = new GripTracker(core);
  }

  /**
   * Open the port and start the session (HELLO); throws an OpenError if the port cannot be opened. A port that
   * went away while it opened leaves the driver lost, its link released.
   */
  async connect(): Promise<void> {
    const serial = await SerialLink.open(
      this.port,
      { baudRate: this.settings.baudRate, bufferSize: SERIAL_BUFFER_BYTES },
      {
        data: (bytes) => this.session?.receive(bytes),
        lost: (why) => this.lost(why),
      },
    );
    this.serial = serial;
    if (this.link === 'lost' || this.link === 'closed') {
      this.closed = serial.close();
      await this.closed;
      return;
    }
    this.session = new SpidarSession(
      this.core,
      (bytes, droppable) => serial.write(bytes, droppable),
      this.clock,
      this.settings,
      {
        info: (info) => this.onInfo(info),
        state: (s) => this.onState(s),
        message: (text, level) => this.events.message(text, level),
        changed: (s) => this.onSessionState(s),
      },
    );
    this.session.setArmed(this.visible);
    this.link = this.session.state;
    this.events.changed();
  }

  get live(): boolean {
    const s = this.session;
    if (!s?.open || this.link === 'lost' || this.link === 'closed') return false;
    const staleMs = Math.max(STATE_STALE_MS, 4000 / this.settings.stateHz);
    return this.clock() - s.lastStateMs <= staleMs && this.grips.seen;
  }

  private updateLive(why: Label): void {
    const live = this.live;
    if (live === this.wasLive) return;
    this.wasLive = live;
    this.events.live(live, why);
  }

  private onSessionState(s: SessionState): void {
    this.link = s;
    if (s === 'failed') void this.close();
    this.events.changed();
    // Without a failure, the state's name (an identifier), the same in both languages.
    this.updateLive(this.session?.failure ?? asLabel(s));
  }

  /** navigator.serial says the port went away (its read loop may not have noticed yet). */
  portDisconnected(): void {
    this.lost(DRIVER_TEXT.unplugged);
  }

  private lost(why: Label): void {
    if (this.link === 'lost' || this.link === 'closed') return;
    this.link = 'lost';
    this.collector.stop(fill(DRIVER_TEXT.calibrationStopped, { why }));
    this.updateLive(why);
    this.events.changed();
    void this.release();
  }

  private release(): Promise<void> {
    this.closed ??= this.serial?.close() ?? Promise.resolve();
    return this.closed;
  }

  private onInfo(info: MessageFields['INFO']): void {
    const stored = this.store.load(info.device_id);
    if (stored.warning) this.events.message(stored.warning, 'error');
    this.calibration = stored.calibration ?? defaultCalibration(info.device_id, geometryFromInfo(info));
    if (!stored.calibration) this.events.message(DRIVER_TEXT.connected, 'info');
  }

  private onState(s: MessageFields['STATE']): void {
    const cal = this.calibration;
    if (!cal) return;
    const now = this.clock();
    this.collector.add(this.grips.update(s, cal, now));
    this.collector.finishIfDue(now, cal, (c) => this.setCalibration(c));
    this.updateLive(DRIVER_TEXT.streaming);
  }

  /** The world hand target of a side from the latest readable grip position; undefined before the first. */
  target(side: Side, guardWorld: Vec3): HandTarget | undefined {
    return this.grips.target(side, this.calibration, guardWorld);
  }

  /** The target Sim α uses; notes when a sample is first used (the grip-to-hand latency probe). */
  handTarget(side: Side, guardWorld: Vec3): HandTarget | undefined {
    const t = this.target(side, guardWorld);
    if (t) this.grips.used(side);
    return t;
  }

  /**
   * After every Sim α step (or each beat of the haptic worker): retries and probes, the fallback check, and FORCE
   * when one is due; forceScale (0…1) fades a force the page has stopped updating (stale-force.ts).
   */
  afterStep(dtMs: number, contacts: readonly ContactForce[], forceScale = 1): void {
    const session = this.session;
    if (!session || this.link === 'lost' || this.link === 'closed') return;
    session.poll();
    this.updateLive(DRIVER_TEXT.silent);
    if (!this.forces.advance(dtMs) || !this.calibration) return;
    const { maxForceN, forceRateHz } = this.settings;
    const force = this.forces.next(contacts, this.calibration, maxForceN, forceRateHz, forceScale);
    if (session.sendForce(force, maxForceN)) this.forces.sent(this.clock());
  }

  /** Page hidden: DISARM at once; visible again: ARM. */
  setVisible(visible: boolean): void {
    this.visible = visible;
    this.session?.setArmed(visible);
  }

  updateSettings(next: DriverSettings): void {
    const prev = this.settings;
    this.settings = { ...next };
    if (
      prev.tMinN !== next.tMinN ||
      prev.tMaxN !== next.tMaxN ||
      prev.watchdogMs !== next.watchdogMs ||
      prev.stateHz !== next.stateHz
    )
      this.session?.reconfigure(next);
  }

  /** The guided step: collect the next samples with the grips held at home; resolves with the saved calibration. */
  calibrate(): Promise<Calibration> {
    if (!this.calibration || !this.live) return Promise.reject(new CalibrationError(HOST_TEXT.connectFirst));
    return this.collector.start(this.clock());
  }

  /**
   * Keep a calibration (calibrated here or imported, already validated) for the next session, then adopt it; if
   * it cannot be saved the CalibrationError says why and the current one stays. Adopted at once when the save
   * was (localStorage: under the manual clock the step that made it goes on with it), else once the page said
   * it stored it (the haptic worker: the promise).
   */
  setCalibration(cal: Calibration): Promise<void> | undefined {
    const adopt = () => {
      this.calibration = cal;
      this.events.changed();
    };
    const saved = this.store.save(cal);
    if (saved) return saved.then(adopt);
    adopt();
  }

  status(): DriverStatus {
    return driverStatus({
      link: this.link,
      live: this.live,
      session: this.session,
      serial: this.serial,
      hands: this.grips.hands,
      haptic: this.forces.haptic,
      stateRateHz: this.grips.stateRateHz(),
      forceRateHz: this.forces.rateHz(),
      calibratedAt: this.calibration?.calibratedAt ?? null,
      contactOnsetWallMs: this.forces.contactOnsetWallMs,
    });
  }

  /** DISARM, then release the port (resolves once it is released, however often it is called). */
  async close(): Promise<void> {
    if (this.link !== 'lost' && this.link !== 'failed') this.link = 'closed';
    this.session?.close();
    this.collector.stop(DRIVER_TEXT.deviceDisconnected);
    this.updateLive(DRIVER_TEXT.disconnected);
    this.events.changed();
    await this.release();
  }
}

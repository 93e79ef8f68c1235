// The page's driver for one connected SPIDAR-H: the serial link, the protocol session, the calibration,
// the grips' positions (encoder counts → lengths → WASM position solve → world hand targets), and the
// force path (Sim α contacts → haptic force → device frame → FORCE at the set rate, only while armed).
import type { Side } from '../../body/roles';
import { norm, scale, sub, type Vec3 } from '../../math/vec';
import type { HandTarget } from '../../input/source';
import { RateMeter } from '../../math/rate-meter';
import type { Label } from '../../schema/param';
import {
  CALIBRATION_SAMPLES,
  CalibrationError,
  calibrateHome,
  defaultCalibration,
  forceToDevice,
  geometryFromInfo,
  gripToWorld,
  lengthsFromCounts,
  velocityToWorld,
  type Calibration,
  type CalibrationStore,
} from './calibration';
import type { MessageFields } from './codec';
import type { CodecCounters, SpidarCore } from './core';
import { hapticForces, type ContactForce, type HapticForce } from './haptic-force';
import { FLAG, HAND_INDEX, HANDS, positionStatusName, WIRES_PER_HAND, type PositionStatus } from './protocol';
import { SerialLink } from './serial-link';
import { SpidarSession, type SessionConfig, type SessionState } from './session';
import type { SerialPortLike } from './web-serial';

export interface DriverSettings extends SessionConfig {
  baudRate: number;
  maxForceN: number;
  forceRateHz: number;
}

/** Without a STATE for this long (or 4 STATE periods, if longer) the avatar falls back to the mouse, ms. */
export const STATE_STALE_MS = 50;
/** Calibrate gives up if it cannot collect its samples within this long, ms. */
export const CALIBRATION_TIMEOUT_MS = 2000;
/** Web Serial read buffer, bytes: Chrome's default. */
export const SERIAL_BUFFER_BYTES = 255;
/** Grip positions closer than this are the same reading (an encoder count is 31 µm), m. */
const SAME_POSITION_M = 1e-6;
/** Consecutive STATE more than this far apart give no velocity (the device paused or frames were lost), µs. */
const VELOCITY_MAX_GAP_US = 50_000;

export type LinkState = 'connecting' | SessionState | 'lost' | 'closed';

interface HandSample {
  status: PositionStatus | 'unknown';
  /** Last readable grip centre, device frame, m. */
  posDevice?: Vec3;
  velDevice: Vec3;
  timeUs?: number;
  /** performance.now() when a STATE first brought this position, and when Sim α first used it (latency probes). */
  receivedWallMs?: number;
  firstUseWallMs?: number;
}

export interface DriverEvents {
  /** The avatar's hands can (true) or can no longer (false) follow the grips. */
  live(live: boolean, why: Label): void;
  message(text: Label, level: 'info' | 'error'): void;
  changed(): void;
}

const WHY = {
  streaming: { en: 'STATE streaming', ja: 'STATE を受信中' },
  silent: { en: 'no STATE from the SPIDAR-H', ja: 'SPIDAR-H から STATE が届きません' },
  unplugged: { en: 'the SPIDAR-H was unplugged', ja: 'SPIDAR-H が抜かれました' },
  disconnected: { en: 'disconnected', ja: '切断しました' },
} satisfies Record<string, Label>;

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

const SIDE_OF_HAND: Side[] = ['right', 'left'];

/** Both hands' forces times k, clamped to 0…1 so a scale can only weaken a force that is already within the limit. */
function scaleHaptic(h: Record<Side, HapticForce>, k: number): Record<Side, HapticForce> {
  const f = Math.min(1, Math.max(0, Number.isFinite(k) ? k : 0));
  if (f === 1) return h;
  return {
    right: { forceN: scale(h.right.forceN, f), clamped: h.right.clamped },
    left: { forceN: scale(h.left.forceN, f), clamped: h.left.clamped },
  };
}
const ZERO: Vec3 = [0, 0, 0];

export class SpidarDriver {
  link: LinkState = 'connecting';
  calibration: Calibration | undefined;
  private serial: SerialLink | undefined;
  private session: SpidarSession | undefined;
  private readonly hands: HandSample[] = [0, 1].map(() => ({ status: 'unknown', velDevice: ZERO }));
  private readonly stateRate = new RateMeter();
  private readonly forceRate = new RateMeter();
  private wasLive = false;
  private visible = true;
  private stepMs = 0;
  private nextForceMs = 0;
  private haptic: Record<Side, HapticForce> = {
    left: { forceN: ZERO, clamped: false },
    right: { forceN: ZERO, clamped: false },
  };
  private contactOnsetWallMs: number | undefined;
  private hadForce = false;
  private settings: DriverSettings;
  private collecting:
    { samples: Vec3[][]; untilMs: number; resolve(c: Calibration): void; reject(e: Error): void } | undefined;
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
    return this.clock() - s.lastStateMs <= staleMs && this.hands.some((h) => h.posDevice);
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
    this.updateLive(this.session?.failure ?? { en: s, ja: s });
  }

  /** navigator.serial says the port went away (its read loop may not have noticed yet). */
  portDisconnected(): void {
    this.lost(WHY.unplugged);
  }

  private lost(why: Label): void {
    if (this.link === 'lost' || this.link === 'closed') return;
    this.link = 'lost';
    this.collecting?.reject(
      new CalibrationError({ en: `calibration stopped: ${why.en}`, ja: `キャリブレーションを中止しました：${why.ja}` }),
    );
    this.collecting = undefined;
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
    if (!stored.calibration)
      this.events.message(
        {
          en: 'SPIDAR-H connected. Hold both grips at your guard position (home) and press Calibrate.',
          ja: 'SPIDAR-H を接続しました。両方のグリップをガードの位置（ホーム）で持ち、「キャリブレーション」を押してください。',
        },
        'info',
      );
  }

  private onState(s: MessageFields['STATE']): void {
    const cal = this.calibration;
    if (!cal) return;
    const now = this.clock();
    const wall = performance.now();
    this.stateRate.add(now, 1);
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
      h.velDevice =
        h.posDevice && dtUs > 0 && dtUs <= VELOCITY_MAX_GAP_US ? scale(sub(r.pos, h.posDevice), 1e6 / dtUs) : ZERO;
      // The latency probes time a change of position: repeats of the same position keep their stamps.
      if (!h.posDevice || norm(sub(r.pos, h.posDevice)) > SAME_POSITION_M) {
        h.receivedWallMs = wall;
        h.firstUseWallMs = undefined;
      }
      h.posDevice = r.pos;
      h.timeUs = s.time_us;
      this.collecting?.samples[hand].push(r.pos);
    }
    this.collectCalibration(now);
    this.updateLive(WHY.streaming);
  }

  /** The world hand target of a side from the latest readable grip position; undefined before the first. */
  target(side: Side, guardWorld: Vec3): HandTarget | undefined {
    const cal = this.calibration;
    const h = this.hands[HAND_INDEX[side]];
    if (!cal || !h.posDevice) return undefined;
    return { pos: gripToWorld(cal, HAND_INDEX[side], h.posDevice, guardWorld), vel: velocityToWorld(cal, h.velDevice) };
  }

  /** The target Sim α uses; notes when a sample is first used (the grip-to-hand latency probe). */
  handTarget(side: Side, guardWorld: Vec3): HandTarget | undefined {
    const t = this.target(side, guardWorld);
    if (t) this.hands[HAND_INDEX[side]].firstUseWallMs ??= performance.now();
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
    this.updateLive(WHY.silent);
    this.stepMs += dtMs;
    if (this.stepMs < this.nextForceMs || !this.calibration) return;
    // The FORCE stream follows simulated time, so its rate holds whatever the frame rate.
    this.nextForceMs = Math.max(this.nextForceMs + 1000 / this.settings.forceRateHz, this.stepMs);
    this.haptic = scaleHaptic(hapticForces(contacts, this.settings.maxForceN), forceScale);
    const any = norm(this.haptic.right.forceN) > 0 || norm(this.haptic.left.forceN) > 0;
    if (any && !this.hadForce) this.contactOnsetWallMs = performance.now();
    this.hadForce = any;
    const cal = this.calibration;
    const force: [Vec3, Vec3] = [
      forceToDevice(cal, this.haptic.right.forceN),
      forceToDevice(cal, this.haptic.left.forceN),
    ];
    if (session.sendForce(force, this.settings.maxForceN)) this.forceRate.add(this.clock(), 1);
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
    if (!this.calibration || !this.live)
      return Promise.reject(
        new CalibrationError({ en: 'connect the SPIDAR-H first', ja: '先に SPIDAR-H を接続してください' }),
      );
    this.collecting?.reject(
      new CalibrationError({ en: 'calibration restarted', ja: 'キャリブレーションをやり直しました' }),
    );
    return new Promise((resolve, reject) => {
      this.collecting = { samples: [[], []], untilMs: this.clock() + CALIBRATION_TIMEOUT_MS, resolve, reject };
    });
  }

  private collectCalibration(now: number): void {
    const c = this.collecting;
    if (!c || !this.calibration) return;
    const done = c.samples.every((s) => s.length >= CALIBRATION_SAMPLES);
    if (!done && now < c.untilMs) return;
    this.collecting = undefined;
    try {
      const cal = calibrateHome(
        this.calibration,
        c.samples.map((s) => s.slice(-CALIBRATION_SAMPLES)),
        new Date(),
      );
      void Promise.resolve(this.setCalibration(cal)).then(
        () => c.resolve(cal),
        (e: unknown) => c.reject(e as Error),
      );
    } catch (e) {
      c.reject(e as Error);
    }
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
    const s = this.session;
    const c = s?.counters();
    const codec = c?.codec ?? { frames: 0, badCobs: 0, badCrc: 0, tooShort: 0, oversize: 0 };
    const st = s?.lastState;
    const hands = Object.fromEntries(
      SIDE_OF_HAND.map((side, i) => {
        const h = this.hands[i];
        const clampedDevice = st ? (st.flags & (i === 0 ? FLAG.CLAMPED_H0 : FLAG.CLAMPED_H1)) !== 0 : false;
        return [
          side,
          {
            status: h.status,
            posDevice: h.posDevice,
            receivedWallMs: h.receivedWallMs,
            firstUseWallMs: h.firstUseWallMs,
            forceWorldN: this.haptic[side].forceN,
            clampedHost: this.haptic[side].clamped,
            clampedDevice,
          },
        ];
      }),
    ) as DriverStatus['hands'];
    return {
      link: this.link,
      live: this.live,
      failure: s?.failure?.en,
      deviceId: s?.info?.device_id,
      protocolVersion: s?.info?.version,
      armed: st ? (st.flags & FLAG.ARMED) !== 0 : false,
      stateRateHz: this.stateRate.rate(),
      forceRateHz: this.forceRate.rate(),
      rttMs: s?.rttMs,
      forceAcceptMs: s?.forceAcceptMs,
      codec,
      frameErrors: codec.badCobs + codec.badCrc + codec.tooShort + codec.oversize + (c?.malformed ?? 0),
      deviceRxErrors: st?.rx_errors ?? 0,
      naks: c?.naks ?? 0,
      faults: c?.faults ?? 0,
      watchdogTrips: c?.watchdogTrips ?? 0,
      serialReadErrors: this.serial?.readErrors ?? 0,
      forcesDropped: this.serial?.dropped ?? 0,
      forcesRefused: c?.forcesRefused ?? 0,
      hands,
      tensionsN: st?.tension,
      calibratedAt: this.calibration?.calibratedAt ?? null,
      contactOnsetWallMs: this.contactOnsetWallMs,
    };
  }

  /** DISARM, then release the port (resolves once it is released, however often it is called). */
  async close(): Promise<void> {
    if (this.link !== 'lost' && this.link !== 'failed') this.link = 'closed';
    this.session?.close();
    this.collecting?.reject(
      new CalibrationError({ en: 'the SPIDAR-H was disconnected', ja: 'SPIDAR-H の接続が切れました' }),
    );
    this.collecting = undefined;
    this.updateLive(WHY.disconnected);
    this.events.changed();
    await this.release();
  }
}

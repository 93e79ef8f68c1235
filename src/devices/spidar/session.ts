// The host side of a protocol v1 session (docs/spidar-protocol.md §2–3), independent of the transport and
// of the clock: HELLO → INFO (version check) → CONFIG → ARM, the FORCE stream (only while armed, only
// safe values), PING/PONG round trips, replies matched by seq, retries, re-ARM after a watchdog trip,
// a new session when STATE stops (the device restarted), DISARM whenever the page asks, and the state shown
// following the device's own ARMED flag. Bytes come in through receive() and go out through the transmit callback.
import { norm, type Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import { checkGeometry, geometryFromInfo } from './calibration';
import { decodeFrame, encodeMessage, type MessageFields } from './codec';
import type { CodecCounters, SpidarCore } from './core';
import { labelOf } from './labels';
import {
  FAULT_CODE,
  FLAG,
  FORCE_COMPONENT_LIMIT_N,
  HANDS,
  MSG,
  NAK_REASON,
  PROTOCOL_VERSION,
  STREAM_RANGE_HZ,
  WATCHDOG_RANGE_MS,
  WIRES_PER_HAND,
  positionStatusName,
  type MessageName,
} from './protocol';

export interface SessionConfig {
  tMinN: number;
  tMaxN: number;
  watchdogMs: number;
  /** STATE stream rate asked of the device, Hz. */
  stateHz: number;
}

export type SessionState =
  /** HELLO sent, waiting for INFO. */
  | 'hello'
  | 'configuring'
  | 'arming'
  | 'armed'
  /** Session open, forces off: the page is hidden, DISARM was asked for, or the device disarmed itself (a watchdog trip). */
  | 'disarmed'
  /** Refused or unanswered; `failure` says why. The link stays open but nothing more is sent. */
  | 'failed';

export interface SessionEvents {
  /** A STATE arrived (host time nowMs). */
  state(fields: MessageFields['STATE'], nowMs: number): void;
  /** INFO of a matching version arrived; the session goes on to CONFIG. */
  info(fields: MessageFields['INFO']): void;
  /** Something the user should know (a refusal, a trip, a fault). */
  message(text: Label, level: 'info' | 'error'): void;
  changed(state: SessionState): void;
}

/** A reply not within this long means the frame was lost: send it again, ms. */
export const REPLY_TIMEOUT_MS = 250;
/** Tries of HELLO, CONFIG or ARM before giving up. */
export const REPLY_ATTEMPTS = 4;
/** Round-trip probe interval, ms. */
export const PING_INTERVAL_MS = 200;
/** After a watchdog trip the session re-arms (at once the first time), but not more often than this, ms. */
export const REARM_INTERVAL_MS = 500;
/** An open session without STATE for this long (or 4 STATE periods) starts again from HELLO (the device restarted or hung), ms. */
export const SILENT_RESTART_MS = 1000;

/** Device → host message types start here (§2). */
const DEVICE_TO_HOST_TYPES = 0x80;

export type Transmit = (bytes: Uint8Array, droppable: boolean) => void;

interface Pending {
  name: 'HELLO' | 'CONFIG' | 'ARM';
  seq: number;
  sentMs: number;
  attempts: number;
}

export interface SessionCounters {
  codec: CodecCounters;
  /** Well-framed frames the host cannot use: unknown type, wrong length, or a host→device type. */
  malformed: number;
  naks: number;
  faults: number;
  watchdogTrips: number;
  forcesSent: number;
  /** FORCE values the session refused to send (non-finite or above the limit): must stay 0. */
  forcesRefused: number;
}

export class SpidarSession {
  state: SessionState = 'hello';
  info: MessageFields['INFO'] | undefined;
  lastState: MessageFields['STATE'] | undefined;
  lastStateMs = -Infinity;
  failure: Label | undefined;
  rttMs: number | undefined;
  /** Host time from sending a FORCE to the first STATE that names it as accepted, ms. */
  forceAcceptMs: number | undefined;
  private seq = 0;
  private pending: Pending | undefined;
  private wantArmed = true;
  private lastPingMs = -Infinity;
  private ping: { token: number; sentMs: number } | undefined;
  private lastRearmMs = -Infinity;
  private readonly forceSentMs = new Float64Array(256).fill(NaN);
  private lastAcceptedSeq = -1;
  private counts = { malformed: 0, naks: 0, faults: 0, watchdogTrips: 0, forcesSent: 0, forcesRefused: 0 };

  constructor(
    private readonly core: SpidarCore,
    private readonly transmit: Transmit,
    private readonly clock: () => number,
    private config: SessionConfig,
    private readonly events: SessionEvents,
  ) {
    core.resetHost();
    // A leading delimiter flushes whatever partial frame the device's receiver holds (§1.2).
    transmit(Uint8Array.of(0), false);
    this.request('HELLO', { version: PROTOCOL_VERSION });
  }

  get open(): boolean {
    return this.state !== 'hello' && this.state !== 'failed';
  }

  counters(): SessionCounters {
    return { codec: this.core.hostCounters(), ...this.counts };
  }

  private send<K extends MessageName>(name: K, fields: MessageFields[K], droppable = false): number {
    const seq = this.seq;
    this.seq = (this.seq + 1) & 0xff;
    this.transmit(encodeMessage(this.core, name, seq, fields), droppable);
    return seq;
  }

  private request(name: Pending['name'], fields: MessageFields[Pending['name']], attempts = 1): void {
    const seq = this.send(name, fields);
    this.pending = { name, seq, sentMs: this.clock(), attempts };
  }

  private configFields(): MessageFields['CONFIG'] {
    const c = this.config;
    return { t_min: c.tMinN, t_max: c.tMaxN, watchdog_ms: c.watchdogMs, stream_hz: c.stateHz };
  }

  private setState(s: SessionState): void {
    if (s === this.state) return;
    this.state = s;
    this.events.changed(s);
  }

  private fail(why: Label): void {
    if (this.open) this.send('DISARM', {});
    this.failure = why;
    this.pending = undefined;
    this.setState('failed');
    this.events.message(why, 'error');
  }

  /** Bytes from the device, any chunking. */
  receive(bytes: Uint8Array): void {
    for (const frame of this.core.feed(bytes)) {
      if (this.state === 'failed') return;
      const d = decodeFrame(frame);
      if (d.kind !== 'message' || frame.type < DEVICE_TO_HOST_TYPES) {
        this.counts.malformed++;
        continue;
      }
      if (d.name === 'INFO') this.onInfo(d.fields);
      else if (d.name === 'STATE') this.onState(d.fields);
      else if (d.name === 'ACK') this.onAck(d.fields);
      else if (d.name === 'NAK') this.onNak(d.fields);
      else if (d.name === 'PONG') this.onPong(d.fields);
      else if (d.name === 'FAULT') this.onFault(d.fields);
    }
  }

  private onInfo(info: MessageFields['INFO']): void {
    if (this.pending?.name !== 'HELLO') return;
    if (info.version !== PROTOCOL_VERSION)
      return this.fail({
        en:
          `The SPIDAR-H speaks protocol version ${info.version}; this page speaks version ${PROTOCOL_VERSION}. ` +
          "Update the device's firmware or the page so that both speak the same version.",
        ja:
          `SPIDAR-H はプロトコル バージョン ${info.version}、このページはバージョン ${PROTOCOL_VERSION} です。` +
          'デバイスのファームウェアかページを更新して、バージョンをそろえてください。',
      });
    if (info.hands !== HANDS || info.wires_per_hand !== WIRES_PER_HAND)
      return this.fail({
        en: `The device reports ${info.hands} hands × ${info.wires_per_hand} wires; a SPIDAR-H has ${HANDS} × ${WIRES_PER_HAND}.`,
        ja: `デバイスは ${info.hands} 手 × ${info.wires_per_hand} 本のワイヤと報告しています。SPIDAR-H は ${HANDS} × ${WIRES_PER_HAND} です。`,
      });
    try {
      checkGeometry(geometryFromInfo(info));
    } catch (e) {
      const why = labelOf(e);
      return this.fail({
        en: `The SPIDAR-H reports an impossible geometry in INFO: ${why.en}.`,
        ja: `SPIDAR-H が INFO であり得ない形状を報告しています：${why.ja}。`,
      });
    }
    const range = this.configProblem(info);
    if (range) return this.fail(range);
    this.info = info;
    this.lastStateMs = this.clock();
    this.events.info(info);
    this.request('CONFIG', this.configFields());
    this.setState('configuring');
  }

  /** Why the configuration does not suit this device (its tension floor and ceiling), if it does not. */
  private configProblem(info = this.info): Label | undefined {
    const c = this.config;
    if (!info) return undefined;
    const floor = info.tension_floor.toFixed(2);
    const ceiling = info.tension_ceiling.toFixed(1);
    if (c.tMinN < info.tension_floor || c.tMaxN > info.tension_ceiling || c.tMinN > c.tMaxN)
      return {
        en:
          `The SPIDAR-H allows wire tensions from ${floor} to ${ceiling} N; ` +
          `the settings ask for t_min ${c.tMinN} N and t_max ${c.tMaxN} N. Change them in Settings.`,
        ja:
          `SPIDAR-H のワイヤ張力は ${floor}〜${ceiling} N ですが、設定は t_min ${c.tMinN} N、t_max ${c.tMaxN} N です。` +
          '設定で変更してください。',
      };
    if (
      c.watchdogMs < WATCHDOG_RANGE_MS[0] ||
      c.watchdogMs > WATCHDOG_RANGE_MS[1] ||
      c.stateHz < STREAM_RANGE_HZ[0] ||
      c.stateHz > STREAM_RANGE_HZ[1]
    )
      return {
        en: `The watchdog of ${c.watchdogMs} ms or the STATE rate of ${c.stateHz} Hz is outside the protocol's ranges.`,
        ja: `ウォッチドッグ ${c.watchdogMs} ms または STATE 周波数 ${c.stateHz} Hz がプロトコルの範囲外です。`,
      };
    return undefined;
  }

  private onAck(a: MessageFields['ACK']): void {
    const p = this.pending;
    if (!p || a.seq !== p.seq || a.type !== MSG[p.name]) return;
    this.pending = undefined;
    if (p.name === 'CONFIG') {
      if (this.wantArmed) this.arm();
      else this.setState('disarmed');
    } else if (p.name === 'ARM') this.setState('armed');
  }

  private onNak(n: MessageFields['NAK']): void {
    this.counts.naks++;
    const reason = NAK_REASON[n.reason] ?? { en: `reason ${n.reason}`, ja: `理由 ${n.reason}` };
    const p = this.pending;
    // (A HELLO of another version is answered INFO first, so onInfo has already failed with the versions.)
    if (p && n.seq === p.seq && n.type === MSG[p.name])
      return this.fail({
        en: `The SPIDAR-H refused ${p.name}: ${reason.en}.`,
        ja: `SPIDAR-H が ${p.name} を拒否しました：${reason.ja}。`,
      });
    const frame = `type 0x${n.type.toString(16)}, seq ${n.seq}`;
    this.events.message(
      {
        en: `The SPIDAR-H refused a frame (${frame}): ${reason.en}.`,
        ja: `SPIDAR-H がフレームを拒否しました（${frame}）：${reason.ja}。`,
      },
      'error',
    );
  }

  private onPong(p: MessageFields['PONG']): void {
    if (this.ping && p.token === this.ping.token) {
      this.rttMs = this.clock() - this.ping.sentMs;
      this.ping = undefined;
    }
  }

  private onFault(f: MessageFields['FAULT']): void {
    this.counts.faults++;
    if (f.code === FAULT_CODE.WATCHDOG) {
      this.counts.watchdogTrips++;
      this.events.message(
        {
          en: `SPIDAR-H watchdog: no FORCE for ${f.detail} ms, forces off (wires at t_min)${this.wantArmed ? '; re-arming' : ''}.`,
          ja: `SPIDAR-H のウォッチドッグ：${f.detail} ms の間 FORCE がなく、力を切りました（ワイヤは t_min）${this.wantArmed ? '。再び有効にします' : ''}。`,
        },
        'error',
      );
    } else if (f.code === FAULT_CODE.BAD_FORCE)
      this.events.message(
        {
          en: `The SPIDAR-H rejected FORCE seq ${f.detail}; wires at t_min until the next valid one.`,
          ja: `SPIDAR-H が FORCE（seq ${f.detail}）を拒否しました。次の正しい FORCE までワイヤは t_min です。`,
        },
        'error',
      );
    else if (f.code === FAULT_CODE.POSITION) {
      const right = f.detail >> 8 === 0;
      const status = positionStatusName(f.detail & 0xff);
      this.events.message(
        {
          en: `SPIDAR-H ${right ? 'right' : 'left'} grip: position ${status}; that hand's wires at t_min.`,
          ja: `SPIDAR-H の${right ? '右' : '左'}グリップ：位置が ${status} です。その手のワイヤは t_min です。`,
        },
        'error',
      );
    }
  }

  private onState(s: MessageFields['STATE']): void {
    const now = this.clock();
    this.lastState = s;
    this.lastStateMs = now;
    if (s.last_force_seq !== this.lastAcceptedSeq) {
      this.lastAcceptedSeq = s.last_force_seq;
      const sent = this.forceSentMs[s.last_force_seq];
      if (Number.isFinite(sent)) this.forceAcceptMs = now - sent;
      this.forceSentMs[s.last_force_seq] = NaN;
    }
    // The device's ARMED flag is the truth: a trip (or a restart) shows as disarmed with the first STATE that says so.
    if (this.state === 'armed' && (s.flags & FLAG.ARMED) === 0) this.setState('disarmed');
    if (this.state === 'disarmed' && this.wantArmed && now - this.lastRearmMs >= REARM_INTERVAL_MS) {
      this.lastRearmMs = now;
      this.arm();
    }
    this.events.state(s, now);
  }

  private restart(): void {
    this.info = undefined;
    this.setState('hello');
    this.request('HELLO', { version: PROTOCOL_VERSION });
  }

  private arm(): void {
    this.request('ARM', {});
    this.setState('arming');
  }

  /** Timeouts, retries and round-trip probes; call often (every Sim α step). */
  poll(): void {
    const now = this.clock();
    const silentMs = Math.max(SILENT_RESTART_MS, 4000 / this.config.stateHz);
    if (this.open && now - this.lastStateMs > silentMs) {
      const ms = silentMs.toFixed(0);
      this.events.message(
        {
          en: `No STATE from the SPIDAR-H for ${ms} ms; opening a new session.`,
          ja: `SPIDAR-H から ${ms} ms の間 STATE が届きません。新しいセッションを開きます。`,
        },
        'error',
      );
      this.restart();
    }
    const p = this.pending;
    if (p && now - p.sentMs > REPLY_TIMEOUT_MS) {
      if (p.attempts >= REPLY_ATTEMPTS)
        return this.fail(
          p.name === 'HELLO'
            ? {
                en: `No answer to HELLO after ${REPLY_ATTEMPTS} tries: is this a SPIDAR-H (protocol v${PROTOCOL_VERSION}), and is the baud rate right?`,
                ja: `HELLO を ${REPLY_ATTEMPTS} 回送っても応答がありません。SPIDAR-H（プロトコル v${PROTOCOL_VERSION}）か、ボーレートが正しいか確かめてください。`,
              }
            : {
                en: `The SPIDAR-H did not answer ${p.name} after ${REPLY_ATTEMPTS} tries.`,
                ja: `SPIDAR-H が ${p.name} に ${REPLY_ATTEMPTS} 回とも応答しませんでした。`,
              },
        );
      this.request(
        p.name,
        p.name === 'HELLO' ? { version: PROTOCOL_VERSION } : p.name === 'CONFIG' ? this.configFields() : {},
        p.attempts + 1,
      );
    }
    if (this.open && now - this.lastPingMs >= PING_INTERVAL_MS) {
      this.lastPingMs = now;
      const token = (Math.floor(now * 1000) ^ this.seq) >>> 0;
      this.ping = { token, sentMs: now };
      this.send('PING', { token }, true);
    }
  }

  /**
   * The desired force on each hand [right, left], N, device frame. Sent only while armed and only if every
   * component is finite and the force is within maxN; returns whether it was sent.
   */
  sendForce(force: readonly [Vec3, Vec3], maxN: number): boolean {
    if (this.state !== 'armed') return false;
    const safe = force.every(
      (f) =>
        f.every((c) => Number.isFinite(c) && Math.abs(c) <= FORCE_COMPONENT_LIMIT_N) && norm(f) <= maxN * (1 + 1e-6),
    );
    if (!safe) {
      this.counts.forcesRefused++;
      return false;
    }
    const seq = this.send('FORCE', { force: force.map((f) => [...f]) }, true);
    this.forceSentMs[seq] = this.clock();
    this.counts.forcesSent++;
    return true;
  }

  /** Forces on (ARM, once the session is configured) or off (DISARM, at once, in any state). */
  setArmed(want: boolean): void {
    this.wantArmed = want;
    if (!want) {
      if (this.state === 'hello' || this.state === 'failed') return;
      if (this.pending?.name === 'ARM') this.pending = undefined;
      this.send('DISARM', {});
      if (this.state === 'armed' || this.state === 'arming') this.setState('disarmed');
    } else if (this.state === 'disarmed') this.arm();
  }

  /** New tension limits, watchdog or STATE rate: DISARM, CONFIG, and ARM again if forces were on. */
  reconfigure(config: SessionConfig): void {
    this.config = config;
    if (!this.open) return;
    const problem = this.configProblem();
    if (problem) return this.fail(problem);
    this.send('DISARM', {});
    this.request('CONFIG', this.configFields());
    this.setState('configuring');
  }

  /** Best-effort DISARM before the port closes. */
  close(): void {
    if (this.open) this.send('DISARM', {});
    this.pending = undefined;
  }
}

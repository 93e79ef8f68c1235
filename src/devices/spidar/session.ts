// The host side of a protocol v1 session (docs/spidar-protocol.md §2–3), independent of the transport and
// of the clock: HELLO → INFO (version check) → CONFIG → ARM, the FORCE stream (only while armed, only
// safe values), PING/PONG round trips, replies matched by seq, retries, re-ARM after a watchdog trip,
// a new session when STATE stops (the device restarted), DISARM whenever the page asks, and the state shown
// following the device's own ARMED flag. Bytes come in through receive() and go out through the transmit callback.
// What it checks of INFO and the configuration: handshake.ts; what it tells the user: session-messages.ts; its
// latency probes: session-probes.ts.
import { norm, type Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import { decodeFrame, encodeMessage, type MessageFields } from './codec';
import type { CodecCounters, SpidarCore } from './core';
import { configFields, configProblem, infoProblem, type SessionConfig } from './handshake';
import { FAULT_CODE, FLAG, FORCE_COMPONENT_LIMIT_N, MSG, PROTOCOL_VERSION, type MessageName } from './protocol';
import { LatencyProbes } from './session-probes';
import { faultMessage, nakMessage, noAnswerMessage, silentMessage } from './session-messages';

export type { SessionConfig } from './handshake';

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

/** Every component finite and within the protocol's limit, and each hand's force within maxN (rounding allowed). */
function safeForce(force: readonly [Vec3, Vec3], maxN: number): boolean {
  return force.every(
    (f) => f.every((c) => Number.isFinite(c) && Math.abs(c) <= FORCE_COMPONENT_LIMIT_N) && norm(f) <= maxN * (1 + 1e-6),
  );
}

export class SpidarSession {
  state: SessionState = 'hello';
  info: MessageFields['INFO'] | undefined;
  lastState: MessageFields['STATE'] | undefined;
  lastStateMs = -Infinity;
  failure: Label | undefined;
  private seq = 0;
  private pending: Pending | undefined;
  private wantArmed = true;
  private lastRearmMs = -Infinity;
  private readonly probes = new LatencyProbes();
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

  get rttMs(): number | undefined {
    return this.probes.rttMs;
  }

  /** Host time from sending a FORCE to the first STATE that names it as accepted, ms. */
  get forceAcceptMs(): number | undefined {
    return this.probes.forceAcceptMs;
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
      else if (d.name === 'PONG') this.probes.pong(d.fields.token, this.clock());
      else if (d.name === 'FAULT') this.onFault(d.fields);
    }
  }

  private onInfo(info: MessageFields['INFO']): void {
    if (this.pending?.name !== 'HELLO') return;
    const problem = infoProblem(info) ?? configProblem(this.config, info);
    if (problem) return this.fail(problem);
    this.info = info;
    this.lastStateMs = this.clock();
    this.events.info(info);
    this.request('CONFIG', configFields(this.config));
    this.setState('configuring');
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
    const p = this.pending;
    // (A HELLO of another version is answered INFO first, so onInfo has already failed with the versions.)
    if (p && n.seq === p.seq && n.type === MSG[p.name]) return this.fail(nakMessage(n, p.name));
    this.events.message(nakMessage(n), 'error');
  }

  private onFault(f: MessageFields['FAULT']): void {
    this.counts.faults++;
    if (f.code === FAULT_CODE.WATCHDOG) this.counts.watchdogTrips++;
    const text = faultMessage(f, this.wantArmed);
    if (text) this.events.message(text, 'error');
  }

  private onState(s: MessageFields['STATE']): void {
    const now = this.clock();
    this.lastState = s;
    this.lastStateMs = now;
    this.probes.forceAccepted(s.last_force_seq, now);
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
      this.events.message(silentMessage(silentMs), 'error');
      this.restart();
    }
    const p = this.pending;
    if (p && now - p.sentMs > REPLY_TIMEOUT_MS) {
      if (p.attempts >= REPLY_ATTEMPTS) return this.fail(noAnswerMessage(p.name, REPLY_ATTEMPTS));
      this.request(
        p.name,
        p.name === 'HELLO' ? { version: PROTOCOL_VERSION } : p.name === 'CONFIG' ? configFields(this.config) : {},
        p.attempts + 1,
      );
    }
    const token = this.open ? this.probes.pingDue(now, PING_INTERVAL_MS, this.seq) : undefined;
    if (token !== undefined) this.send('PING', { token }, true);
  }

  /**
   * The desired force on each hand [right, left], N, device frame. Sent only while armed and only if every
   * component is finite and the force is within maxN; returns whether it was sent.
   */
  sendForce(force: readonly [Vec3, Vec3], maxN: number): boolean {
    if (this.state !== 'armed') return false;
    if (!safeForce(force, maxN)) {
      this.counts.forcesRefused++;
      return false;
    }
    const seq = this.send('FORCE', { force: force.map((f) => [...f]) }, true);
    this.probes.forceSent(seq, this.clock());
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
    const problem = configProblem(this.config, this.info);
    if (problem) return this.fail(problem);
    this.send('DISARM', {});
    this.request('CONFIG', configFields(this.config));
    this.setState('configuring');
  }

  /** Best-effort DISARM before the port closes. */
  close(): void {
    if (this.open) this.send('DISARM', {});
    this.pending = undefined;
  }
}

// A simulated SPIDAR-H: the C device core (compiled to WASM) ticking once per millisecond of device time,
// as firmware would call it, with grips placed by a script or by the mouse (grip position → encoder
// counts), the commanded tensions turned into the force on each grip, and a record of every frame the
// host sent. Test hooks: a firmware that speaks another protocol version, and garbage on the wire.
import { add, scale, sub, type Vec3 } from '../../../math/vec';
import { seededRandom } from '../../../math/random';
import { decodeFrame, decodePayload, encodeMessage, type MessageFields } from '../codec';
import { CORE_IO_BYTES, SpidarCore } from '../core';
import { FLAG, HANDS, MSG, WIRES_PER_HAND, type MessageName } from '../protocol';

/** A frame the host sent, as the emulated device received it. */
export interface ReceivedFrame {
  /** Device clock of the tick that handled it, µs. */
  deviceUs: number;
  /** performance.now() when it reached the device. */
  wallMs: number;
  name: MessageName | 'unknown';
  seq: number;
  fields?: unknown;
}

export interface DeviceFlags {
  armed: boolean;
  watchdogTripped: boolean;
  sessionOpen: boolean;
  configValid: boolean;
  clamped: [boolean, boolean];
  rxErrors: number;
}

/** The device's 1 kHz loop. */
export const DEVICE_TICK_US = 1000;
/** Frames kept in the received log (about 100 s of FORCE at 500 Hz). */
const LOG_FRAMES = 50_000;

export class EmulatedSpidar {
  /** Device clock, µs (wraps as a u32 on the wire). */
  nowUs = 0;
  /** The clock of ReceivedFrame.wallMs: the page's performance.now(), also when the device runs in a worker. */
  wallMs: () => number = () => performance.now();
  /** Bytes the device writes go here while a host has the port open. */
  toHost: ((bytes: Uint8Array) => void) | undefined;
  /** Where the mouse wants a grip (device frame), for demos; a script's moveGrip takes over from it. */
  follow: ((hand: number) => Vec3 | undefined) | undefined;
  /** The protocol version the emulated firmware speaks; another than the core's emulates a mismatched device. */
  firmwareVersion: number;
  readonly received: ReceivedFrame[] = [];
  /** Frames ever logged (the log keeps the last LOG_FRAMES). */
  logged = 0;
  flags: DeviceFlags | undefined;
  readonly grips: Vec3[];
  private scripted = false;
  private rx: Uint8Array[] = [];
  private rxBytes = 0;
  private readonly random: () => number;
  private garbageToHost: Uint8Array | undefined;

  private constructor(
    /** The device itself (its device functions). */
    private readonly core: SpidarCore,
    /** Decodes what the host sends (the log) with its own codec instance. */
    private readonly sniffer: SpidarCore,
    /** Decodes what the device sends (its flags). */
    private readonly monitor: SpidarCore,
    readonly deviceId: number,
    readonly info: MessageFields['INFO'],
    seed: number,
  ) {
    this.firmwareVersion = core.protocolVersion;
    this.grips = info.home.map((h) => [h[0], h[1], h[2]] as Vec3);
    this.random = seededRandom(seed);
    for (let hand = 0; hand < HANDS; hand++) core.placeGrip(hand, this.grips[hand]);
  }

  static async create(module: WebAssembly.Module, deviceId: number, seed: number): Promise<EmulatedSpidar> {
    const [core, sniffer, monitor] = await Promise.all([0, 1, 2].map(() => SpidarCore.instantiate(module)));
    return new EmulatedSpidar(core, sniffer, monitor, deviceId, readGeometry(core, deviceId), seed);
  }

  /** Put a grip centre at p (device frame, m); from now on the script, not the mouse, moves the grips. */
  moveGrip(hand: number, p: Vec3): void {
    this.scripted = true;
    this.grips[hand] = [...p];
    this.core.placeGrip(hand, p);
  }

  /** Bytes from the host's port. */
  fromHost(bytes: Uint8Array): void {
    const wallMs = this.wallMs();
    const frames = this.sniffer.feed(bytes);
    for (const f of frames) {
      const d = decodeFrame(f);
      this.log({
        deviceUs: this.nowUs + DEVICE_TICK_US,
        wallMs,
        name: d.kind === 'message' ? d.name : 'unknown',
        seq: f.seq,
        fields: d.kind === 'message' ? d.fields : undefined,
      });
    }
    if (this.firmwareVersion === this.core.protocolVersion) this.queue(bytes);
    else
      for (const f of frames)
        this.queue(this.sniffer.encode(f.type, f.seq, f.type === MSG.HELLO ? this.helloForCore(f.payload) : f.payload));
  }

  /**
   * The core speaks its own version only. Any HELLO the emulated firmware would refuse is handed to the core
   * with a version the core refuses too, so the core's own mismatch behaviour (INFO, NAK, closed session) runs.
   */
  private helloForCore(payload: Uint8Array): Uint8Array {
    const host = payload[0];
    const own = this.core.protocolVersion;
    return Uint8Array.of(host === this.firmwareVersion ? own : host === own ? this.firmwareVersion : host);
  }

  private queue(bytes: Uint8Array): void {
    this.rx.push(bytes);
    this.rxBytes += bytes.length;
  }

  private log(f: ReceivedFrame): void {
    this.logged++;
    this.received.push(f);
    if (this.received.length > LOG_FRAMES) this.received.splice(0, this.received.length - LOG_FRAMES);
  }

  /** Random bytes on the wire: towards the host (its decoder must survive them) or towards the device. */
  injectGarbage(bytes: number, direction: 'to-host' | 'to-device'): void {
    const junk = Uint8Array.from({ length: bytes }, () => Math.floor(this.random() * 256));
    if (direction === 'to-device') this.queue(junk);
    else this.garbageToHost = this.garbageToHost ? Uint8Array.from([...this.garbageToHost, ...junk]) : junk;
  }

  /** One 1 ms device tick: read encoders, handle at most 4096 received bytes, solve, send. */
  tick(): void {
    if (!this.scripted && this.follow)
      for (let hand = 0; hand < HANDS; hand++) {
        const p = this.follow(hand);
        if (p && p.every(Number.isFinite)) {
          this.grips[hand] = p;
          this.core.placeGrip(hand, p);
        }
      }
    this.nowUs += DEVICE_TICK_US;
    const rx = this.takeRx();
    const out = this.core.stepDevice(this.nowUs >>> 0, rx);
    const frames = this.monitor.feed(out);
    for (const f of frames) if (f.type === MSG.STATE) this.flags = flagsOf(decodePayload('STATE', f.payload));
    const wire = this.firmwareVersion === this.core.protocolVersion ? out : this.reframe(frames);
    const junk = this.garbageToHost;
    this.garbageToHost = undefined;
    const bytes = junk ? Uint8Array.from([...junk, ...wire]) : wire;
    if (bytes.length) this.toHost?.(bytes);
  }

  /** What the mismatched firmware sends: the core's frames, INFO carrying the firmware's version. */
  private reframe(frames: { type: number; seq: number; payload: Uint8Array }[]): Uint8Array {
    const parts = frames.map((f) => {
      const payload =
        f.type === MSG.INFO ? Uint8Array.from(f.payload, (b, i) => (i === 0 ? this.firmwareVersion : b)) : f.payload;
      return this.monitor.encode(f.type, f.seq, payload);
    });
    return Uint8Array.from(parts.flatMap((p) => [...p]));
  }

  private takeRx(): Uint8Array {
    const out = new Uint8Array(Math.min(this.rxBytes, CORE_IO_BYTES));
    let at = 0;
    while (at < out.length) {
      const head = this.rx[0];
      const n = Math.min(head.length, out.length - at);
      out.set(head.subarray(0, n), at);
      at += n;
      if (n === head.length) this.rx.shift();
      else this.rx[0] = head.subarray(n);
    }
    this.rxBytes -= out.length;
    return out;
  }

  /** The 8 wire tensions the motors apply, N. */
  tensions(): number[] {
    return this.core.deviceTensions();
  }

  /** The force the wires put on each grip, device frame, N: Σ tᵢ uᵢ with uᵢ from the grip to its anchor. */
  achievedForces(): Vec3[] {
    const t = this.tensions();
    return this.grips.map((p, hand): Vec3 =>
      this.info.anchors[hand].reduce<Vec3>(
        (f, a, w) => {
          const d = sub(a, p);
          return add(f, scale(d, t[hand * WIRES_PER_HAND + w] / Math.hypot(...d)));
        },
        [0, 0, 0],
      ),
    );
  }
}

function flagsOf(s: MessageFields['STATE'] | undefined): DeviceFlags | undefined {
  if (!s) return undefined;
  const on = (bit: number) => (s.flags & bit) !== 0;
  return {
    armed: on(FLAG.ARMED),
    watchdogTripped: on(FLAG.WATCHDOG_TRIPPED),
    sessionOpen: on(FLAG.SESSION_OPEN),
    configValid: on(FLAG.CONFIG_VALID),
    clamped: [on(FLAG.CLAMPED_H0), on(FLAG.CLAMPED_H1)],
    rxErrors: s.rx_errors,
  };
}

/** The geometry the core was built with, read the way a host would (HELLO → INFO); then a fresh power-up. */
function readGeometry(core: SpidarCore, deviceId: number): MessageFields['INFO'] {
  core.initDevice(deviceId);
  const out = core.stepDevice(0, encodeMessage(core, 'HELLO', 0, { version: core.protocolVersion }));
  const info = core.feed(out).find((f) => f.type === MSG.INFO);
  const fields = info && decodePayload('INFO', info.payload);
  if (!fields) throw new Error('the emulated SPIDAR-H core did not answer HELLO with INFO');
  core.resetHost();
  core.initDevice(deviceId);
  return fields;
}

// Typed wrapper of the SPIDAR-H C core compiled to WebAssembly (public/wasm/spidar_core.wasm, ABI in
// docs/spidar-protocol.md §5). The page uses its host codec and solvers; the emulator uses its device.
// One compiled module, any number of instances: each instance has its own memory, so the driver's codec
// and an emulated device never share state.
import type { Vec3 } from '../../math/vec';
import { CORE_ABI_VERSION, MAX_PAYLOAD_BYTES, WIRES, WIRES_PER_HAND } from './protocol';

/** Where Vite serves the module (it is in public/). */
export const SPIDAR_CORE_URL = `${import.meta.env?.BASE_URL ?? '/'}wasm/spidar_core.wasm`;

/** Bytes per call of the feed and step functions (their static I/O buffers). */
export const CORE_IO_BYTES = 4096;
/** The module's fixed memory: 2 pages, never grown. */
const CORE_MEMORY_BYTES = 2 * 65536;
/** Index in the f32 scratch buffer where solver outputs start. */
const F32_OUT = 32;

interface Exports {
  memory: WebAssembly.Memory;
  spidar_abi_version(): number;
  spidar_protocol_version(): number;
  spidar_dev_rx_buffer(): number;
  spidar_dev_tx_buffer(): number;
  spidar_dev_enc_buffer(): number;
  spidar_dev_tension_buffer(): number;
  spidar_host_in_buffer(): number;
  spidar_host_frames_buffer(): number;
  spidar_host_payload_buffer(): number;
  spidar_host_out_buffer(): number;
  spidar_f32_buffer(): number;
  spidar_host_reset(): void;
  spidar_host_encode(type: number, seq: number, len: number): number;
  spidar_host_feed(len: number): number;
  spidar_host_counters(): number;
  spidar_position_solve(): number;
  spidar_tension_solve(): number;
  spidar_dev_init(deviceId: number): void;
  spidar_dev_counts_from_position(hand: number, x: number, y: number, z: number): void;
  spidar_dev_step(nowUs: number, rxLen: number): number;
}
const EXPORT_NAMES: (keyof Exports)[] = [
  'memory',
  'spidar_abi_version',
  'spidar_protocol_version',
  'spidar_dev_rx_buffer',
  'spidar_dev_tx_buffer',
  'spidar_dev_enc_buffer',
  'spidar_dev_tension_buffer',
  'spidar_host_in_buffer',
  'spidar_host_frames_buffer',
  'spidar_host_payload_buffer',
  'spidar_host_out_buffer',
  'spidar_f32_buffer',
  'spidar_host_reset',
  'spidar_host_encode',
  'spidar_host_feed',
  'spidar_host_counters',
  'spidar_position_solve',
  'spidar_tension_solve',
  'spidar_dev_init',
  'spidar_dev_counts_from_position',
  'spidar_dev_step',
];

/** A decoded frame: type, the sender's seq, and its payload (a copy). */
export interface Frame {
  type: number;
  seq: number;
  payload: Uint8Array;
}

/** The receiver's cumulative counters (§1.5). */
export interface CodecCounters {
  frames: number;
  badCobs: number;
  badCrc: number;
  tooShort: number;
  oversize: number;
}

export interface PositionResult {
  pos: Vec3;
  rmsM: number;
  /** §4.3 status code (0 = ok). */
  status: number;
}

export interface TensionResult {
  tensionsN: number[];
  achievedN: Vec3;
  clamped: boolean;
  fault: boolean;
}

export class CoreError extends Error {}

/** Compile the module's bytes, refusing anything that is not the standalone core of §5. */
export async function compileSpidarCore(bytes: BufferSource): Promise<WebAssembly.Module> {
  const module = await WebAssembly.compile(bytes);
  if (WebAssembly.Module.imports(module).length)
    throw new CoreError('spidar_core.wasm has imports: not the standalone SPIDAR-H core');
  const names = new Set(WebAssembly.Module.exports(module).map((e) => e.name));
  const missing = EXPORT_NAMES.filter((n) => !names.has(n));
  if (missing.length) throw new CoreError(`spidar_core.wasm lacks ${missing.join(', ')}`);
  return module;
}

/** The module as the page fetches it from the dev server or the static build. */
export async function fetchSpidarCore(url = SPIDAR_CORE_URL): Promise<WebAssembly.Module> {
  const res = await fetch(url);
  if (!res.ok) throw new CoreError(`could not fetch ${url}: HTTP ${res.status}`);
  return compileSpidarCore(await res.arrayBuffer());
}

export class SpidarCore {
  private readonly x: Exports;
  private readonly mem: Uint8Array;
  private readonly f32: Float32Array;
  private readonly ptr: {
    devRx: number;
    devTx: number;
    hostIn: number;
    hostFrames: number;
    hostPayload: number;
    hostOut: number;
    counters: number;
  };
  private readonly devEnc: Int32Array;
  private readonly devTension: Float32Array;

  private constructor(instance: WebAssembly.Instance) {
    this.x = instance.exports as unknown as Exports;
    const x = this.x;
    if (x.spidar_abi_version() !== CORE_ABI_VERSION)
      throw new CoreError(
        `spidar_core.wasm has ABI ${x.spidar_abi_version()}; this page needs ABI ${CORE_ABI_VERSION}`,
      );
    if (x.memory.buffer.byteLength !== CORE_MEMORY_BYTES)
      throw new CoreError(
        `spidar_core.wasm memory is ${x.memory.buffer.byteLength} bytes, not the fixed ${CORE_MEMORY_BYTES}`,
      );
    // The memory never grows, so these views stay valid for the instance's life.
    this.mem = new Uint8Array(x.memory.buffer);
    this.f32 = new Float32Array(x.memory.buffer, x.spidar_f32_buffer(), 64);
    this.devEnc = new Int32Array(x.memory.buffer, x.spidar_dev_enc_buffer(), WIRES);
    this.devTension = new Float32Array(x.memory.buffer, x.spidar_dev_tension_buffer(), WIRES);
    this.ptr = {
      devRx: x.spidar_dev_rx_buffer(),
      devTx: x.spidar_dev_tx_buffer(),
      hostIn: x.spidar_host_in_buffer(),
      hostFrames: x.spidar_host_frames_buffer(),
      hostPayload: x.spidar_host_payload_buffer(),
      hostOut: x.spidar_host_out_buffer(),
      counters: x.spidar_host_counters(),
    };
  }

  static async instantiate(module: WebAssembly.Module): Promise<SpidarCore> {
    return new SpidarCore(await WebAssembly.instantiate(module, {}));
  }

  /** The protocol version compiled into the core. */
  get protocolVersion(): number {
    return this.x.spidar_protocol_version();
  }

  // ---- host codec ----

  /** Forget partial frames and zero the counters (on every (re)connection). */
  resetHost(): void {
    this.x.spidar_host_reset();
  }

  /** One frame on the wire (COBS body and 0x00 delimiter). */
  encode(type: number, seq: number, payload: Uint8Array): Uint8Array {
    if (payload.length > MAX_PAYLOAD_BYTES)
      throw new CoreError(`payload of ${payload.length} bytes exceeds ${MAX_PAYLOAD_BYTES}`);
    this.mem.set(payload, this.ptr.hostPayload);
    const n = this.x.spidar_host_encode(type, seq & 0xff, payload.length);
    return this.mem.slice(this.ptr.hostOut, this.ptr.hostOut + n);
  }

  /** Received bytes, any chunking: the frames they complete (partial frames are kept). */
  feed(bytes: Uint8Array): Frame[] {
    const frames: Frame[] = [];
    for (let at = 0; at < bytes.length; at += CORE_IO_BYTES) {
      const chunk = bytes.subarray(at, at + CORE_IO_BYTES);
      this.mem.set(chunk, this.ptr.hostIn);
      const count = this.x.spidar_host_feed(chunk.length);
      const view = new DataView(this.mem.buffer, this.ptr.hostFrames);
      for (let i = 0, off = 0; i < count; i++) {
        const len = view.getUint16(off + 2, true);
        const start = this.ptr.hostFrames + off + 4;
        frames.push({
          type: view.getUint8(off),
          seq: view.getUint8(off + 1),
          payload: this.mem.slice(start, start + len),
        });
        off += 4 + len;
      }
    }
    return frames;
  }

  hostCounters(): CodecCounters {
    const c = new Uint32Array(this.mem.buffer, this.ptr.counters, 5);
    return { frames: c[0], badCobs: c[1], badCrc: c[2], tooShort: c[3], oversize: c[4] };
  }

  // ---- solvers ----

  /** Grip centre from the 4 wire lengths of one hand (§4.3). */
  solvePosition(anchors: readonly Vec3[], lengthsM: readonly number[], gripRadiusM: number): PositionResult {
    const f = this.f32;
    f.set(anchors.flat(), 0);
    f.set(lengthsM, 12);
    f[16] = gripRadiusM;
    const status = this.x.spidar_position_solve();
    return { pos: [f[F32_OUT], f[F32_OUT + 1], f[F32_OUT + 2]], rmsM: f[F32_OUT + 3], status };
  }

  /** Wire tensions for a desired force on one grip (§4.4). */
  solveTension(
    anchors: readonly Vec3[],
    pos: Vec3,
    forceN: Vec3,
    previousN: readonly number[],
    tMinN: number,
    tMaxN: number,
  ): TensionResult {
    const f = this.f32;
    f.set(anchors.flat(), 0);
    f.set(pos, 12);
    f.set(forceN, 15);
    f.set(previousN, 18);
    f[22] = tMinN;
    f[23] = tMaxN;
    const flags = this.x.spidar_tension_solve();
    return {
      tensionsN: Array.from(f.subarray(F32_OUT, F32_OUT + WIRES_PER_HAND)),
      achievedN: [f[F32_OUT + 4], f[F32_OUT + 5], f[F32_OUT + 6]],
      clamped: (flags & 1) !== 0,
      fault: (flags & 2) !== 0,
    };
  }

  // ---- emulated device ----

  /** (Re)start the emulated device with the default geometry; encoders at zero (grips at home). */
  initDevice(deviceId: number): void {
    this.x.spidar_dev_init(deviceId >>> 0);
  }

  /** Set the hand's 4 encoder counts to what a grip centred at p (device frame, m) reads. */
  placeGrip(hand: number, p: Vec3): void {
    this.x.spidar_dev_counts_from_position(hand, p[0], p[1], p[2]);
  }

  encoderCounts(): number[] {
    return Array.from(this.devEnc);
  }

  /** One 1 ms device tick on ≤ 4096 received bytes; the bytes the device sends (a copy). */
  stepDevice(nowUs: number, rx: Uint8Array): Uint8Array {
    if (rx.length > CORE_IO_BYTES)
      throw new CoreError(`a device tick takes at most ${CORE_IO_BYTES} bytes, got ${rx.length}`);
    this.mem.set(rx, this.ptr.devRx);
    const n = this.x.spidar_dev_step(nowUs >>> 0, rx.length);
    return this.mem.slice(this.ptr.devTx, this.ptr.devTx + n);
  }

  /** The 8 wire tensions after the last tick, N. */
  deviceTensions(): number[] {
    return Array.from(this.devTension);
  }
}

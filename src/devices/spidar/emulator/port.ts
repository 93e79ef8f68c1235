// An emulated USB CDC-ACM serial port with Web Serial's semantics: open/close with option checks, one
// readable and one writable that lock to a single reader/writer, bytes delivered in arbitrarily split
// chunks (at most bufferSize each), a buffer overrun as a non-fatal error with a fresh readable, and
// unplug: the streams fail with a NetworkError, `connected` goes false and `disconnect` is fired. A port another
// program holds (`busy`) refuses to open as Chromium's does, with a NetworkError.
// As on a real CDC device the baud rate is checked but does not limit the throughput.
import type { SerialOptions, SerialPortInfo, SerialPortLike } from '../web-serial';

/** The device end of the cable: the emulated device itself, or (in the haptic worker) a channel to its worker. */
export interface DeviceWire {
  fromHost(bytes: Uint8Array): void;
  /** Set while a host has the port open; what the device sends goes here. */
  toHost: ((bytes: Uint8Array) => void) | undefined;
}

/** Bytes waiting unread in the readable beyond which the port reports a buffer overrun. */
const OVERRUN_BYTES = 1 << 20;
const DEFAULT_BUFFER_BYTES = 255;

export class EmulatedSerialPort extends EventTarget implements SerialPortLike {
  plugged = true;
  /** Another program has the port open: open() fails. */
  busy = false;
  /** Calls of open(), failed ones included. */
  opens = 0;
  private opened = false;
  private bufferBytes = DEFAULT_BUFFER_BYTES;
  private readableStream: ReadableStream<Uint8Array> | null = null;
  private writableStream: WritableStream<Uint8Array> | null = null;
  private controller: ReadableStreamDefaultController<Uint8Array> | undefined;
  private writableController: WritableStreamDefaultController | undefined;
  /** Told when the port is plugged back in or unplugged (the events' bubbling to navigator.serial). */
  onPlug: ((type: 'connect' | 'disconnect') => void) | undefined;

  constructor(
    readonly device: DeviceWire,
    private readonly info: SerialPortInfo,
    private readonly random: () => number,
  ) {
    super();
  }

  /** A host has the port open: bytes can flow. */
  get isOpen(): boolean {
    return this.opened;
  }

  get connected(): boolean {
    return this.plugged;
  }

  get readable(): ReadableStream<Uint8Array> | null {
    return this.readableStream;
  }

  get writable(): WritableStream<Uint8Array> | null {
    return this.writableStream;
  }

  getInfo(): SerialPortInfo {
    return { ...this.info };
  }

  open(options: SerialOptions): Promise<void> {
    // As in Web Serial every failure is a rejection: the executor runs at once, as an async body would, and a throw
    // in it rejects the promise.
    return new Promise((resolve) => {
      this.opens++;
      this.openNow(options);
      resolve();
    });
  }

  private openNow(options: SerialOptions): void {
    if (!options || !Number.isInteger(options.baudRate) || options.baudRate <= 0)
      throw new TypeError("Failed to execute 'open' on 'SerialPort': Requested baud rate must be greater than zero.");
    if (options.dataBits !== undefined && options.dataBits !== 7 && options.dataBits !== 8)
      throw new TypeError('Requested number of data bits must be 7 or 8.');
    if (options.stopBits !== undefined && options.stopBits !== 1 && options.stopBits !== 2)
      throw new TypeError('Requested number of stop bits must be 1 or 2.');
    if (options.bufferSize !== undefined && !(options.bufferSize > 0))
      throw new TypeError('Requested buffer size must be greater than zero.');
    if (this.opened) throw new DOMException('The port is already open.', 'InvalidStateError');
    if (!this.plugged || this.busy) throw new DOMException('Failed to open serial port.', 'NetworkError');
    this.opened = true;
    this.bufferBytes = options.bufferSize ?? DEFAULT_BUFFER_BYTES;
    this.makeReadable();
    this.writableStream = new WritableStream<Uint8Array>(
      {
        start: (c) => {
          this.writableController = c;
        },
        write: (chunk) => {
          if (!this.plugged) throw new DOMException('The device has been lost.', 'NetworkError');
          this.device.fromHost(toBytes(chunk));
        },
      },
      new ByteLengthQueuingStrategy({ highWaterMark: this.bufferBytes }),
    );
    this.device.toHost = (bytes) => this.deliver(bytes);
  }

  private makeReadable(): void {
    this.readableStream = new ReadableStream<Uint8Array>(
      {
        start: (c) => {
          this.controller = c;
        },
        cancel: () => {
          this.controller = undefined;
        },
      },
      new ByteLengthQueuingStrategy({ highWaterMark: this.bufferBytes }),
    );
  }

  /** Device bytes, cut at random points into chunks of 1 … bufferSize bytes. */
  private deliver(bytes: Uint8Array): void {
    const c = this.controller;
    if (!c) return;
    if ((c.desiredSize ?? 0) < -OVERRUN_BYTES) {
      c.error(new DOMException('Buffer overrun', 'BufferOverrunError'));
      this.makeReadable();
      return;
    }
    for (let at = 0; at < bytes.length;) {
      const n = 1 + Math.floor(this.random() * this.bufferBytes);
      c.enqueue(bytes.slice(at, at + n));
      at += n;
    }
  }

  async close(): Promise<void> {
    if (this.readableStream?.locked || this.writableStream?.locked)
      throw new TypeError("Failed to execute 'close' on 'SerialPort': Cannot cancel a locked stream");
    if (!this.opened && this.plugged) throw new DOMException('The port is already closed.', 'InvalidStateError');
    await this.readableStream?.cancel().catch(() => undefined);
    await this.writableStream?.close().catch(() => undefined);
    this.shut();
  }

  private shut(): void {
    this.opened = false;
    this.readableStream = null;
    this.writableStream = null;
    this.controller = undefined;
    this.writableController = undefined;
    this.device.toHost = undefined;
  }

  /** Pull the cable: the device keeps running on its own supply, the host loses it. */
  unplug(): void {
    if (!this.plugged) return;
    this.plugged = false;
    const lost = new DOMException('The device has been lost.', 'NetworkError');
    this.controller?.error(lost);
    this.writableController?.error(lost);
    if (this.opened) this.shut();
    this.dispatchEvent(new Event('disconnect'));
    this.onPlug?.('disconnect');
  }

  replug(): void {
    if (this.plugged) return;
    this.plugged = true;
    this.dispatchEvent(new Event('connect'));
    this.onPlug?.('connect');
  }
}

function toBytes(chunk: unknown): Uint8Array {
  if (chunk instanceof Uint8Array) return chunk.slice();
  if (chunk instanceof ArrayBuffer) return new Uint8Array(chunk.slice(0));
  if (ArrayBuffer.isView(chunk))
    return new Uint8Array(chunk.buffer.slice(chunk.byteOffset, chunk.byteOffset + chunk.byteLength));
  throw new TypeError('The provided value is not of type (ArrayBuffer or ArrayBufferView)');
}

// One open Web Serial port: the read loop (Web Serial's pattern: a non-fatal error such as a framing or
// parity error hands out a new readable, a NetworkError means the device is gone), writes with the FORCE
// stream coalesced under back-pressure (only the newest FORCE is worth sending), and an orderly close.
import { isNetworkError, type SerialOptions, type SerialPortLike } from './web-serial';

export interface LinkHandlers {
  data(bytes: Uint8Array): void;
  /** The port is gone (unplugged, or closed under us); called once. */
  lost(why: string): void;
}

export class SerialLink {
  /** Droppable frames replaced by a newer one before the port could take them. */
  dropped = 0;
  /** Non-fatal read errors (framing, parity, overrun, break). */
  readErrors = 0;
  private closing = false;
  private gone = false;
  private reader: ReadableStreamDefaultReader<Uint8Array> | undefined;
  private readonly readDone: Promise<void>;
  private newest: Uint8Array | undefined;

  private constructor(
    private readonly port: SerialPortLike,
    private readonly writer: WritableStreamDefaultWriter<Uint8Array>,
    private readonly handlers: LinkHandlers,
  ) {
    this.readDone = this.readLoop();
  }

  /** Open the port; a failure is thrown as a sentence the page can show. */
  static async open(port: SerialPortLike, options: SerialOptions, handlers: LinkHandlers): Promise<SerialLink> {
    try {
      await port.open(options);
    } catch (e) {
      const why = (e as Error).message;
      throw new Error(`The serial port could not be opened (${why}). Is another program or tab using it?`);
    }
    if (!port.writable || !port.readable) throw new Error('The serial port opened without streams.');
    return new SerialLink(port, port.writable.getWriter(), handlers);
  }

  private reportLost(why: string): void {
    if (this.gone || this.closing) return;
    this.gone = true;
    this.handlers.lost(why);
  }

  private async readLoop(): Promise<void> {
    let failed: ReadableStream<Uint8Array> | undefined;
    while (!this.closing && !this.gone && this.port.readable) {
      // After a non-fatal error Web Serial hands out a fresh readable; the same one again would spin.
      if (this.port.readable === failed) return this.reportLost('the serial port keeps failing');
      const stream = this.port.readable;
      const reader = stream.getReader();
      this.reader = reader;
      try {
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          if (value?.length) this.handlers.data(value);
        }
      } catch (e) {
        if (isNetworkError(e)) this.reportLost('the SPIDAR-H was unplugged or lost');
        else {
          this.readErrors++;
          failed = stream;
        }
      } finally {
        reader.releaseLock();
        this.reader = undefined;
      }
    }
    this.reportLost('the serial port closed');
  }

  /** Send a frame. A droppable one (FORCE, PING) waits while the port is busy and is replaced by a newer one. */
  write(bytes: Uint8Array, droppable: boolean): void {
    if (this.closing || this.gone) return;
    if (!droppable) {
      // A control frame (e.g. DISARM) supersedes a waiting FORCE: the session sends a fresh one if it may.
      this.newest = undefined;
      this.put(bytes);
    } else if ((this.writer.desiredSize ?? 1) > 0 && !this.newest) this.put(bytes);
    else {
      if (this.newest) this.dropped++;
      this.newest = bytes;
      this.writer.ready.then(
        () => this.flushNewest(),
        () => undefined,
      );
    }
  }

  private flushNewest(): void {
    const bytes = this.newest;
    this.newest = undefined;
    if (bytes && !this.closing && !this.gone) this.put(bytes);
  }

  private put(bytes: Uint8Array): void {
    this.writer
      .write(bytes)
      .catch((e: unknown) =>
        this.reportLost(
          isNetworkError(e) ? 'the SPIDAR-H was unplugged or lost' : `writing failed: ${(e as Error).message}`,
        ),
      );
  }

  /** Flush what was written (e.g. the last DISARM), then release the streams and close the port. */
  async close(): Promise<void> {
    this.closing = true;
    this.newest = undefined;
    await this.reader?.cancel().catch(() => undefined);
    await this.readDone;
    await this.writer.close().catch(() => undefined);
    this.writer.releaseLock();
    await this.port.close().catch(() => undefined);
  }
}

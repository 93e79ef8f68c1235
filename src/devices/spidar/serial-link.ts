// One open Web Serial port: the read loop (Web Serial's pattern: a non-fatal error such as a framing or
// parity error hands out a new readable, a NetworkError means the device is gone), writes with the FORCE
// stream coalesced under back-pressure (only the newest FORCE is worth sending), and an orderly close.
import { defineCatalog, fill } from '../../i18n/catalog';
import type { Label } from '../../schema/param';
import { LabelledError } from './labels';
import { isNetworkError, type SerialOptions, type SerialPortLike } from './web-serial';

export interface LinkHandlers {
  data(bytes: Uint8Array): void;
  /** The port is gone (unplugged, or closed under us); called once. */
  lost(why: Label): void;
}

/** A port that would not open; `retryable` unless the options themselves were refused (trying again cannot help). */
export class OpenError extends LabelledError {
  constructor(
    label: Label,
    readonly retryable: boolean,
  ) {
    super(label);
  }
}

// The browser's own error message ({why}) is English in both languages.
const SERIAL_TEXT = defineCatalog('spidar serial link', {
  unplugged: { en: 'the SPIDAR-H was unplugged or lost', ja: 'SPIDAR-H が抜かれたか、見失われました' },
  settingsRefused: {
    en: 'The serial port refused its settings ({why}).',
    ja: 'シリアルポートが設定を受け付けませんでした（{why}）。',
  },
  stillOpen: {
    en: 'The serial port is still open from the last connection ({why}).',
    ja: 'シリアルポートが前回の接続で開いたままです（{why}）。',
  },
  notOpened: {
    en: 'The serial port could not be opened ({why}); another program or tab may be using it.',
    ja: 'シリアルポートを開けませんでした（{why}）。別のプログラムかタブが使っているかもしれません。',
  },
  noStreams: {
    en: 'The serial port opened without streams.',
    ja: 'シリアルポートは開きましたが、ストリームがありません。',
  },
  keepsFailing: { en: 'the serial port keeps failing', ja: 'シリアルポートがエラーを繰り返しています' },
  closed: { en: 'the serial port closed', ja: 'シリアルポートが閉じられました' },
  writeFailed: { en: 'writing failed: {why}', ja: '書き込みに失敗しました：{why}' },
});

/** Why an open failed, in words that do not guess wrong: "in use" only for what can mean that. */
function openError(e: unknown): OpenError {
  const name = e instanceof DOMException || e instanceof Error ? e.name : '';
  const why = e instanceof Error ? e.message : String(e);
  if (name === 'TypeError') return new OpenError(fill(SERIAL_TEXT.settingsRefused, { why }), false);
  if (name === 'InvalidStateError') return new OpenError(fill(SERIAL_TEXT.stillOpen, { why }), true);
  return new OpenError(fill(SERIAL_TEXT.notOpened, { why }), true);
}

export class SerialLink {
  /** Droppable frames replaced by a newer one before the port could take them. */
  dropped = 0;
  /** Non-fatal read errors (framing, parity, overrun, break). */
  readErrors = 0;
  private closing = false;
  private closed: Promise<void> | undefined;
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

  /** Open the port; a failure is thrown as an OpenError, a sentence the page can show. */
  static async open(port: SerialPortLike, options: SerialOptions, handlers: LinkHandlers): Promise<SerialLink> {
    try {
      await port.open(options);
    } catch (e) {
      throw openError(e);
    }
    if (!port.writable || !port.readable) throw new OpenError(SERIAL_TEXT.noStreams, true);
    return new SerialLink(port, port.writable.getWriter(), handlers);
  }

  private reportLost(why: Label): void {
    if (this.gone || this.closing) return;
    this.gone = true;
    this.handlers.lost(why);
  }

  private async readLoop(): Promise<void> {
    let failed: ReadableStream<Uint8Array> | undefined;
    while (!this.closing && !this.gone && this.port.readable) {
      // After a non-fatal error Web Serial hands out a fresh readable; the same one again would spin.
      if (this.port.readable === failed) return this.reportLost(SERIAL_TEXT.keepsFailing);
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
        if (isNetworkError(e)) this.reportLost(SERIAL_TEXT.unplugged);
        else {
          this.readErrors++;
          failed = stream;
        }
      } finally {
        reader.releaseLock();
        this.reader = undefined;
      }
    }
    this.reportLost(SERIAL_TEXT.closed);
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
    this.writer.write(bytes).catch((e: unknown) => {
      const why = e instanceof Error ? e.message : String(e);
      this.reportLost(isNetworkError(e) ? SERIAL_TEXT.unplugged : fill(SERIAL_TEXT.writeFailed, { why }));
    });
  }

  /** Flush what was written (e.g. the last DISARM), then release the streams and close the port; once. */
  close(): Promise<void> {
    this.closed ??= this.closeNow();
    return this.closed;
  }

  private async closeNow(): Promise<void> {
    this.closing = true;
    this.newest = undefined;
    await this.reader?.cancel().catch(() => undefined);
    await this.readDone;
    await this.writer.close().catch(() => undefined);
    this.writer.releaseLock();
    await this.port.close().catch(() => undefined);
  }
}

// The part of the Web Serial API (WICG) the driver uses; TypeScript's DOM library does not declare it. The
// browser's navigator.serial and the emulator's fake both satisfy these shapes.
import { defineCatalog, fill } from '../../i18n/catalog';
import { LabelledError } from './labels';

export interface SerialPortInfo {
  usbVendorId?: number;
  usbProductId?: number;
}

export interface SerialPortFilter {
  usbVendorId?: number;
  usbProductId?: number;
}

export interface SerialOptions {
  baudRate: number;
  dataBits?: 7 | 8;
  stopBits?: 1 | 2;
  parity?: 'none' | 'even' | 'odd';
  bufferSize?: number;
  flowControl?: 'none' | 'hardware';
}

export interface SerialPortLike extends EventTarget {
  readonly readable: ReadableStream<Uint8Array> | null;
  readonly writable: WritableStream<Uint8Array> | null;
  /** Chrome 103+; undefined in older browsers. */
  readonly connected?: boolean;
  open(options: SerialOptions): Promise<void>;
  close(): Promise<void>;
  getInfo(): SerialPortInfo;
}

export interface SerialLike extends EventTarget {
  requestPort(options?: { filters?: SerialPortFilter[] }): Promise<SerialPortLike>;
  getPorts(): Promise<SerialPortLike[]>;
}

/** navigator.serial, if this browser has Web Serial (Chromium, secure context). */
export function browserSerial(): SerialLike | undefined {
  return (navigator as Navigator & { serial?: SerialLike }).serial;
}

/** Does a port pass the filters (none = any port)? */
export function portMatches(info: SerialPortInfo, filters: readonly SerialPortFilter[]): boolean {
  if (!filters.length) return true;
  return filters.some(
    (f) =>
      (f.usbVendorId === undefined || f.usbVendorId === info.usbVendorId) &&
      (f.usbProductId === undefined || f.usbProductId === info.usbProductId),
  );
}

const WEB_SERIAL_TEXT = defineCatalog('spidar web serial', {
  notAFilter: {
    en: '"{entry}" is not a USB filter (hex vendor id, optionally :product id, e.g. 0483:5740)',
    ja: '"{entry}" は USB フィルタではありません（16 進のベンダー ID、必要ならコロンと製品 ID。例 0483:5740）',
  },
});

/** USB filters from text such as "0483:5740, 2e8a" (hex vendor[:product], comma separated); throws on a bad entry. */
export function parseUsbFilters(text: string): SerialPortFilter[] {
  const entries = text
    .split(',')
    .map((s) => s.trim())
    .filter(Boolean);
  return entries.map((e) => {
    const m = /^(?:0x)?([0-9a-f]{1,4})(?::(?:0x)?([0-9a-f]{1,4}))?$/i.exec(e);
    if (!m) throw new LabelledError(fill(WEB_SERIAL_TEXT.notAFilter, { entry: e }));
    return m[2] === undefined
      ? { usbVendorId: parseInt(m[1], 16) }
      : { usbVendorId: parseInt(m[1], 16), usbProductId: parseInt(m[2], 16) };
  });
}

export const isNetworkError = (e: unknown): boolean => e instanceof DOMException && e.name === 'NetworkError';

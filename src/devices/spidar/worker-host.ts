// The parts of the haptic worker (src/workers/spidar-host.worker.ts) that are not the worker's own wiring: the
// cable to the emulated device's worker, the serial whose requestPort hands over the port the page's click granted,
// the calibration store's storage whose writes the page makes, and the page's latest haptic input with its age.
import type { CalibrationStorage } from './calibration';
import type { ContactForce } from './haptic-force';
import type { DeviceWire } from './emulator/port';
import type { CableChunk } from './emulator/real-time';
import { staleForceScale } from './stale-force';
import { portMatches, type SerialLike, type SerialPortFilter, type SerialPortLike } from './web-serial';
import type { ErrorInfo, Grant } from './worker-protocol';

/**
 * The serial bytes over a MessagePort to the emulated device's worker (the device end: spidar-device.worker.ts),
 * host to device stamped with the time they were sent.
 */
export class CableWire implements DeviceWire {
  toHost: ((bytes: Uint8Array) => void) | undefined;

  constructor(private readonly cable: MessagePort) {
    cable.onmessage = (e: MessageEvent<Uint8Array>) => this.toHost?.(e.data);
  }

  fromHost(bytes: Uint8Array): void {
    const chunk: CableChunk = { atMs: performance.timeOrigin + performance.now(), bytes };
    this.cable.postMessage(chunk, [bytes.buffer]);
  }
}

/**
 * The worker's navigator.serial. Its requestPort hands over the port the page's Connect was granted (found with
 * getPorts by its USB ids), or fails as the page's chooser did; with no grant (the emulated port) it asks the inner
 * serial itself.
 */
export class GrantedSerial extends EventTarget implements SerialLike {
  grant: Grant | undefined;

  constructor(private readonly inner: SerialLike) {
    super();
    for (const type of ['connect', 'disconnect'])
      inner.addEventListener(type, () => this.dispatchEvent(new Event(type)));
  }

  async requestPort(options?: { filters?: SerialPortFilter[] }): Promise<SerialPortLike> {
    const g = this.grant;
    this.grant = undefined;
    if (!g) return this.inner.requestPort(options);
    if ('error' in g) throw new DOMException(g.error.message, g.error.name);
    const port = (await this.inner.getPorts()).find((p) => portMatches(p.getInfo(), [g.info]));
    if (!port) throw new DOMException('No port selected by the user.', 'NotFoundError');
    return port;
  }

  getPorts(): Promise<SerialPortLike[]> {
    return this.inner.getPorts();
  }
}

/**
 * The calibration store's storage in the worker, which has no localStorage: the page's entries handed over at
 * start, and writes the page makes. A write is kept (and its promise resolves) only once the page says its
 * localStorage took it; it rejects with the page's error otherwise (quota), so a calibration is applied only
 * when saved, and a later connection in this worker never reads one that was not.
 */
export class PageStorage implements CalibrationStorage {
  private readonly entries: Map<string, string>;
  private readonly writes = new Map<number, { key: string; value: string; resolve(): void; reject(e: Error): void }>();
  private nextId = 0;

  /** `write` asks the page to store an entry; the page's answer comes to `answered` with the same id. */
  constructor(
    entries: Record<string, string>,
    private readonly write: (id: number, key: string, value: string) => void,
  ) {
    this.entries = new Map(Object.entries(entries));
  }

  getItem(key: string): string | null {
    return this.entries.get(key) ?? null;
  }

  setItem(key: string, value: string): Promise<void> {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.writes.set(id, { key, value, resolve, reject });
      this.write(id, key, value);
    });
  }

  /** The page stored write `id`, or its localStorage threw `error`. */
  answered(id: number, error: ErrorInfo | undefined): void {
    const w = this.writes.get(id);
    if (!w) return;
    this.writes.delete(id);
    if (error) return w.reject(new DOMException(error.message, error.name));
    this.entries.set(w.key, w.value);
    w.resolve();
  }
}

/** The page's latest contacts (posted after its Sim α steps) and when they came: the FORCE stream's input. */
export class HapticInput {
  contacts: readonly ContactForce[] = [];
  private atMs = -Infinity;

  set(contacts: readonly ContactForce[], nowMs: number): void {
    this.contacts = contacts;
    this.atMs = nowMs;
  }

  /** How much of the force from these contacts may still be sent at nowMs (stale-force.ts). */
  scale(nowMs: number): number {
    return staleForceScale(nowMs - this.atMs);
  }
}

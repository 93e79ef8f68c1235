// The page's side of the haptic worker (real time): the same surface as SpidarHost for the page, the loop and
// rvh.spidar, answered from the status the worker posts (every STATUS_PERIOD_MS and on every change), with Sim α's
// latest contacts posted to it once per batch of steps. The Connect click's requestPort runs here (the user
// gesture); the worker finds the granted port by its USB ids.
import type { Side } from '../../body/roles';
import { fill } from '../../i18n/catalog';
import type { HandTarget, InputSource } from '../../input/source';
import type { Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import { calibrationJson, CalibrationError, worldToGrip, type Calibration } from './calibration';
import type { RemoteEmulator } from './emulator/remote';
import type { ContactForce } from './haptic-force';
import type { HostStatus, SpidarHostApi, SpidarHostSettings } from './host';
import { HOST_TEXT } from './host-messages';
import { LabelledError } from './labels';
import { HAND_INDEX } from './protocol';
import { parseUsbFilters, type SerialLike, type SerialPortFilter } from './web-serial';
import type { ErrorInfo, Grant, HostCall, HostMirror, HostToPage, PageToHost } from './worker-protocol';

export interface RemoteHostOptions {
  /** The page's navigator.serial (requestPort needs the page's user gesture); undefined without Web Serial. */
  serial: SerialLike | undefined;
  /** device=emulated: the emulated device's worker. */
  emulator: RemoteEmulator | undefined;
  /** Starts the haptic worker (workers/spawn.ts). */
  spawn: () => Worker;
  module: () => Promise<WebAssembly.Module>;
  settings: () => SpidarHostSettings;
  storage: Storage | undefined;
  guardHands: () => Record<Side, Vec3>;
  notify(text: Label, level: 'info' | 'error'): void;
  live(live: boolean, message: Label): void;
  changed(): void;
}

/** The localStorage entries of the SPIDAR-H (its calibrations), handed to the worker. */
const STORED_PREFIX = 'rvh.spidar.';

export class RemoteSpidarHost implements SpidarHostApi {
  readonly source: InputSource;
  private readonly worker: Worker;
  private mirror: HostMirror | undefined;
  private ready: Promise<void> | undefined;
  private readonly replies = new Map<number, { resolve(v: unknown): void; reject(e: Error): void }>();
  private nextId = 0;
  private contacts: ContactForce[] | undefined;

  constructor(private readonly o: RemoteHostOptions) {
    this.worker = o.spawn();
    this.worker.onmessage = (e: MessageEvent<HostToPage>) => this.onMessage(e.data);
    this.worker.onerror = (e) => o.notify(fill(HOST_TEXT.workerFailed, { why: e.message }), 'error');
    this.source = {
      name: 'SPIDAR-H',
      handTarget: (hand: Side): HandTarget | undefined => this.mirror?.targets[hand],
    };
    const openCount = () => this.mirror?.openCount ?? 0;
    o.emulator?.attach({
      call: (c) => void this.call(c).catch(() => undefined),
      get openCount() {
        return openCount();
      },
    });
  }

  get available(): boolean {
    return this.o.serial !== undefined || this.o.emulator !== undefined;
  }

  get engaged(): boolean {
    return this.mirror?.engaged ?? false;
  }

  get live(): boolean {
    return this.mirror?.live ?? false;
  }

  get active(): boolean {
    return this.mirror?.active ?? false;
  }

  private post(m: PageToHost, transfer: Transferable[] = []): void {
    this.worker.postMessage(m, transfer);
  }

  private onMessage(m: HostToPage): void {
    if (m.type === 'mirror') {
      const before = this.mirror;
      this.mirror = m.mirror;
      // The buttons follow these; the HUD reads status() as it draws.
      if (
        before?.active !== m.mirror.active ||
        before.live !== m.mirror.live ||
        before.status.link !== m.mirror.status.link
      )
        this.o.changed();
    } else if (m.type === 'notify') this.o.notify(m.text, m.level);
    else if (m.type === 'live') this.o.live(m.live, m.message);
    else if (m.type === 'store') this.store(m.id, m.key, m.value);
    else {
      const r = this.replies.get(m.id);
      this.replies.delete(m.id);
      if (m.ok) r?.resolve(m.value);
      else r?.reject(m.calibration ? new CalibrationError(m.error) : new LabelledError(m.error));
    }
  }

  /**
   * The worker's calibration store asks to keep an entry in localStorage; the answer goes back, and the worker
   * applies the calibration only once it is stored. A refusal (quota) is said by whoever asked for the calibration
   * (Calibrate, Import), as under the manual clock.
   */
  private store(id: number, key: string, value: string): void {
    let error: ErrorInfo | undefined;
    try {
      this.o.storage?.setItem(key, value);
    } catch (e) {
      const err = e instanceof Error ? e : new Error(String(e));
      error = { name: err.name, message: err.message };
    }
    this.post({ type: 'stored', id, error });
  }

  private call(call: HostCall): Promise<unknown> {
    const id = this.nextId++;
    return (this.ready ?? Promise.reject(new Error('the SPIDAR-H host has not started'))).then(
      () =>
        new Promise((resolve, reject) => {
          this.replies.set(id, { resolve, reject });
          this.post({ type: 'call', id, call });
        }),
    );
  }

  start(): void {
    this.ready = this.o.module().then((module) => {
      const stored: Record<string, string> = {};
      const s = this.o.storage;
      for (let i = 0; s && i < s.length; i++) {
        const key = s.key(i);
        const value = key?.startsWith(STORED_PREFIX) ? s.getItem(key) : null;
        if (key && value !== null) stored[key] = value;
      }
      const emu = this.o.emulator;
      this.post(
        {
          type: 'init',
          module,
          settings: this.o.settings(),
          guard: this.o.guardHands(),
          stored,
          visible: document.visibilityState !== 'hidden',
          emulated: emu && { cable: emu.cable, info: emu.info, seed: emu.seed },
        },
        emu ? [emu.cable] : [],
      );
    });
    this.ready.catch((e: unknown) => this.o.notify(fill(HOST_TEXT.coreFailed, { why: String(e) }), 'error'));
  }

  /** The Connect button: the chooser runs here, in the click; the worker then opens the port it granted. */
  async requestConnect(): Promise<void> {
    await this.call({ op: 'connect', grant: await this.grant() });
  }

  private async grant(): Promise<Grant | undefined> {
    const activation = navigator.userActivation as UserActivation | undefined;
    if (this.o.emulator)
      // The emulated port needs a user gesture too, as Web Serial's chooser does.
      return activation && !activation.isActive
        ? { error: { name: 'SecurityError', message: 'Must be handling a user gesture to show a permission request.' } }
        : undefined;
    if (!this.o.serial) return undefined;
    try {
      const port = await this.o.serial.requestPort({ filters: this.filters() });
      return { info: port.getInfo() };
    } catch (e) {
      const err = e instanceof Error ? e : new Error(String(e));
      return { error: { name: err.name, message: err.message } };
    }
  }

  /** The worker says what is wrong with bad filters; the chooser then shows every port. */
  private filters(): SerialPortFilter[] {
    try {
      return parseUsbFilters(this.o.settings().usbFilters);
    } catch {
      return [];
    }
  }

  async disconnect(): Promise<void> {
    await this.call({ op: 'disconnect' });
  }

  /** Sim α's steps: the latest contacts go to the worker once the batch of steps in this task is over. */
  afterStep(_dtMs: number, contacts: readonly ContactForce[]): void {
    const pending = this.contacts === undefined;
    this.contacts = contacts.map((c) => ({ avatarRole: c.avatarRole, forceOnAvatarN: [...c.forceOnAvatarN] }));
    if (!pending) return;
    queueMicrotask(() => {
      const latest = this.contacts ?? [];
      this.contacts = undefined;
      this.post({ type: 'force', contacts: latest, guard: this.o.guardHands() });
    });
  }

  setVisible(visible: boolean): void {
    this.post({ type: 'visible', visible });
  }

  settingsChanged(): void {
    this.post({ type: 'settings', settings: this.o.settings() });
  }

  async calibrate(): Promise<Calibration> {
    return (await this.call({ op: 'calibrate' })) as Calibration;
  }

  calibration(): Calibration | undefined {
    return this.mirror?.calibration;
  }

  exportCalibration(): string | undefined {
    const cal = this.mirror?.calibration;
    return cal && calibrationJson(cal);
  }

  async importCalibration(json: unknown): Promise<Calibration> {
    return (await this.call({ op: 'importCalibration', json })) as Calibration;
  }

  worldToGrip(side: Side, pWorld: Vec3): Vec3 | undefined {
    const cal = this.mirror?.calibration;
    return cal && worldToGrip(cal, HAND_INDEX[side], pWorld, this.o.guardHands()[side]);
  }

  status(): HostStatus {
    return this.mirror?.status ?? { available: this.available, link: 'disconnected' };
  }
}

// The page's side of the emulated SPIDAR-H running in its own worker (device=emulated in real time): rvh.spidar's
// emulator hooks, answered from the record the device worker posts every MIRROR_PERIOD_MS (so they stay
// synchronous, as in the page) and sent there as messages. The port (unplug, busy, opens) lives in the haptic
// worker, which these hooks reach through attach().
import type { Side } from '../../../body/roles';
import type { Vec3 } from '../../../math/vec';
import type { SpidarEmulatorApi } from '../api';
import { HAND_INDEX } from '../protocol';
import type { HostCall, DeviceMirror, DeviceToPage, PageToDevice } from '../worker-protocol';
import { MIRROR_PERIOD_MS } from '../worker-protocol';
import type { DeviceFlags, ReceivedFrame } from './device';
import { EMULATED_DEVICE_ID, EMULATED_USB, forceFrames, type ForceFrame } from './emulator';

/** Frames kept in the page's copy of the received log (as the device keeps). */
const LOG_FRAMES = 50_000;

export interface RemotePort {
  call(c: HostCall): void;
  readonly openCount: number;
}

export class RemoteEmulator implements SpidarEmulatorApi {
  readonly info = { ...EMULATED_USB };
  private mirror: Omit<DeviceMirror, 'frames'> = {
    deviceTimeMs: 0,
    grips: [],
    flags: undefined,
    tensions: [],
    achieved: [],
  };
  private readonly log: ReceivedFrame[] = [];
  private port: RemotePort | undefined;
  private readonly advances = new Map<number, () => void>();
  private nextId = 0;
  private followTimer: ReturnType<typeof setInterval> | undefined;

  private constructor(
    private readonly worker: Worker,
    /** The haptic worker's end of the cable. */
    readonly cable: MessagePort,
    readonly seed: number,
    private readonly homes: Vec3[],
  ) {
    this.mirror.grips = homes.map((h) => [...h]);
    worker.onmessage = (e: MessageEvent<DeviceToPage>) => this.onMessage(e.data);
  }

  /** spawn: starts the device's worker (workers/spawn.ts). */
  static async create(module: WebAssembly.Module, seed: number, spawn: () => Worker): Promise<RemoteEmulator> {
    const worker = spawn();
    const channel = new MessageChannel();
    const init: PageToDevice = {
      type: 'init',
      module,
      seed,
      deviceId: EMULATED_DEVICE_ID,
      cable: channel.port1,
      pageOriginMs: performance.timeOrigin,
    };
    const home = await new Promise<Vec3[]>((resolve, reject) => {
      worker.onmessage = (e: MessageEvent<DeviceToPage>) => {
        if (e.data.type === 'ready') resolve(e.data.home);
      };
      worker.onerror = (e) => reject(new Error(`the emulated SPIDAR-H's worker failed: ${e.message}`));
      worker.postMessage(init, [channel.port1]);
    });
    return new RemoteEmulator(worker, channel.port2, seed, home);
  }

  /** The haptic worker's port: unplug, replug, busy and the open count go there. */
  attach(port: RemotePort): void {
    this.port = port;
  }

  private post(m: PageToDevice): void {
    this.worker.postMessage(m);
  }

  private onMessage(m: DeviceToPage): void {
    if (m.type === 'mirror') {
      const { frames, ...rest } = m.mirror;
      this.mirror = rest;
      this.log.push(...frames);
      if (this.log.length > LOG_FRAMES) this.log.splice(0, this.log.length - LOG_FRAMES);
    } else if (m.type === 'advanced') {
      this.advances.get(m.id)?.();
      this.advances.delete(m.id);
    }
  }

  /** For demos: the grips follow where these say (device frame) until a script moves them. */
  followHands(target: (side: Side) => Vec3 | undefined): void {
    if (this.followTimer) clearInterval(this.followTimer);
    this.followTimer = setInterval(() => {
      this.post({ type: 'follow', grips: [target('right'), target('left')] });
    }, MIRROR_PERIOD_MS);
  }

  moveGrip(side: Side, p: Vec3): void {
    this.mirror.grips[HAND_INDEX[side]] = [...p];
    this.post({ type: 'moveGrip', hand: HAND_INDEX[side], p: [...p] });
  }

  grip(side: Side): Vec3 {
    return [...this.mirror.grips[HAND_INDEX[side]]];
  }

  home(side: Side): Vec3 {
    return [...this.homes[HAND_INDEX[side]]];
  }

  unplug(): void {
    this.port?.call({ op: 'unplug' });
  }

  replug(): void {
    this.port?.call({ op: 'replug' });
  }

  setPortBusy(busy: boolean): void {
    this.port?.call({ op: 'setPortBusy', busy });
  }

  get openCount(): number {
    return this.port?.openCount ?? 0;
  }

  injectGarbage(bytes: number, direction: 'to-host' | 'to-device' = 'to-host'): void {
    this.post({ type: 'garbage', bytes, direction });
  }

  setFirmwareVersion(version: number): void {
    this.post({ type: 'firmware', version });
  }

  received(): ReceivedFrame[] {
    return this.log.map((f) => ({ ...f }));
  }

  forces(): ForceFrame[] {
    return forceFrames(this.log);
  }

  tensions(): number[] {
    return [...this.mirror.tensions];
  }

  achievedForces(): Record<Side, Vec3> {
    const f = this.mirror.achieved;
    return { right: f[HAND_INDEX.right] ?? [0, 0, 0], left: f[HAND_INDEX.left] ?? [0, 0, 0] };
  }

  flags(): DeviceFlags | undefined {
    return this.mirror.flags && { ...this.mirror.flags };
  }

  /** Tick the device ms times at once (on top of real time); resolves when it has, and its record is here. */
  advance(ms: number): Promise<void> {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.advances.set(id, resolve);
      this.post({ type: 'advance', id, ms });
    });
  }

  get deviceTimeMs(): number {
    return this.mirror.deviceTimeMs;
  }
}

// The page's SPIDAR-H: the host on Web Serial (or the emulated device), its buttons, the switch between it and the
// mouse, and what each Sim α step owes it. Real time: the host runs in the haptic worker, off the frame loop, and
// hears the contacts of the steps while it is engaged; manual clock: the host is here, its clock is the simulated
// time stepped, and an emulated device ticks in lockstep (settling its bytes only while a host uses the port).
import type { Side } from '../body/roles';
import { spidarApi, type SpidarApi } from '../devices/spidar/api';
import { fetchSpidarCore } from '../devices/spidar/core';
import { SpidarEmulator } from '../devices/spidar/emulator/emulator';
import { RemoteEmulator } from '../devices/spidar/emulator/remote';
import { SpidarHost, type SpidarHostApi } from '../devices/spidar/host';
import { wireSpidarControls } from '../devices/spidar/page';
import { RemoteSpidarHost } from '../devices/spidar/remote-host';
import { browserSerial } from '../devices/spidar/web-serial';
import type { SimAlpha } from '../game/sim-alpha';
import type { Label } from '../i18n/lang';
import type { Vec3 } from '../math/vec';
import { spidarSettingsOf, type Settings } from '../settings/settings';
import { notify } from '../ui/messages';
import { spawnSpidarDevice, spawnSpidarHost } from '../workers/spawn';

export type PageEmulator = SpidarEmulator | RemoteEmulator;

/** device=emulated: the emulated device, in the page under the manual clock (in lockstep), else in its own worker. */
export async function createEmulator(manualClock: boolean, seed: number): Promise<PageEmulator> {
  const core = await fetchSpidarCore();
  if (!manualClock) return RemoteEmulator.create(core, seed, spawnSpidarDevice);
  const emulator = await SpidarEmulator.create(core, { clock: 'manual', seed });
  emulator.installAsNavigatorSerial(navigator);
  return emulator;
}

export interface SpidarParts {
  manualClock: boolean;
  emulator: PageEmulator | undefined;
  settings: () => Settings;
  alpha: () => SimAlpha;
  /** Where the mouse puts each hand now, world (a demo without a device: the emulated grips follow it). */
  mouseHand: (side: Side) => Vec3 | undefined;
  /** The avatar's hands can (true) or can no longer (false) follow the grips. */
  live: (live: boolean) => void;
}

export class SpidarWiring {
  readonly host: SpidarHostApi;
  /** Manual clock: the host in the page. */
  private readonly pageHost: SpidarHost | undefined;
  readonly api: SpidarApi;
  /** Manual clock: the simulated time stepped, the host's clock, ms. */
  private steppedMs = 0;
  private readonly refresh: () => void;

  constructor(private readonly p: SpidarParts) {
    const parts = {
      module: () => fetchSpidarCore(),
      settings: () => spidarSettingsOf(p.settings()),
      storage: localStorage,
      guardHands: () => p.alpha().guardHands.avatar,
      notify,
      live: (live: boolean, why: Label) => {
        p.live(live);
        notify(why, live ? 'info' : 'error');
        this.refresh();
      },
      changed: () => this.refresh(),
    };
    const remote = p.emulator instanceof RemoteEmulator ? p.emulator : undefined;
    this.pageHost = p.manualClock
      ? new SpidarHost({ ...parts, serial: browserSerial(), clock: () => this.steppedMs })
      : undefined;
    this.host =
      this.pageHost ??
      new RemoteSpidarHost({ ...parts, serial: browserSerial(), emulator: remote, spawn: spawnSpidarHost });
    this.api = spidarApi(this.host, p.emulator);
    p.emulator?.followHands((side) => {
      const pos = p.mouseHand(side);
      return pos && this.host.worldToGrip(side, pos);
    });
    const el = (id: string) => document.getElementById(id);
    this.refresh = wireSpidarControls(
      this.host,
      {
        connect: el('spidar-connect') as HTMLButtonElement,
        calibration: el('spidar-calibration') as HTMLElement,
        calibrate: el('spidar-calibrate') as HTMLButtonElement,
        exportButton: el('spidar-export') as HTMLButtonElement,
        importInput: el('spidar-import') as HTMLInputElement,
      },
      document,
      notify,
    );
    this.refresh();
  }

  /**
   * After each Sim α step: its contacts feed the FORCE stream (real time: while engaged); under the manual clock the
   * host's clock moves on and an emulated device ticks (the promise: its bytes settling while a host uses the port).
   */
  afterStep(alpha: SimAlpha): Promise<void> | undefined {
    const dtMs = alpha.timestep * 1000;
    if (!this.p.manualClock) {
      if (this.host.engaged) this.host.afterStep(dtMs, alpha.contacts);
      return undefined;
    }
    this.steppedMs += dtMs;
    this.host.afterStep(dtMs, alpha.contacts);
    const emulator = this.p.emulator;
    if (!(emulator instanceof SpidarEmulator)) return undefined;
    // Only a host that is connecting, connected or retrying has work in flight to settle.
    if (this.pageHost?.busy || emulator.portOpen) return emulator.advance(dtMs);
    emulator.tickFor(dtMs);
    return undefined;
  }
}

// For the unit tests: a SpidarHost wired to an emulated SPIDAR-H (the C core in WASM behind a fake Web Serial) on
// a manual clock, where every "ms" is one step of host time and one device tick, and what the host told the page.
import type { Side } from '../../body/roles';
import type { Vec3 } from '../../math/vec';
import type { Label } from '../../schema/param';
import { SpidarEmulator } from './emulator/emulator';
import type { ContactForce } from './haptic-force';
import { SpidarHost, type SpidarHostSettings } from './host';

export const RIG_SETTINGS: SpidarHostSettings = {
  baudRate: 921600,
  usbFilters: '0483:5740',
  maxForceN: 4,
  forceRateHz: 500,
  tMinN: 0.5,
  tMaxN: 20,
  watchdogMs: 100,
  stateHz: 500,
};
export const RIG_GUARD: Record<Side, Vec3> = { right: [0.45, 0.2, 1.3], left: [0.45, -0.2, 1.3] };

/** A Storage in memory; `failWrites` makes setItem throw as a full localStorage does. */
export function memoryStorage(): Storage & { failWrites: boolean } {
  const m = new Map<string, string>();
  return {
    failWrites: false,
    getItem: (k) => m.get(k) ?? null,
    setItem(k, v) {
      if (this.failWrites) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      m.set(k, v);
    },
    removeItem: (k) => void m.delete(k),
    clear: () => m.clear(),
    key: (i) => [...m.keys()][i] ?? null,
    get length() {
      return m.size;
    },
  };
}

export async function spidarRig(
  module: WebAssembly.Module,
  settings: Partial<SpidarHostSettings> = {},
  firmwareVersion?: number,
) {
  const emu = await SpidarEmulator.create(module, { clock: 'manual', seed: 3 });
  if (firmwareVersion !== undefined) emu.setFirmwareVersion(firmwareVersion);
  let now = 0;
  /** Every message in English, as a test reads it; `labels` keeps both languages. */
  const messages: string[] = [];
  const labels: { text: Label; level: 'info' | 'error'; at: number }[] = [];
  const live: { live: boolean; message: Label; at: number }[] = [];
  const storage = memoryStorage();
  const s = { ...RIG_SETTINGS, ...settings };
  const host = new SpidarHost({
    serial: emu.serial,
    module: () => Promise.resolve(module),
    clock: () => now,
    settings: () => s,
    storage,
    guardHands: () => RIG_GUARD,
    notify: (text, level) => {
      messages.push(text.en);
      labels.push({ text, level, at: now });
    },
    live: (l, message) => live.push({ live: l, message, at: now }),
    changed: () => undefined,
  });
  host.start();
  /** ms steps: host time, the after-step hook with these contacts, one device tick. */
  const run = async (ms: number, contacts: readonly ContactForce[] = []) => {
    for (let i = 0; i < ms; i++) {
      now += 1;
      host.afterStep(1, contacts);
      await emu.advance(1);
    }
  };
  return {
    emu,
    host,
    run,
    messages,
    labels,
    live,
    storage,
    settings: s,
    now: () => now,
    setNow: (t: number) => (now = t),
  };
}

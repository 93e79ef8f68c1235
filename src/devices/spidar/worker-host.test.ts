// The haptic worker's parts in Node: the stale-force fade, the page's input and its age, the device clock under
// real time, the granted serial, and a host driving the emulated device over a MessagePort cable (as the two
// workers do) through a page stall: FORCE keeps coming, fades to zero, and the watchdog never trips.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { norm } from '../../math/vec';
import { seededRandom } from '../../math/random';
import { EmulatedSpidar } from './emulator/device';
import { EMULATED_DEVICE_ID, EMULATED_USB, forceFrames } from './emulator/emulator';
import { EmulatedSerialPort } from './emulator/port';
import { CableInbox, MAX_CATCH_UP_TICKS, RealTimeTicks, type CableChunk } from './emulator/real-time';
import { EmulatedSerial } from './emulator/serial';
import type { ContactForce } from './haptic-force';
import { SpidarHost } from './host';
import { CalibrationError, type Calibration, type CalibrationStorage } from './calibration';
import { nodeSpidarModule } from './node-core';
import { STALE_FORCE_HOLD_MS, STALE_FORCE_ZERO_MS, staleForceScale } from './stale-force';
import { memoryStorage, RIG_GUARD, RIG_SETTINGS } from './test-rig';
import { CableWire, GrantedSerial, HapticInput, PageStorage } from './worker-host';

let module: WebAssembly.Module;
beforeAll(async () => {
  module = await nodeSpidarModule();
});

describe('the stale-force fade', () => {
  it('keeps the force for STALE_FORCE_HOLD_MS, fades it linearly, and is zero from STALE_FORCE_ZERO_MS on', () => {
    expect(staleForceScale(0)).toBe(1);
    expect(staleForceScale(STALE_FORCE_HOLD_MS)).toBe(1);
    expect(staleForceScale((STALE_FORCE_HOLD_MS + STALE_FORCE_ZERO_MS) / 2)).toBeCloseTo(0.5, 12);
    expect(staleForceScale(STALE_FORCE_ZERO_MS)).toBe(0);
    expect(staleForceScale(10_000)).toBe(0);
    expect(staleForceScale(Infinity)).toBe(0);
    expect(staleForceScale(NaN)).toBe(0);
    for (let ms = 0; ms < 150; ms++) expect(staleForceScale(ms + 1)).toBeLessThanOrEqual(staleForceScale(ms));
  });

  it('the page input: nothing until the first update, then fading with its age', () => {
    const input = new HapticInput();
    expect(input.contacts).toEqual([]);
    expect(input.scale(0)).toBe(0);
    const c: ContactForce[] = [{ avatarRole: 'right_hand', forceOnAvatarN: [1, 0, 0] }];
    input.set(c, 1000);
    expect(input.contacts).toBe(c);
    expect(input.scale(1000 + STALE_FORCE_HOLD_MS)).toBe(1);
    expect(input.scale(1000 + STALE_FORCE_ZERO_MS)).toBe(0);
  });
});

describe('the device clock under real time', () => {
  it('owes one tick per whole ms, carries fractions, and catches up at most MAX_CATCH_UP_TICKS at once', () => {
    const t = new RealTimeTicks(0);
    expect(t.due(0.9)).toBe(0);
    expect(t.due(1.5)).toBe(1);
    expect(t.due(3.2)).toBe(2);
    expect(t.due(3.2 + 10 * MAX_CATCH_UP_TICKS)).toBe(MAX_CATCH_UP_TICKS);
    // After a long stall it starts again from now instead of paying the rest off.
    expect(t.due(3.2 + 10 * MAX_CATCH_UP_TICKS + 1)).toBe(1);
  });
});

describe('the cable inbox', () => {
  it('hands each tick the bytes sent by its time, in order, and everything when asked', () => {
    const inbox = new CableInbox();
    const b = (v: number) => Uint8Array.of(v);
    inbox.push({ atMs: 10, bytes: b(1) });
    inbox.push({ atMs: 12, bytes: b(2) });
    inbox.push({ atMs: 15, bytes: b(3) });
    expect(inbox.due(9)).toEqual([]);
    expect(inbox.due(12)).toEqual([b(1), b(2)]);
    expect(inbox.due(14)).toEqual([]);
    inbox.push({ atMs: 16, bytes: b(4) });
    expect(inbox.due()).toEqual([b(3), b(4)]);
  });
});

const QUOTA = { name: 'QuotaExceededError', message: 'The quota has been exceeded.' };

describe('the worker storage', () => {
  it('reads the page entries it was given; a write is kept once the page stored it, never when it refused', async () => {
    const asked: { id: number; key: string; value: string }[] = [];
    const s = new PageStorage({ a: '1' }, (id, key, value) => asked.push({ id, key, value }));
    expect(s.getItem('a')).toBe('1');
    const ok = s.setItem('b', '2');
    expect(asked).toEqual([{ id: 0, key: 'b', value: '2' }]);
    expect(s.getItem('b')).toBeNull();
    s.answered(0, undefined);
    await ok;
    expect(s.getItem('b')).toBe('2');
    const refused = s.setItem('a', '3').catch((e: unknown) => e);
    s.answered(1, QUOTA);
    const e = (await refused) as DOMException;
    expect([e.name, e.message]).toEqual([QUOTA.name, QUOTA.message]);
    expect(s.getItem('a')).toBe('1');
  });
});

/** A host on a manual clock and an emulated device, joined by a MessagePort cable as the two workers are. */
async function cabled(storage: CalibrationStorage = memoryStorage()) {
  const device = await EmulatedSpidar.create(module, EMULATED_DEVICE_ID, 3);
  const channel = new MessageChannel();
  device.toHost = (bytes) => channel.port1.postMessage(bytes, [bytes.buffer]);
  channel.port1.onmessage = (e: MessageEvent<CableChunk>) => device.fromHost(e.data.bytes);
  const port = new EmulatedSerialPort(new CableWire(channel.port2), { ...EMULATED_USB }, seededRandom(7));
  const serial = new GrantedSerial(new EmulatedSerial(port));
  let now = 0;
  const messages: string[] = [];
  const host = new SpidarHost({
    serial,
    module: () => Promise.resolve(module),
    clock: () => now,
    settings: () => RIG_SETTINGS,
    storage,
    guardHands: () => RIG_GUARD,
    notify: (text) => messages.push(text.en),
    live: () => undefined,
    changed: () => undefined,
  });
  host.start();
  const input = new HapticInput();
  /** Messages over the cable are delivered by the event loop: let it run. */
  const settle = () => new Promise<void>((r) => setImmediate(r));
  /** ms of host time: the worker's beat (every 2 ms), one device tick per ms. */
  const run = async (ms: number) => {
    for (let i = 0; i < ms; i++) {
      now += 1;
      if (now % 2 === 0) host.afterStep(2, input.contacts, input.scale(now));
      await settle();
      device.tick();
      await settle();
    }
  };
  const close = () => {
    channel.port1.close();
    channel.port2.close();
  };
  return { device, serial, host, input, run, messages, now: () => now, close };
}

describe('the host and the device over the cable', () => {
  let close: (() => void) | undefined;
  afterEach(() => close?.());

  it('the page stalls: FORCE keeps coming, the stale force fades to zero, the watchdog never trips', async () => {
    const c = await cabled();
    close = c.close;
    await c.host.requestConnect();
    await c.run(20);
    expect(c.host.status()).toMatchObject({ link: 'armed', live: true });
    const push: ContactForce[] = [{ avatarRole: 'right_hand', forceOnAvatarN: [2, 0, 0] }];
    // The page posts every 4 ms for 40 ms...
    for (let i = 0; i < 10; i++) {
      c.input.set(push, c.now());
      await c.run(4);
    }
    const stallAt = c.now();
    // ...then its main thread stalls for 300 ms: no updates at all.
    await c.run(300);
    const frames = forceFrames(c.device.received);
    const during = frames.filter((f) => f.deviceUs / 1000 > stallAt + 2);
    expect(during.length).toBeGreaterThanOrEqual(0.45 * 300);
    const gapsMs = during.slice(1).map((f, i) => (f.deviceUs - during[i].deviceUs) / 1000);
    expect(Math.max(...gapsMs)).toBeLessThanOrEqual(4);
    const mag = (ms: number) => {
      const f = during.find((x) => x.deviceUs / 1000 >= stallAt + ms);
      return f ? norm(f.right) : NaN;
    };
    expect(mag(STALE_FORCE_HOLD_MS - 10)).toBeCloseTo(2, 5);
    expect(mag((STALE_FORCE_HOLD_MS + STALE_FORCE_ZERO_MS) / 2)).toBeGreaterThan(0.3);
    expect(mag((STALE_FORCE_HOLD_MS + STALE_FORCE_ZERO_MS) / 2)).toBeLessThan(1.7);
    for (const f of during.filter((x) => x.deviceUs / 1000 >= stallAt + STALE_FORCE_ZERO_MS + 4))
      expect(norm(f.right)).toBe(0);
    expect(c.host.status()).toMatchObject({ link: 'armed', watchdogTrips: 0, forcesRefused: 0 });
    expect(c.device.flags).toMatchObject({ armed: true, watchdogTripped: false });
    expect(c.messages.join('\n')).not.toMatch(/watchdog/);
  });

  it('Connect hands over the port the page was granted, or says why there is none', async () => {
    const c = await cabled();
    close = c.close;
    c.serial.grant = { error: { name: 'NotFoundError', message: 'No port selected by the user.' } };
    await c.host.requestConnect();
    expect(c.messages.at(-1)).toBe('No SPIDAR-H was chosen (check the USB filters in Settings).');
    expect(c.host.status().link).toBe('disconnected');
    // A port granted before (the emulated chooser), then found again by its USB ids.
    await c.host.requestConnect();
    await c.run(20);
    await c.host.disconnect();
    c.serial.grant = { info: { ...EMULATED_USB } };
    await c.host.requestConnect();
    await c.run(20);
    expect(c.host.status()).toMatchObject({ link: 'armed', live: true });
    c.serial.grant = { info: { usbVendorId: 0x1234, usbProductId: 1 } };
    await c.host.disconnect();
    await c.host.requestConnect();
    expect(c.messages.at(-1)).toBe('No SPIDAR-H was chosen (check the USB filters in Settings).');
  });

  it('a calibration is applied only once the page says it stored it; one it could not store is not applied', async () => {
    /** The page's side: its answers wait until the test gives them, as the page answers in its own time. */
    const asked: number[] = [];
    const storage = new PageStorage({}, (id) => asked.push(id));
    const c = await cabled(storage);
    close = c.close;
    await c.host.requestConnect();
    await c.run(20);
    const before = c.host.calibration()!;
    const moved = (x: number): Calibration => ({ ...before, homeDevice: [[x, 0.3, 0.1], before.homeDevice[1]] });
    // Import, refused (quota): rejected with the manual clock's sentence, and nothing changed.
    const refused = Promise.resolve(c.host.importCalibration(moved(0.2))).catch((e: unknown) => e);
    expect(c.host.calibration()).toEqual(before);
    storage.answered(asked.at(-1)!, QUOTA);
    const e = await refused;
    expect(e).toBeInstanceOf(CalibrationError);
    expect((e as CalibrationError).label.en).toBe(
      'it could not be saved in this browser (The quota has been exceeded.), so it was not applied',
    );
    expect(c.host.calibration()).toEqual(before);
    // Import, stored: applied when the page's answer comes, not before.
    const stored = c.host.importCalibration(moved(0.25));
    await c.run(2);
    expect(c.host.calibration()).toEqual(before);
    storage.answered(asked.at(-1)!, undefined);
    expect(await stored).toEqual(moved(0.25));
    expect(c.host.calibration()).toEqual(moved(0.25));
    // Calibrate, refused: the previous calibration stays, and one message says why.
    const calibrated = c.host.calibrate().catch((e: unknown) => e);
    const n = asked.length;
    while (asked.length === n) await c.run(5);
    storage.answered(asked.at(-1)!, QUOTA);
    expect(await calibrated).toBeInstanceOf(CalibrationError);
    expect(c.host.calibration()).toEqual(moved(0.25));
    expect(c.messages.filter((m) => m.startsWith('Calibration'))).toEqual([
      'Calibration failed: it could not be saved in this browser (The quota has been exceeded.), so it was not applied.',
    ]);
    expect(storage.getItem('rvh.spidar.calibrations.v1')).toContain('0.25');
  });
});

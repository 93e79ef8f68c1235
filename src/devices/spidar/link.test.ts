// The link's reliability against the emulated SPIDAR-H on a manual clock (every "ms" one step of host time and one
// device tick): connection attempts one at a time through unplug/replug storms, failed opens retried with backoff,
// the link state following the device's ARMED flag, and calibrations validated, saved, then applied, or neither.
import { beforeAll, describe, expect, it } from 'vitest';
import { seededRandom } from '../../math/random';
import { norm, sub } from '../../math/vec';
import { calibrationJson, type Calibration } from './calibration';
import { CalibrationError } from './calibration';
import type { SpidarEmulator } from './emulator/emulator';
import type { SerialOptions } from './web-serial';
import { OPEN_RETRY_MS } from './host';
import { nodeSpidarModule } from './node-core';
import { REARM_INTERVAL_MS } from './session';
import { spidarRig } from './test-rig';

let module: WebAssembly.Module;
beforeAll(async () => {
  module = await nodeSpidarModule();
});

/** A macrotask: what a real port's open takes at least (the emulator's opens at once). */
const macrotask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** Opens that take `slowTasks` macrotasks, as Chromium's do, counting how many overlap. */
function slowOpens(emu: SpidarEmulator, slowTasks: number) {
  const port = emu.serial.port;
  const open = port.open.bind(port);
  const seen = { inFlight: 0, maxInFlight: 0 };
  port.open = async (options: SerialOptions) => {
    seen.inFlight++;
    seen.maxInFlight = Math.max(seen.maxInFlight, seen.inFlight);
    try {
      for (let i = 0; i < slowTasks; i++) await macrotask();
      await open(options);
    } finally {
      seen.inFlight--;
    }
  };
  return seen;
}

describe('connection attempts, one at a time', () => {
  it('20 back-to-back unplug/replug end armed, with one open at a time and no "in use" message', async () => {
    const { emu, host, run, messages } = await spidarRig(module);
    const opens = slowOpens(emu, 3);
    await host.requestConnect();
    await run(10);
    expect(host.status().link).toBe('armed');
    const links = new Set<string>();
    for (let i = 0; i < 20; i++) {
      emu.unplug();
      emu.replug();
    }
    for (let ms = 0; ms < 30; ms++) {
      await macrotask();
      await run(1);
      links.add(host.status().link);
    }
    expect(host.status()).toMatchObject({ link: 'armed', live: true });
    expect(links.has('failed')).toBe(false);
    expect(opens.maxInFlight).toBe(1);
    expect(messages.join('\n')).not.toMatch(/another program|could not be opened/);
    expect(emu.flags()?.armed).toBe(true);
  });

  it('unplug/replug storms at random moments of an attempt (mid-open, mid-handshake) end connected', async () => {
    const random = seededRandom(11);
    const { emu, host, run, messages } = await spidarRig(module);
    const opens = slowOpens(emu, 2);
    await host.requestConnect();
    await run(10);
    for (let storm = 0; storm < 20; storm++) {
      emu.unplug();
      // The replug comes 0–3 macrotasks and 0–4 ms later: during the release, the open or the handshake.
      for (let i = Math.floor(random() * 4); i > 0; i--) await macrotask();
      await run(Math.floor(random() * 5));
      emu.replug();
      for (let i = Math.floor(random() * 4); i > 0; i--) await macrotask();
      await run(Math.floor(random() * 3));
    }
    for (let ms = 0; ms < 30; ms++) {
      await macrotask();
      await run(1);
    }
    expect(host.status()).toMatchObject({ link: 'armed', live: true });
    expect(opens.maxInFlight).toBe(1);
    expect(messages.join('\n')).not.toMatch(/another program|could not be opened/);
  });

  it('a connect event during an attempt queues one more attempt after it, not one per event', async () => {
    const { emu, host, run } = await spidarRig(module);
    const opens = slowOpens(emu, 3);
    await host.requestConnect();
    await run(10);
    const before = emu.openCount;
    // The link is lost; the first connect starts an attempt, the other four come during it.
    emu.unplug();
    emu.replug();
    for (let i = 0; i < 4; i++) emu.serial.dispatchEvent(new Event('connect'));
    for (let ms = 0; ms < 20; ms++) {
      await macrotask();
      await run(1);
    }
    expect(host.status().link).toBe('armed');
    // One open for the attempt; the queued one finds the link engaged and opens nothing.
    expect(emu.openCount - before).toBe(1);
    expect(opens.maxInFlight).toBe(1);
  });

  it('a port unplugged for good in a storm ends cleanly disconnected (lost), not failed, and says nothing of programs', async () => {
    const { emu, host, run, messages } = await spidarRig(module);
    slowOpens(emu, 2);
    await host.requestConnect();
    await run(10);
    for (let i = 0; i < 20; i++) {
      emu.unplug();
      emu.replug();
    }
    await macrotask();
    emu.unplug();
    for (let ms = 0; ms < 20; ms++) {
      await macrotask();
      await run(1);
    }
    expect(['lost', 'disconnected']).toContain(host.status().link);
    expect(host.live).toBe(false);
    expect(messages.join('\n')).not.toMatch(/another program|could not be opened/);
    emu.replug();
    for (let ms = 0; ms < 20; ms++) {
      await macrotask();
      await run(1);
    }
    expect(host.status().link).toBe('armed');
  });
});

describe('failed opens retry with backoff while the port is present', () => {
  /** Host times (ms since the first try) at which the port was opened, over `ms` steps. */
  async function openTimes(r: Awaited<ReturnType<typeof spidarRig>>, ms: number): Promise<number[]> {
    const times: number[] = [];
    let seen = r.emu.openCount;
    const t0 = r.now();
    for (let i = 0; i < ms; i++) {
      await r.run(1);
      if (r.emu.openCount !== seen) times.push(r.now() - t0);
      seen = r.emu.openCount;
    }
    return times;
  }

  it('tries again after 0.25, 0.5, 1, 2, 4, 4 s with one message, and connects once the port is free', async () => {
    const r = await spidarRig(module);
    r.emu.setPortBusy(true);
    await r.host.requestConnect();
    expect(r.emu.openCount).toBe(1);
    expect(r.host.status().link).toBe('retrying');
    expect(r.host.status().failure).toMatch(/another program/);
    expect(r.host.active).toBe(true);
    expect(r.host.engaged).toBe(false);
    const times = await openTimes(r, 12_000);
    const waits = [OPEN_RETRY_MS[0], ...times.map((t, i) => t - (i === 0 ? 0 : times[i - 1]))];
    expect(OPEN_RETRY_MS).toEqual([250, 500, 1000, 2000, 4000]);
    // The first wait is from the first try (time 0 here is just after it).
    expect(times.slice(0, 6)).toEqual([250, 750, 1750, 3750, 7750, 11_750]);
    expect(waits.slice(1, 7)).toEqual([250, 500, 1000, 2000, 4000, 4000]);
    const opening = r.labels.filter((l) => /could not be opened/.test(l.text.en));
    expect(opening).toHaveLength(1);
    expect(opening[0].text.en).toBe(
      'The serial port could not be opened (Failed to open serial port.); another program or tab may be using it. ' +
        'Trying again while the SPIDAR-H stays plugged in (Disconnect stops it).',
    );
    expect(opening[0].text.ja).toMatch(/シリアルポートを開けませんでした.*再試行します/);
    r.emu.setPortBusy(false);
    await r.run(4001);
    expect(r.host.status()).toMatchObject({ link: 'armed', live: true });
    expect(r.host.active).toBe(true);
    // A later failure starts the backoff again from 0.25 s.
    r.emu.unplug();
    await r.run(1);
    r.emu.setPortBusy(true);
    r.emu.replug();
    await r.run(1);
    expect(r.host.status().link).toBe('retrying');
    expect((await openTimes(r, 300))[0]).toBeLessThanOrEqual(250);
  });

  it('stops when the port goes away, and starts again when it comes back', async () => {
    const r = await spidarRig(module);
    r.emu.setPortBusy(true);
    await r.host.requestConnect();
    await r.run(300);
    const opened = r.emu.openCount;
    expect(opened).toBe(2);
    r.emu.unplug();
    expect(r.host.status().link).toBe('disconnected');
    await r.run(10_000);
    expect(r.emu.openCount).toBe(opened);
    r.emu.setPortBusy(false);
    r.emu.replug();
    await r.run(10);
    expect(r.host.status().link).toBe('armed');
  });

  it('stops when the user presses Disconnect', async () => {
    const r = await spidarRig(module);
    r.emu.setPortBusy(true);
    await r.host.requestConnect();
    await r.run(300);
    await r.host.disconnect();
    expect(r.host.status().link).toBe('disconnected');
    expect(r.host.active).toBe(false);
    const opened = r.emu.openCount;
    r.emu.setPortBusy(false);
    await r.run(10_000);
    expect(r.emu.openCount).toBe(opened);
  });
});

describe('the link state follows the device’s ARMED flag', () => {
  it('after a watchdog trip it shows disarmed with the next STATE, and re-arms at most every 500 ms', async () => {
    const { emu, host, run } = await spidarRig(module);
    await host.requestConnect();
    await run(10);
    // The page stalls past the watchdog; the first trip re-arms at once.
    for (let i = 0; i < 150; i++) await emu.advance(1);
    await run(10);
    expect(host.status()).toMatchObject({ link: 'armed', armed: true });
    // A second stall within 500 ms of that re-arm: the device is disarmed and the host says so at once.
    for (let i = 0; i < 150; i++) await emu.advance(1);
    expect(emu.flags()?.armed).toBe(false);
    await run(2);
    expect(host.status()).toMatchObject({ link: 'disarmed', armed: false });
    const forcesBefore = emu.forces().length;
    await run(100);
    // Nothing is sent to a disarmed device meanwhile but the control stream (no FORCE).
    expect(emu.forces().length).toBe(forcesBefore);
    expect(host.status().link).toBe('disarmed');
    await run(REARM_INTERVAL_MS);
    expect(host.status()).toMatchObject({ link: 'armed', armed: true });
    expect(emu.flags()?.armed).toBe(true);
    expect(host.status().watchdogTrips).toBe(2);
  });
});

describe('a calibration is validated, saved, then applied, or neither', () => {
  async function connected() {
    const r = await spidarRig(module);
    await r.host.requestConnect();
    await r.run(10);
    return { ...r, before: r.host.calibration()! };
  }
  const errorOf = (run: () => unknown): CalibrationError => {
    try {
      run();
    } catch (e) {
      expect(e).toBeInstanceOf(CalibrationError);
      return e as CalibrationError;
    }
    throw new Error('accepted');
  };

  it('an import out of range changes nothing and names the field, its range and what it got', async () => {
    const { host, before, storage } = await connected();
    const stored = storage.getItem('rvh.spidar.calibrations.v1');
    const bad: Calibration = { ...before, geometry: { ...before.geometry, metresPerCount: 1e300 } };
    const e = errorOf(() => host.importCalibration(calibrationJson(bad)));
    expect(e.label.en).toMatch(
      /^geometry\.metresPerCount must be from 3\.9e-7 to 3\.9e-4 m per count .*; got 1e\+300$/,
    );
    expect(e.label.ja).toMatch(/^geometry\.metresPerCount は/);
    expect(host.calibration()).toEqual(before);
    expect(storage.getItem('rvh.spidar.calibrations.v1')).toBe(stored);
    const far = { ...before, homeDevice: [[0, 1e300, 0], before.homeDevice[1]] };
    expect(errorOf(() => host.importCalibration(far)).label.en).toMatch(/^homeDevice\[0\] \(the right grip\)/);
    expect(host.calibration()).toEqual(before);
  });

  it('an import whose save fails (quota) is not applied, and says why', async () => {
    const { host, before, storage } = await connected();
    const moved: Calibration = {
      ...before,
      homeDevice: [
        [0.2, 0.3, 0.1],
        [-0.2, 0.3, 0.1],
      ],
    };
    storage.failWrites = true;
    const e = errorOf(() => host.importCalibration(moved));
    expect(e.label.en).toBe(
      'it could not be saved in this browser (The quota has been exceeded.), so it was not applied',
    );
    expect(host.calibration()).toEqual(before);
    storage.failWrites = false;
    expect(host.importCalibration(moved)).toEqual(moved);
    expect(host.calibration()).toEqual(moved);
    expect(storage.getItem('rvh.spidar.calibrations.v1')).toContain('"homeDevice"');
  });

  it('Calibrate with a full storage keeps the previous calibration and says why, once', async () => {
    const { emu, host, run, before, storage, messages } = await connected();
    emu.moveGrip('right', [0.3, 0.25, 0.1]);
    storage.failWrites = true;
    const done = host.calibrate().catch((e: unknown) => e);
    await run(150);
    expect(await done).toBeInstanceOf(CalibrationError);
    expect(host.calibration()).toEqual(before);
    expect(messages.filter((m) => m.startsWith('Calibration failed'))).toEqual([
      'Calibration failed: it could not be saved in this browser (The quota has been exceeded.), so it was not applied.',
    ]);
    expect(norm(sub(host.source.handTarget('right', 0)!.pos, [0.45, 0.2, 1.3]))).toBeGreaterThan(0.05);
  });
});

describe('messages', () => {
  it('every message the host gives is bilingual', async () => {
    const r = await spidarRig(module, {}, 2);
    await r.host.requestConnect();
    await r.run(10);
    r.emu.setFirmwareVersion(1);
    r.emu.setPortBusy(true);
    r.emu.unplug();
    r.emu.replug();
    await r.run(10);
    expect(r.labels.length).toBeGreaterThanOrEqual(2);
    for (const { text } of r.labels) {
      expect(text.en.length).toBeGreaterThan(0);
      // Japanese text: kana or kanji in it.
      expect(text.ja).toMatch(/[\u3040-\u30ff\u4e00-\u9fff]/);
    }
    for (const { message } of r.live) expect(message.ja).toMatch(/[\u3040-\u30ff\u4e00-\u9fff]/);
  });
});

// The page's host and driver against the emulated SPIDAR-H (the C core in WASM behind a fake Web Serial),
// in Node, on a manual clock: every "ms" below is one step of host time and one device tick.
import { beforeAll, describe, expect, it } from 'vitest';
import { add, norm, sub, type Vec3 } from '../../math/vec';
import { forceToDevice, type Calibration } from './calibration';
import type { SpidarEmulator } from './emulator/emulator';
import type { SpidarHostSettings } from './host';
import { nodeSpidarModule } from './node-core';
import { REPLY_ATTEMPTS, REPLY_TIMEOUT_MS } from './session';
import { RIG_GUARD, spidarRig } from './test-rig';

const GUARD = RIG_GUARD;

let module: WebAssembly.Module;
beforeAll(async () => {
  module = await nodeSpidarModule();
});

const rig = (settings: Partial<SpidarHostSettings> = {}, firmwareVersion?: number) =>
  spidarRig(module, settings, firmwareVersion);

const names = (emu: SpidarEmulator) => emu.received().map((f) => f.name);
/** The session's control frames, without the FORCE and PING streams. */
const control = (emu: SpidarEmulator) => emu.received().filter((f) => f.name !== 'FORCE' && f.name !== 'PING');

describe('connect', () => {
  it('handshakes HELLO → INFO → CONFIG → ARM and streams STATE at the set rate', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    expect(host.status()).toMatchObject({
      link: 'armed',
      live: true,
      protocolVersion: 1,
      deviceId: 0x31445053,
      armed: true,
    });
    const frames = control(emu);
    expect(frames.map((f) => f.name)).toEqual(['HELLO', 'CONFIG', 'ARM']);
    expect(frames[0].fields).toEqual({ version: 1 });
    expect(frames[1].fields).toEqual({ t_min: 0.5, t_max: 20, watchdog_ms: 100, stream_hz: 500 });
    expect(emu.flags()).toMatchObject({ armed: true, sessionOpen: true, configValid: true });
    await run(1000);
    expect(host.status().stateRateHz).toBeGreaterThan(480);
    expect(host.status().stateRateHz).toBeLessThan(520);
    expect(host.status().forceRateHz).toBeGreaterThanOrEqual(250);
    expect(host.status().rttMs).toBeLessThanOrEqual(2);
    expect(host.status().frameErrors).toBe(0);
  });

  it('gives up with a clear message when nothing answers HELLO', async () => {
    const { host, messages, setNow, now } = await rig();
    await host.requestConnect();
    for (let i = 0; i <= REPLY_ATTEMPTS; i++) {
      setNow(now() + REPLY_TIMEOUT_MS + 1);
      host.afterStep(1, []);
    }
    expect(host.status().link).toBe('failed');
    expect(messages.join('\n')).toMatch(/No answer to HELLO after 4 tries/);
  });

  it('refuses a device of another protocol version, and says which', async () => {
    const { emu, host, run, messages, live } = await rig({}, 2);
    await host.requestConnect();
    await run(10);
    expect(host.status().link).toBe('failed');
    expect(messages.join('\n')).toMatch(/speaks protocol version 2; this page speaks version 1/);
    expect(names(emu)).toEqual(['HELLO']);
    expect(live.some((l) => l.live)).toBe(false);
    // No session, so the device streams no STATE at all.
    expect(emu.flags()).toBeUndefined();
  });

  it('refuses tension settings outside what the device allows, before sending CONFIG', async () => {
    const { emu, host, run, messages } = await rig({ tMaxN: 30 });
    await host.requestConnect();
    await run(5);
    expect(host.status().link).toBe('failed');
    expect(messages.join('\n')).toMatch(/allows wire tensions from 0.10 to 25.0 N/);
    expect(names(emu)).not.toContain('CONFIG');
  });

  it('only offers ports that pass the USB filters', async () => {
    const { host, messages } = await rig({ usbFilters: '1234:5678' });
    await host.requestConnect();
    expect(host.status().link).toBe('disconnected');
    expect(messages.join('\n')).toMatch(/No SPIDAR-H was chosen/);
  });
});

describe('grips and forces', () => {
  it('moves the avatar’s hands with the grips through the calibration', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    const d: Vec3 = [0.05, 0.1, 0.08];
    emu.moveGrip('right', add(emu.home('right'), d));
    emu.moveGrip('left', add(emu.home('left'), [-0.03, 0, 0]));
    await run(5);
    const right = host.source.handTarget('right', 0)!;
    const left = host.source.handTarget('left', 0)!;
    expect(norm(sub(right.pos, add(GUARD.right, [-0.1, 0.05, 0.08])))).toBeLessThan(1e-4);
    expect(norm(sub(left.pos, add(GUARD.left, [0, -0.03, 0])))).toBeLessThan(1e-4);
  });

  it('streams the clamped contact force as FORCE at ≥ 250 Hz, and the device renders it', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    const before = emu.forces().length;
    await run(100, [
      { avatarRole: 'right_hand', forceOnAvatarN: [30, 0, 0] },
      { avatarRole: 'chest', forceOnAvatarN: [0, 0, 5] },
    ]);
    const frames = emu.forces().slice(before);
    expect(frames.length).toBeGreaterThanOrEqual(25);
    const cal = host.calibration()!;
    const want = forceToDevice(cal, [30, 0, 0.5].map((v) => (v * 4) / Math.hypot(30, 0, 0.5)) as Vec3);
    for (const f of frames.slice(2)) {
      expect(norm(sub(f.right, want))).toBeLessThan(1e-5);
      expect(norm(f.right)).toBeLessThanOrEqual(4 + 1e-5);
    }
    expect(host.status().hands?.right.clampedHost).toBe(true);
    const achieved = emu.achievedForces().right;
    expect(norm(sub(achieved, want))).toBeLessThan(0.05);
    expect(emu.tensions().every((t) => t >= 0.5 - 1e-6 && t <= 20 + 1e-6)).toBe(true);
  });

  it('never sends a non-finite or oversized force, whatever the contacts', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    await run(20, [
      { avatarRole: 'right_hand', forceOnAvatarN: [Number.NaN, 1, 1] },
      { avatarRole: 'left_hand', forceOnAvatarN: [1e300, -1e300, 1e300] },
      { avatarRole: 'waist', forceOnAvatarN: [Infinity, 0, 0] },
    ]);
    for (const f of emu.forces())
      for (const v of [f.right, f.left]) expect(v.every(Number.isFinite) && norm(v) <= 4 + 1e-5).toBe(true);
    expect(host.status().forcesRefused).toBe(0);
    expect(emu.flags()?.armed).toBe(true);
  });
});

describe('safety and recovery', () => {
  it('unplugged: falls back at once, the device goes to t_min by its watchdog; replugged: reconnects', async () => {
    const { emu, host, run, live, now } = await rig();
    await host.requestConnect();
    await run(10);
    const t0 = now();
    emu.unplug();
    await run(1);
    const fell = live.find((l) => !l.live);
    expect(fell && fell.at - t0).toBeLessThanOrEqual(100);
    expect(host.status().link).toBe('lost');
    await run(120);
    expect(emu.flags()).toMatchObject({ armed: false, watchdogTripped: true });
    expect(emu.tensions()).toEqual(Array(8).fill(0.5));
    emu.replug();
    await run(10);
    expect(host.status()).toMatchObject({ link: 'armed', live: true });
    expect(live.at(-1)?.live).toBe(true);
  });

  it('falls back when STATE stops arriving although the port stays open, and after a second starts a new session', async () => {
    const { emu, host, run, live, messages, setNow, now } = await rig();
    await host.requestConnect();
    await run(10);
    setNow(now() + 60);
    host.afterStep(1, []);
    expect(live.at(-1)?.message.en).toBe('SPIDAR-H: no STATE from the SPIDAR-H; the mouse drives the avatar’s hands.');
    const hellos = names(emu).filter((n) => n === 'HELLO').length;
    setNow(now() + 1000);
    host.afterStep(1, []);
    expect(messages.at(-1)).toMatch(/No STATE from the SPIDAR-H for 1000 ms; opening a new session/);
    await run(10);
    expect(names(emu).filter((n) => n === 'HELLO').length).toBe(hellos + 1);
    expect(host.status()).toMatchObject({ link: 'armed', live: true });
  });

  it('page hidden: DISARM at once and no FORCE after it; visible: armed again', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    host.setVisible(false);
    await run(50, [{ avatarRole: 'right_hand', forceOnAvatarN: [1, 0, 0] }]);
    const got = names(emu);
    const disarm = got.lastIndexOf('DISARM');
    expect(disarm).toBeGreaterThan(0);
    expect(got.slice(disarm + 1)).not.toContain('FORCE');
    expect(emu.flags()?.armed).toBe(false);
    expect(host.status().link).toBe('disarmed');
    host.setVisible(true);
    await run(5);
    expect(emu.flags()?.armed).toBe(true);
  });

  it('a connection made while the page is hidden stays disarmed', async () => {
    const { emu, host, run } = await rig();
    host.setVisible(false);
    await host.requestConnect();
    await run(10);
    expect(host.status().link).toBe('disarmed');
    expect(control(emu).map((f) => f.name)).toEqual(['HELLO', 'CONFIG']);
    expect(emu.flags()?.armed).toBe(false);
  });

  it('re-arms after a watchdog trip (the page stalled) and says so', async () => {
    const { emu, host, run, messages } = await rig();
    await host.requestConnect();
    await run(10);
    for (let i = 0; i < 150; i++) await emu.advance(1);
    expect(messages.join('\n')).toMatch(/watchdog: no FORCE for 10\d ms/);
    await run(10);
    expect(emu.flags()).toMatchObject({ armed: true, watchdogTripped: false });
    expect(host.status().watchdogTrips).toBeGreaterThanOrEqual(1);
  });

  it('garbage on the wire is counted on both sides and the stream goes on', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    emu.injectGarbage(5000, 'to-host');
    emu.injectGarbage(2000, 'to-device');
    await run(50);
    const s = host.status();
    expect(s.frameErrors).toBeGreaterThan(0);
    expect(s.deviceRxErrors).toBeGreaterThan(0);
    expect(s).toMatchObject({ link: 'armed', live: true });
    const states = s.codec!.frames;
    await run(20);
    expect(host.status().codec!.frames - states).toBeGreaterThanOrEqual(10);
  });

  it('a new CONFIG from the settings: DISARM, CONFIG, ARM', async () => {
    const { emu, host, run, settings } = await rig();
    await host.requestConnect();
    await run(10);
    const n = control(emu).length;
    settings.watchdogMs = 200;
    host.settingsChanged();
    await run(5);
    const after = control(emu).slice(n);
    expect(after.map((f) => f.name)).toEqual(['DISARM', 'CONFIG', 'ARM']);
    expect((after[1].fields as { watchdog_ms: number }).watchdog_ms).toBe(200);
    expect(emu.flags()?.armed).toBe(true);
  });
});

describe('guided calibration', () => {
  it('takes the held grips as home, stores the result, and maps home onto the guard', async () => {
    const { emu, host, run, storage } = await rig();
    await host.requestConnect();
    await run(10);
    const right: Vec3 = [0.3, 0.25, 0.1];
    const left: Vec3 = [-0.2, 0.3, -0.05];
    emu.moveGrip('right', right);
    emu.moveGrip('left', left);
    await run(5);
    const done = host.calibrate();
    await run(150);
    const cal = await done;
    expect(norm(sub(cal.homeDevice[0], right))).toBeLessThan(1e-4);
    expect(norm(sub(host.source.handTarget('right', 0)!.pos, GUARD.right))).toBeLessThan(1e-4);
    expect(norm(sub(host.source.handTarget('left', 0)!.pos, GUARD.left))).toBeLessThan(1e-4);
    expect(storage.getItem('rvh.spidar.calibrations.v1')).toContain('"calibratedAt"');
    expect((JSON.parse(host.exportCalibration()!) as Calibration).homeDevice[1][0]).toBeCloseTo(left[0], 4);
  });

  it('fails if the grips move, and keeps the previous calibration', async () => {
    const { emu, host, run } = await rig();
    await host.requestConnect();
    await run(10);
    const done = host.calibrate();
    const failed = done.catch((e: unknown) => (e instanceof Error ? e.message : String(e)));
    for (let i = 0; i < 150; i++) {
      emu.moveGrip('right', add(emu.home('right'), [0.001 * i, 0, 0]));
      await run(1);
    }
    expect(await failed).toMatch(/right grip moved/);
    expect(host.calibration()?.calibratedAt).toBeNull();
  });
});

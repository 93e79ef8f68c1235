import { expect, type Page } from '@playwright/test';
import type { Calibration } from '../src/devices/spidar/calibration';
import { distance, openApp as openPage, test } from './helpers';

// The emulated SPIDAR-H (the C core in WASM behind a fake navigator.serial) under the manual clock: its
// device clock ticks in lockstep with Sim α, so every step is one millisecond for the device too, and no
// assertion depends on wall-clock speed. predict=off keeps the VH still, so contacts are the avatar's.
const EMULATED = 'clock=manual&seed=7&predict=off&device=emulated';
const T_MIN_N = 0.5;
const MAX_FORCE_N = 4;

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    if (!sessionStorage.getItem('keep-settings')) localStorage.clear();
  });
});

/** The app with the developer HUD, which shows the SPIDAR-H link (the visitor HUD, the default, does not). */
async function openApp(page: Page, query: string): Promise<string[]> {
  const errors = await openPage(page, query);
  await page.evaluate(() => {
    window.rvh.settings.hud = 'developer';
  });
  return errors;
}

const status = (page: Page) => page.evaluate(() => window.rvh.spidar.status());
const step = (page: Page, n: number) => page.evaluate((k) => window.rvh.step(k), n);
/** The control frames the device received (no FORCE or PING stream). */
const controlFrames = (page: Page) =>
  page.evaluate(() =>
    window.rvh.spidar
      .emulator!.received()
      .filter((f) => f.name !== 'FORCE' && f.name !== 'PING')
      .map((f) => f.name),
  );

/** Press "Connect SPIDAR-H" (Web Serial's chooser needs this gesture) and step through the handshake. */
async function connect(page: Page): Promise<void> {
  await page.click('#spidar-connect');
  await expect.poll(async () => (await status(page)).link).toBe('hello');
  await step(page, 10);
}

test('connects: HELLO → INFO (version 1) → CONFIG → ARM, and the avatar follows the grips', async ({ page }) => {
  const errors = await openApp(page, EMULATED);
  await expect(page.locator('#hud')).toContainText('SPIDAR-H not connected');
  await connect(page);
  const s = await status(page);
  expect(s).toMatchObject({ link: 'armed', live: true, protocolVersion: 1, armed: true });
  expect(await controlFrames(page)).toEqual(['HELLO', 'CONFIG', 'ARM']);
  const frames = await page.evaluate(() => window.rvh.spidar.emulator!.received());
  expect(frames[0].fields).toEqual({ version: 1 });
  expect(frames.find((f) => f.name === 'CONFIG')!.fields).toEqual({
    t_min: 0.5,
    t_max: 20,
    watchdog_ms: 100,
    stream_hz: 500,
  });
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.flags())).toMatchObject({
    armed: true,
    sessionOpen: true,
  });
  await expect(page.locator('#hud')).toContainText('SPIDAR-H armed');
  await expect(page.locator('#hud')).toContainText('input SPIDAR-H');
  await expect(page.locator('#spidar-connect')).toHaveText('Disconnect SPIDAR-H');
  await expect(page.locator('#messages')).toContainText('Hold both grips at your guard position');
  await step(page, 500);
  const later = await status(page);
  expect(later.stateRateHz).toBeGreaterThan(450);
  expect(later.forceRateHz).toBeGreaterThanOrEqual(250);
  expect(later.rttMs).toBeLessThanOrEqual(3);
  expect(errors).toEqual([]);
});

test('moving the emulated grips moves the avatar’s hands to the calibrated positions; Calibrate makes a new home', async ({
  page,
}) => {
  await openApp(page, EMULATED);
  await connect(page);
  await step(page, 300);
  const guard = (await status(page)).targets!;
  // Device frame: x the user's right, y forward, z up → world: +y, −x, +z for the avatar facing −x.
  const moved = await page.evaluate(async () => {
    const emu = window.rvh.spidar.emulator!;
    const add = (a: number[], b: number[]) => a.map((v, i) => v + b[i]) as [number, number, number];
    emu.moveGrip('right', add(emu.home('right'), [0.05, 0.1, 0.08]));
    emu.moveGrip('left', add(emu.home('left'), [-0.04, 0.06, -0.05]));
    await window.rvh.step(600);
    const s = window.rvh.spidar.status();
    return {
      targets: s.targets!,
      hands: { right: window.rvh.state().avatar.right_hand.pos, left: window.rvh.state().avatar.left_hand.pos },
    };
  });
  const shift = (side: 'left' | 'right') => moved.targets[side]!.map((v, i) => v - guard[side]![i]);
  shift('right').forEach((v, i) => expect(v).toBeCloseTo([-0.1, 0.05, 0.08][i], 3));
  shift('left').forEach((v, i) => expect(v).toBeCloseTo([-0.06, -0.04, -0.05][i], 3));
  expect(distance(moved.hands.right, moved.targets.right!)).toBeLessThan(0.03);
  expect(distance(moved.hands.left, moved.targets.left!)).toBeLessThan(0.03);

  // The guided step: hold the grips (where they are now) and press Calibrate; that pose becomes the guard.
  await expect(page.locator('#spidar-calibration')).toBeVisible();
  await expect(page.locator('#spidar-calibration')).toContainText(
    'Hold both grips at your guard position (home), then press Calibrate',
  );
  await page.click('#spidar-calibrate');
  await step(page, 200);
  await expect(page.locator('#messages')).toContainText('SPIDAR-H calibrated');
  const after = await status(page);
  expect(distance(after.targets!.right!, guard.right!)).toBeLessThan(1e-3);
  expect(distance(after.targets!.left!, guard.left!)).toBeLessThan(1e-3);
  expect(after.calibratedAt).not.toBeNull();
  const grips = await page.evaluate(() => ({
    right: window.rvh.spidar.emulator!.grip('right'),
    left: window.rvh.spidar.emulator!.grip('left'),
  }));

  // Exportable as JSON …
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#spidar-export')]);
  const file = JSON.parse(
    await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8')),
  ) as Calibration;
  expect(file.format).toBe('rvh.spidar-calibration.v1');
  expect(distance(file.homeDevice[0], grips.right)).toBeLessThan(1e-4);
  expect(file.calibratedAt).toBe(after.calibratedAt);

  // … and kept in this browser: after a reload the device is calibrated already.
  await page.evaluate(() => sessionStorage.setItem('keep-settings', '1'));
  await page.reload();
  await page.evaluate(() => window.rvh.ready);
  await connect(page);
  expect((await status(page)).calibratedAt).toBe(after.calibratedAt);
});

test('a contact on the avatar’s hand produces FORCE frames in the right direction, clamped', async ({ page }) => {
  await openApp(page, EMULATED);
  await connect(page);
  await step(page, 100);
  const before = await page.evaluate(() => window.rvh.spidar.emulator!.forces().length);
  const out = await page.evaluate(async () => {
    const rvh = window.rvh;
    rvh.punch({ hand: 'right', target: rvh.state().vh.head.pos, duration: 0.2 });
    let clampedHost = false;
    let touched = false;
    const tensionsInRange: boolean[] = [];
    /** What the wires pull on the right grip with while a force is asked for, device frame, N. */
    const rendered: number[][] = [];
    for (let i = 0; i < 40; i++) {
      const pairs = await rvh.step(10);
      touched ||= pairs.some((p) => p.avatar === 'right_hand');
      const s = rvh.spidar.status();
      clampedHost ||= s.hands!.right.clampedHost;
      const emu = rvh.spidar.emulator!;
      tensionsInRange.push(emu.tensions().every((t) => t >= 0.5 - 1e-6 && t <= 20 + 1e-6));
      if (Math.hypot(...s.hands!.right.forceWorldN) > 1) rendered.push(emu.achievedForces().right);
    }
    return { touched, clampedHost, tensionsInRange, rendered };
  });
  expect(out.touched).toBe(true);
  expect(out.clampedHost).toBe(true);
  expect(out.tensionsInRange.every(Boolean)).toBe(true);
  expect(out.rendered.length).toBeGreaterThan(0);
  for (const f of out.rendered) expect(f[1]).toBeLessThan(-1);
  const forces = (await page.evaluate(() => window.rvh.spidar.emulator!.forces())).slice(before);
  // 400 ms of simulated time at ≥ 250 Hz.
  expect(forces.length).toBeGreaterThanOrEqual(100);
  const norm = (v: number[]) => Math.hypot(v[0], v[1], v[2]);
  for (const f of forces)
    for (const v of [f.right, f.left]) expect(v.every(Number.isFinite) && norm(v) <= MAX_FORCE_N + 1e-4).toBe(true);
  const pushing = forces.filter((f) => norm(f.right) > 0.5);
  expect(pushing.length).toBeGreaterThan(0);
  // The VH pushes the fist back (+x world), which pulls the user's hand towards them: −y in the device frame;
  // at the impact mostly (the fist meets the head a little off its centre line), later (the fist sliding on the head)
  // with some sideways and downward part.
  for (const f of pushing.slice(0, 3)) expect(-f.right[1] / norm(f.right)).toBeGreaterThan(0.8);
  for (const f of pushing) expect(f.right[1]).toBeLessThan(0);
  expect(Math.max(...pushing.map((f) => norm(f.right)))).toBeCloseTo(MAX_FORCE_N, 3);
});

test('unplugged: the mouse takes over within 100 ms with a message, the device goes to t_min; replugged: it reconnects without a reload', async ({
  page,
}) => {
  const errors = await openApp(page, EMULATED);
  await connect(page);
  await step(page, 50);
  const fallback = await page.evaluate(async () => {
    (window as unknown as { marker: number }).marker = 42;
    const rvh = window.rvh;
    rvh.spidar.emulator!.unplug();
    let ms = 0;
    while (rvh.spidar.status().live && ms < 200) {
      await rvh.step(1);
      ms += 1;
    }
    return ms;
  });
  expect(fallback).toBeLessThanOrEqual(100);
  expect((await status(page)).link).toBe('lost');
  await expect(page.locator('#messages')).toContainText('the mouse drives the avatar');
  await expect(page.locator('#hud')).toContainText('input mouse');
  // The device keeps running on its own supply; without FORCE its watchdog disarms it.
  await step(page, 150);
  const device = await page.evaluate(() => ({
    flags: window.rvh.spidar.emulator!.flags(),
    tensions: window.rvh.spidar.emulator!.tensions(),
  }));
  expect(device.flags).toMatchObject({ armed: false, watchdogTripped: true });
  for (const t of device.tensions) expect(t).toBeCloseTo(T_MIN_N, 6);

  await page.evaluate(() => window.rvh.spidar.emulator!.replug());
  await expect.poll(async () => (await status(page)).link).toBe('hello');
  await step(page, 10);
  expect(await status(page)).toMatchObject({ link: 'armed', live: true });
  await expect(page.locator('#hud')).toContainText('input SPIDAR-H');
  expect(await page.evaluate(() => (window as unknown as { marker: number }).marker)).toBe(42);
  expect(errors).toEqual([]);
});

test('page hidden: DISARM at once and no FORCE after it; visible again: armed', async ({ page }) => {
  await openApp(page, EMULATED);
  await connect(page);
  await step(page, 20);
  const setVisibility = (state: 'hidden' | 'visible') =>
    page.evaluate((v) => {
      Object.defineProperty(document, 'visibilityState', { value: v, configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    }, state);
  await setVisibility('hidden');
  await step(page, 50);
  const frames = await page.evaluate(() => window.rvh.spidar.emulator!.received().map((f) => f.name));
  const disarm = frames.lastIndexOf('DISARM');
  expect(disarm).toBeGreaterThan(frames.indexOf('ARM'));
  expect(frames.slice(disarm + 1)).not.toContain('FORCE');
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.flags()?.armed)).toBe(false);
  expect((await status(page)).link).toBe('disarmed');
  await setVisibility('visible');
  await step(page, 10);
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.flags()?.armed)).toBe(true);
  expect((await status(page)).link).toBe('armed');
});

test('a stream of garbage bytes: errors counted on both sides, the app keeps running', async ({ page }) => {
  const errors = await openApp(page, EMULATED);
  await connect(page);
  await step(page, 20);
  await page.evaluate(() => {
    window.rvh.spidar.emulator!.injectGarbage(20_000, 'to-host');
    window.rvh.spidar.emulator!.injectGarbage(3_000, 'to-device');
  });
  await step(page, 100);
  const s = await status(page);
  expect(s.frameErrors).toBeGreaterThan(0);
  expect(s.deviceRxErrors).toBeGreaterThan(0);
  expect(s).toMatchObject({ link: 'armed', live: true });
  const frames = s.codec!.frames;
  await step(page, 100);
  expect((await status(page)).codec!.frames - frames).toBeGreaterThanOrEqual(45);
  await expect(page.locator('#hud')).toContainText(`frame errors ${s.frameErrors}`);
  expect(errors).toEqual([]);
});

test('a device of another protocol version is refused with a clear message', async ({ page }) => {
  await openApp(page, EMULATED);
  await page.evaluate(() => window.rvh.spidar.emulator!.setFirmwareVersion(2));
  await connect(page);
  await step(page, 20);
  await expect(page.locator('#messages')).toContainText(
    'The SPIDAR-H speaks protocol version 2; this page speaks version 1',
  );
  expect(await status(page)).toMatchObject({ link: 'failed', live: false });
  expect(await controlFrames(page)).toEqual(['HELLO']);
  await expect(page.locator('#hud')).toContainText('input mouse');
});

test('under the real-time clock the emulated device streams on its own clock, and the mouse moves its grips', async ({
  page,
}) => {
  const errors = await openApp(page, 'seed=7&predict=off&device=emulated');
  await page.click('#spidar-connect');
  await expect.poll(async () => (await status(page)).live, { timeout: 30_000 }).toBe(true);
  await expect.poll(async () => (await status(page)).stateRateHz).toBeGreaterThan(100);
  // The demo without a device: the pointer's hand target, mapped back through the calibration, places the grip.
  const aim = await page.evaluate(() => {
    const s = window.rvh.state();
    const p: [number, number, number] = [
      s.avatar.waist.pos[0] - window.rvh.settings.mouseDepthM,
      s.avatar.right_hand.pos[1] - 0.1,
      s.avatar.right_hand.pos[2] + 0.1,
    ];
    return { screen: window.rvh.screenPoint(p), home: window.rvh.spidar.emulator!.home('right') };
  });
  await page.mouse.move(aim.screen.x, aim.screen.y);
  await expect
    .poll(async () => distance(await page.evaluate(() => window.rvh.spidar.emulator!.grip('right')), aim.home))
    .toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
});

test('20 back-to-back unplug/replug: the link ends armed, never failed, with no "in use" message', async ({ page }) => {
  const errors = await openApp(page, EMULATED);
  await connect(page);
  await step(page, 50);
  const links = await page.evaluate(async () => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    for (let i = 0; i < 20; i++) {
      emu.unplug();
      emu.replug();
    }
    const seen: string[] = [];
    for (let ms = 0; ms < 50; ms++) {
      await rvh.step(1);
      seen.push(rvh.spidar.status().link);
    }
    return seen;
  });
  expect(links).not.toContain('failed');
  expect(await status(page)).toMatchObject({ link: 'armed', live: true, armed: true });
  await expect(page.locator('#hud')).toContainText('SPIDAR-H armed');
  await expect(page.locator('#hud')).toContainText('input SPIDAR-H');
  await expect(page.locator('#messages')).not.toContainText('another program');
  await expect(page.locator('#messages')).not.toContainText('could not be opened');
  // The storm cost one open, not twenty.
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.openCount)).toBe(2);
  expect(errors).toEqual([]);
});

test('a port another program holds: retried after 0.25, 0.5, 1, 2 s with one message; connects once it is free; Disconnect stops it', async ({
  page,
}) => {
  await openApp(page, EMULATED);
  // The page logs each message once when it first shows it (repeats merge on the page).
  const logged: string[] = [];
  page.on('console', (m) => logged.push(m.text()));
  await page.evaluate(() => window.rvh.spidar.emulator!.setPortBusy(true));
  await page.click('#spidar-connect');
  await expect.poll(async () => (await status(page)).link).toBe('retrying');
  await expect(page.locator('#messages .msg', { hasText: 'could not be opened' })).toHaveText(
    'The serial port could not be opened (Failed to open serial port.); another program or tab may be using it. ' +
      'Trying again while the SPIDAR-H stays plugged in (Disconnect stops it).',
  );
  await expect(page.locator('#hud')).toContainText('SPIDAR-H retrying');
  await expect(page.locator('#spidar-connect')).toHaveText('Disconnect SPIDAR-H');
  /** Simulated ms after the first try at which the page opened the port again. */
  const tries = await page.evaluate(async () => {
    const rvh = window.rvh;
    const emu = rvh.spidar.emulator!;
    const at: number[] = [];
    let seen = emu.openCount;
    for (let ms = 1; ms <= 1800; ms++) {
      await rvh.step(1);
      if (emu.openCount !== seen) at.push(ms);
      seen = emu.openCount;
    }
    return at;
  });
  expect(tries).toEqual([250, 750, 1750]);
  // One message for the four failed opens, not one each.
  expect(logged.filter((t) => t.includes('could not be opened'))).toHaveLength(1);
  await page.evaluate(() => window.rvh.spidar.emulator!.setPortBusy(false));
  // The next try, 2 s after the last, finds it free.
  await step(page, 1940);
  expect((await status(page)).link).toBe('retrying');
  await step(page, 70);
  expect(await status(page)).toMatchObject({ link: 'armed', live: true });

  // Held again after an unplug: Disconnect ends the retries.
  await page.evaluate(() => {
    const emu = window.rvh.spidar.emulator!;
    emu.unplug();
    emu.setPortBusy(true);
    emu.replug();
  });
  await expect.poll(async () => (await status(page)).link).toBe('retrying');
  await page.click('#spidar-connect');
  expect((await status(page)).link).toBe('disconnected');
  await expect(page.locator('#spidar-connect')).toHaveText('Connect SPIDAR-H');
  const opens = await page.evaluate(() => window.rvh.spidar.emulator!.openCount);
  await page.evaluate(() => window.rvh.spidar.emulator!.setPortBusy(false));
  await step(page, 5000);
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.openCount)).toBe(opens);
});

test('after a watchdog trip the HUD shows disarmed with the device’s next STATE, not armed for 500 ms', async ({
  page,
}) => {
  await openApp(page, EMULATED);
  await connect(page);
  await step(page, 20);
  // The page stalls past the watchdog twice within 500 ms: the first trip re-arms at once, the second must wait.
  const stall = () => page.evaluate(() => window.rvh.spidar.emulator!.advance(150));
  await stall();
  await step(page, 10);
  expect(await status(page)).toMatchObject({ link: 'armed', armed: true });
  await stall();
  expect(await page.evaluate(() => window.rvh.spidar.emulator!.flags()?.armed)).toBe(false);
  await step(page, 2);
  expect(await status(page)).toMatchObject({ link: 'disarmed', armed: false });
  await expect(page.locator('#hud')).toContainText('SPIDAR-H disarmed');
  await expect(page.locator('#hud')).toContainText('watchdog trips 2');
  await step(page, 500);
  expect(await status(page)).toMatchObject({ link: 'armed', armed: true });
  await expect(page.locator('#hud')).toContainText('SPIDAR-H armed');
  const forces = await page.evaluate(() => window.rvh.spidar.emulator!.forces());
  const norm = (v: number[]) => Math.hypot(v[0], v[1], v[2]);
  for (const f of forces)
    for (const v of [f.right, f.left]) expect(v.every(Number.isFinite) && norm(v) <= MAX_FORCE_N + 1e-4).toBe(true);
});

test('a calibration import out of range, or one the browser cannot save, changes nothing and says why', async ({
  page,
}) => {
  await openApp(page, EMULATED);
  await connect(page);
  await step(page, 20);
  const before = (await page.evaluate(() => window.rvh.spidar.calibration()))!;
  const upload = (name: string, cal: unknown) =>
    page.setInputFiles('#spidar-import', {
      name,
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(cal)),
    });
  await upload('huge.json', { ...before, geometry: { ...before.geometry, metresPerCount: 1e300 } });
  await expect(page.locator('#messages')).toContainText(
    'The calibration in huge.json was not used: geometry.metresPerCount must be from 3.9e-7 to 3.9e-4 m per count ' +
      '(a 5–50 mm pulley, 400–40000 counts a turn); got 1e+300.',
  );
  expect(await page.evaluate(() => window.rvh.spidar.calibration())).toEqual(before);
  const targets = (await status(page)).targets!;
  expect(distance(targets.right!, [0, 0, 0])).toBeLessThan(5);

  const moved = {
    ...before,
    homeDevice: [[0.2, 0.3, 0.1], before.homeDevice[1]],
    calibratedAt: '2026-01-01T00:00:00Z',
  };
  const stored = await page.evaluate(() => localStorage.getItem('rvh.spidar.calibrations.v1'));
  await page.evaluate(() => {
    Storage.prototype.setItem = () => {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await upload('full.json', moved);
  await expect(page.locator('#messages')).toContainText(
    'The calibration in full.json was not used: it could not be saved in this browser (The quota has been exceeded.), so it was not applied.',
  );
  expect(await page.evaluate(() => window.rvh.spidar.calibration())).toEqual(before);
  expect(await page.evaluate(() => localStorage.getItem('rvh.spidar.calibrations.v1'))).toBe(stored);
});

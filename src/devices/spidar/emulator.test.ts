// The emulated device's Web Serial semantics, which the driver relies on behaving like Chromium's.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { SpidarEmulator } from './emulator/emulator';
import { nodeSpidarModule } from './node-core';
import { encodeMessage } from './codec';
import { SpidarCore } from './core';

let module: WebAssembly.Module;
beforeAll(async () => {
  module = await nodeSpidarModule();
});
// Node has no (or no user-activation-aware) navigator; the tests put one in place and restore the original.
const original = Object.getOwnPropertyDescriptor(globalThis, 'navigator');
afterEach(() => {
  if (original) Object.defineProperty(globalThis, 'navigator', original);
  else Reflect.deleteProperty(globalThis, 'navigator');
});

const emulator = () => SpidarEmulator.create(module, { clock: 'manual', seed: 5 });

describe('emulated navigator.serial', () => {
  it('requestPort needs a user gesture and a port passing the filters; getPorts lists granted ports', async () => {
    const emu = await emulator();
    Object.defineProperty(globalThis, 'navigator', {
      value: { userActivation: { isActive: false } },
      configurable: true,
    });
    await expect(emu.serial.requestPort()).rejects.toMatchObject({ name: 'SecurityError' });
    Object.defineProperty(globalThis, 'navigator', {
      value: { userActivation: { isActive: true } },
      configurable: true,
    });
    await expect(emu.serial.requestPort({ filters: [{ usbVendorId: 0x1234 }] })).rejects.toMatchObject({
      name: 'NotFoundError',
    });
    expect(await emu.serial.getPorts()).toEqual([]);
    const port = await emu.serial.requestPort({ filters: [{ usbVendorId: 0x0483, usbProductId: 0x5740 }] });
    expect(await emu.serial.getPorts()).toEqual([port]);
    emu.unplug();
    expect(await emu.serial.getPorts()).toEqual([]);
  });

  it('open checks its options and refuses a second open; close refuses locked streams', async () => {
    const emu = await emulator();
    const port = await emu.serial.requestPort();
    await expect(port.open({ baudRate: 0 })).rejects.toBeInstanceOf(TypeError);
    await port.open({ baudRate: 921600 });
    await expect(port.open({ baudRate: 921600 })).rejects.toMatchObject({ name: 'InvalidStateError' });
    const reader = port.readable!.getReader();
    expect(() => port.readable!.getReader()).toThrow();
    await expect(port.close()).rejects.toBeInstanceOf(TypeError);
    reader.releaseLock();
    await port.close();
    expect(port.readable).toBeNull();
    await expect(port.close()).rejects.toMatchObject({ name: 'InvalidStateError' });
  });

  it('delivers the device’s bytes in chunks of at most bufferSize, and fails the streams with a NetworkError when unplugged', async () => {
    const emu = await emulator();
    const events: string[] = [];
    emu.serial.addEventListener('disconnect', () => events.push('disconnect'));
    emu.serial.addEventListener('connect', () => events.push('connect'));
    const port = await emu.serial.requestPort();
    await port.open({ baudRate: 115200, bufferSize: 16 });
    const codec = await SpidarCore.instantiate(module);
    const writer = port.writable!.getWriter();
    await writer.write(encodeMessage(codec, 'HELLO', 0, { version: 1 }));
    await emu.advance(1);
    const reader = port.readable!.getReader();
    const sizes: number[] = [];
    let total = 0;
    while (total < 154 + 105) {
      const { value } = await reader.read();
      sizes.push(value!.length);
      total += value!.length;
    }
    expect(Math.max(...sizes)).toBeLessThanOrEqual(16);
    expect(new Set(sizes).size).toBeGreaterThan(1);
    const pending = reader.read();
    emu.unplug();
    await expect(pending).rejects.toMatchObject({ name: 'NetworkError' });
    await expect(writer.write(Uint8Array.of(0))).rejects.toMatchObject({ name: 'NetworkError' });
    expect(port.connected).toBe(false);
    emu.replug();
    expect(events).toEqual(['disconnect', 'connect']);
    expect(port.connected).toBe(true);
  });
});

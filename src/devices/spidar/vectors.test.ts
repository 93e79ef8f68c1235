// The shared vectors (wasm/vectors/spidar-vectors.json, also run by the C tests) read from TypeScript
// through the WASM codec and the TypeScript payload layouts, so page and device stay byte-compatible.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { decodeFrame, decodePayload, encodeMessage, encodePayload, layoutBytes, type MessageFields } from './codec';
import { SpidarCore, type Frame } from './core';
import type { Vec3 } from '../../math/vec';
import { lengthsFromCounts } from './calibration';
import { nodeSpidarModule } from './node-core';
import { MSG, PAYLOAD_BYTES, POSITION_STATUS, type MessageName } from './protocol';

interface VectorFrame {
  name: string;
  message: MessageName;
  type: number;
  seq: number;
  fields: Record<string, unknown>;
  payload_hex: string;
  wire_hex: string;
}
/** The parts of wasm/vectors/spidar-vectors.json that these tests read. */
interface Vectors {
  frames: VectorFrame[];
  bad_frames: { name: string; wire_hex: string; error: string }[];
  stream: {
    name: string;
    chunks_hex: string[];
    frames: { type: number; seq: number; payload_hex: string }[];
    counters: Record<string, number>;
  }[];
  geometry: { anchors: Vec3[][]; home: Vec3[]; metres_per_count: number };
  lengths_from_counts: { hand: number; counts: number[]; lengths: number[]; tolerance_m: number }[];
  position: {
    name: string;
    anchors: [number, number, number][];
    lengths: number[];
    grip_radius: number;
    status: string;
    position?: number[];
    tolerance_m?: number;
  }[];
  tension: {
    name: string;
    anchors: [number, number, number][];
    position: [number, number, number];
    force: [number, number, number];
    t_prev: number[];
    t_min: number;
    t_max: number;
    tensions: number[] | null;
    tolerance_n: number;
    clamped: boolean;
    fault: boolean;
  }[];
}
const vectors = JSON.parse(
  readFileSync(new URL('../../../wasm/vectors/spidar-vectors.json', import.meta.url), 'utf8'),
) as Vectors;
const frames = vectors.frames;
const fromHex = (s: string) => Uint8Array.from(Buffer.from(s, 'hex'));
const hex = (b: Uint8Array) => Buffer.from(b).toString('hex');

/** Vector decimals are packed as float32; compare them after the same rounding (integers exactly). */
const fround = (v: unknown): unknown =>
  Array.isArray(v)
    ? v.map(fround)
    : typeof v === 'number' && !Number.isInteger(v)
      ? Math.fround(v)
      : v && typeof v === 'object'
        ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, fround(x)]))
        : v;

let core: SpidarCore;
beforeAll(async () => {
  core = await SpidarCore.instantiate(await nodeSpidarModule());
});

describe('payload layouts', () => {
  it('have the protocol’s length for every message', () => {
    for (const name of Object.keys(MSG) as MessageName[]) expect(layoutBytes(name), name).toBe(PAYLOAD_BYTES[name]);
  });
  it('pack every vector’s fields to its payload and unpack them back', () => {
    for (const f of frames) {
      expect(MSG[f.message], f.name).toBe(f.type);
      const fields = f.fields as unknown as MessageFields[typeof f.message];
      expect(hex(encodePayload(f.message, fields)), f.name).toBe(f.payload_hex);
      expect(fround(decodePayload(f.message, fromHex(f.payload_hex))), f.name).toEqual(fround(f.fields));
    }
  });
  it('refuse a payload of the wrong length', () => {
    expect(decodePayload('STATE', new Uint8Array(98))).toBeUndefined();
    expect(decodeFrame({ type: MSG.PONG, seq: 3, payload: new Uint8Array(7) })).toEqual({
      kind: 'bad_length',
      name: 'PONG',
      seq: 3,
      length: 7,
    });
    expect(decodeFrame({ type: 0x7f, seq: 1, payload: new Uint8Array(0) })).toEqual({
      kind: 'unknown_type',
      type: 0x7f,
      seq: 1,
    });
  });
});

describe('WASM host codec', () => {
  it('frames every vector message byte for byte', () => {
    for (const f of frames) {
      const fields = f.fields as unknown as MessageFields[typeof f.message];
      expect(hex(encodeMessage(core, f.message, f.seq, fields)), f.name).toBe(f.wire_hex);
    }
  });
  it('decodes all vector frames from odd chunk sizes', () => {
    core.resetHost();
    const all = Uint8Array.from(frames.flatMap((f) => [...fromHex(f.wire_hex)]));
    const got: Frame[] = [];
    for (let at = 0, size = 1; at < all.length; at += size, size = ((size * 7) % 23) + 1)
      got.push(...core.feed(all.subarray(at, at + size)));
    expect(got.map((g) => [g.type, g.seq, hex(g.payload)])).toEqual(frames.map((f) => [f.type, f.seq, f.payload_hex]));
    for (const [i, g] of got.entries()) {
      const d = decodeFrame(g);
      expect(d.kind === 'message' && d.name, frames[i].name).toBe(frames[i].message);
    }
  });
  it('counts each bad frame under its cause and recovers at the next delimiter', () => {
    const good = frames.find((f) => f.message === 'PING')!;
    for (const b of vectors.bad_frames) {
      core.resetHost();
      const out = core.feed(Uint8Array.from([...fromHex(b.wire_hex), ...fromHex(good.wire_hex)]));
      expect(
        out.map((o) => o.type),
        b.name,
      ).toEqual([good.type]);
      const c = core.hostCounters();
      const byName: Record<string, number> = {
        bad_cobs: c.badCobs,
        bad_crc: c.badCrc,
        too_short: c.tooShort,
        oversize: c.oversize,
      };
      expect(byName[b.error], b.name).toBe(1);
    }
  });
  it('reproduces every stream vector: frames and counters', () => {
    for (const s of vectors.stream) {
      core.resetHost();
      const got = s.chunks_hex.flatMap((c) => core.feed(fromHex(c)));
      expect(
        got.map((g) => ({ type: g.type, seq: g.seq, payload_hex: hex(g.payload) })),
        s.name,
      ).toEqual(s.frames);
      const c = core.hostCounters();
      expect(
        { frames: c.frames, bad_cobs: c.badCobs, bad_crc: c.badCrc, too_short: c.tooShort, oversize: c.oversize },
        s.name,
      ).toEqual(s.counters);
    }
  });
  it('finds no frame in 100 kB of noise', () => {
    core.resetHost();
    const noise = new Uint8Array(100_000).map((_, i) => (i * 2654435761) >>> 24);
    expect(core.feed(noise)).toEqual([]);
    expect(core.hostCounters().frames).toBe(0);
  });
});

describe('WASM solvers and the TypeScript length model', () => {
  it('lengths from counts match the vectors', () => {
    const g = vectors.geometry;
    for (const c of vectors.lengths_from_counts) {
      const got = lengthsFromCounts(
        { anchors: g.anchors[c.hand], home: g.home[c.hand], metresPerCount: g.metres_per_count },
        c.counts,
      );
      got.forEach((l, i) => expect(Math.abs(l - c.lengths[i])).toBeLessThanOrEqual(c.tolerance_m));
    }
  });
  it('position vectors: status and position', () => {
    for (const c of vectors.position) {
      const r = core.solvePosition(c.anchors, c.lengths, c.grip_radius);
      expect(POSITION_STATUS[r.status], c.name).toBe(c.status);
      if (c.position)
        expect(Math.hypot(...c.position.map((v, k) => v - r.pos[k])), c.name).toBeLessThanOrEqual(c.tolerance_m!);
    }
  });
  it('tension vectors: flags, bounds and values', () => {
    for (const c of vectors.tension) {
      const r = core.solveTension(c.anchors, c.position, c.force, c.t_prev, c.t_min, c.t_max);
      expect([r.clamped, r.fault], c.name).toEqual([c.clamped, c.fault]);
      for (const t of r.tensionsN) expect(t >= Math.fround(c.t_min) && t <= Math.fround(c.t_max), c.name).toBe(true);
      if (c.tensions)
        r.tensionsN.forEach((t, i) => expect(Math.abs(t - c.tensions![i]), c.name).toBeLessThanOrEqual(c.tolerance_n));
    }
  });
});

// Exercises the committed WebAssembly module through its ABI, as the browser driver and
// emulator will: loads with no imports, host codec against the shared vectors, the
// solvers, and a device session (HELLO, CONFIG, ARM, FORCE, watchdog trip).
//   node wasm_module.mjs public/wasm/spidar_core.wasm wasm/vectors/spidar-vectors.json
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const [wasmPath, vectorsPath] = process.argv.slice(2);
const vectors = JSON.parse(readFileSync(vectorsPath, 'utf8'));
const { module, instance } = await WebAssembly.instantiate(readFileSync(wasmPath), {});
const x = instance.exports;
let checks = 0;
const check = (cond, msg) => {
  checks++;
  assert.ok(cond, msg);
};

check(WebAssembly.Module.imports(module).length === 0, 'no imports');
check(x.spidar_abi_version() === 1 && x.spidar_protocol_version() === 1, 'ABI and protocol version 1');
const mem = () => new Uint8Array(x.memory.buffer);
const hex = (bytes) => Buffer.from(bytes).toString('hex');
const fromHex = (s) => Uint8Array.from(Buffer.from(s, 'hex'));
const IO = 4096;

// ---- host codec ----
function encode(type, seq, payload) {
  mem().set(payload, x.spidar_host_payload_buffer());
  const n = x.spidar_host_encode(type, seq, payload.length);
  return mem().slice(x.spidar_host_out_buffer(), x.spidar_host_out_buffer() + n);
}
function feed(bytes) {
  // returns decoded frames
  const frames = [];
  for (let at = 0; at < bytes.length; at += IO) {
    const chunk = bytes.subarray(at, at + IO);
    mem().set(chunk, x.spidar_host_in_buffer());
    const count = x.spidar_host_feed(chunk.length);
    const view = new DataView(x.memory.buffer, x.spidar_host_frames_buffer());
    for (let i = 0, off = 0; i < count; i++) {
      const len = view.getUint16(off + 2, true);
      frames.push({
        type: view.getUint8(off),
        seq: view.getUint8(off + 1),
        payload: mem().slice(x.spidar_host_frames_buffer() + off + 4, x.spidar_host_frames_buffer() + off + 4 + len),
      });
      off += 4 + len;
    }
  }
  return frames;
}
const counters = () => Array.from(new Uint32Array(x.memory.buffer, x.spidar_host_counters(), 5));

x.spidar_host_reset();
for (const f of vectors.frames)
  check(hex(encode(f.type, f.seq, fromHex(f.payload_hex))) === f.wire_hex, `encode ${f.name}`);
check(x.spidar_host_encode(1, 0, 241) === 0, 'payload over 240 bytes refused');
const all = Uint8Array.from(vectors.frames.flatMap((f) => [...fromHex(f.wire_hex)]));
let decoded = [];
for (let at = 0, size = 1; at < all.length; at += size, size = ((size * 7) % 23) + 1)
  decoded.push(...feed(all.subarray(at, at + size)));
check(decoded.length === vectors.frames.length, 'every vector frame decoded from odd chunks');
decoded.forEach((d, i) =>
  check(
    d.type === vectors.frames[i].type &&
      d.seq === vectors.frames[i].seq &&
      hex(d.payload) === vectors.frames[i].payload_hex,
    `decode ${vectors.frames[i].name}`,
  ),
);
for (const s of vectors.stream) {
  x.spidar_host_reset();
  const got = s.chunks_hex.flatMap((c) => feed(fromHex(c)));
  check(got.length === s.frames.length, `stream ${s.name}`);
  const [frames, bad_cobs, bad_crc, too_short, oversize] = counters();
  check(
    JSON.stringify({ frames, bad_cobs, bad_crc, too_short, oversize }) === JSON.stringify(s.counters),
    `counters ${s.name}`,
  );
}
x.spidar_host_reset();
const big = new Uint8Array(100000).map((_, i) => (i * 2654435761) >>> 24);
feed(big); // noise through the frames buffer bound
check(counters()[0] === 0, 'noise yields no frames');

// ---- solvers on the f32 scratch buffer ----
const f32 = () => new Float32Array(x.memory.buffer, x.spidar_f32_buffer(), 64);
const statusNames = ['ok', 'singular', 'not_converged', 'residual', 'outside', 'bad_input'];
for (const c of vectors.position) {
  const a = f32();
  a.set(c.anchors.flat(), 0);
  a.set(c.lengths, 12);
  a[16] = c.grip_radius;
  const status = x.spidar_position_solve();
  check(statusNames[status] === c.status, `position ${c.name}: ${statusNames[status]}`);
  if (c.position)
    check(Math.hypot(...c.position.map((v, k) => v - f32()[32 + k])) <= c.tolerance_m, `position ${c.name}`);
}
for (const c of vectors.tension) {
  const a = f32();
  a.set(c.anchors.flat(), 0);
  a.set(c.position, 12);
  a.set(c.force, 15);
  a.set(c.t_prev, 18);
  a[22] = c.t_min;
  a[23] = c.t_max;
  const flags = x.spidar_tension_solve();
  check(Boolean(flags & 1) === c.clamped && Boolean(flags & 2) === c.fault, `tension ${c.name} flags`);
  const t = Array.from(f32().subarray(32, 36));
  check(
    t.every((v) => v >= Math.fround(c.t_min) && v <= Math.fround(c.t_max)),
    `tension ${c.name} bounds`,
  );
  if (c.tensions)
    check(
      t.every((v, i) => Math.abs(v - c.tensions[i]) <= c.tolerance_n),
      `tension ${c.name} values`,
    );
}

// ---- emulated device ----
x.spidar_dev_init(0x53504431);
x.spidar_host_reset();
let now = 5000000;
let hostSeq = 0;
const toDevice = [];
const send = (type, payload = []) => toDevice.push(...encode(type, hostSeq++, Uint8Array.from(payload)));
const tensions = () => Array.from(new Float32Array(x.memory.buffer, x.spidar_dev_tension_buffer(), 8));
const received = [];
function tick(ms = 1) {
  for (let i = 0; i < ms; i++) {
    const bytes = Uint8Array.from(toDevice.splice(0, IO));
    mem().set(bytes, x.spidar_dev_rx_buffer());
    const n = x.spidar_dev_step(now >>> 0, bytes.length);
    received.push(...feed(mem().slice(x.spidar_dev_tx_buffer(), x.spidar_dev_tx_buffer() + n)));
    const t = tensions();
    check(
      t.every((v) => Number.isFinite(v) && v >= 0.5 && v <= 20),
      'device tensions within bounds',
    );
    now += 1000;
  }
}
const f32le = (...vs) => {
  const b = Buffer.alloc(4 * vs.length);
  vs.forEach((v, i) => b.writeFloatLE(v, 4 * i));
  return [...b];
};
const u16le = (v) => [v & 0xff, v >> 8];
const ofType = (type) => received.filter((f) => f.type === type);

const enc = () => new Int32Array(x.memory.buffer, x.spidar_dev_enc_buffer(), 8);
x.spidar_dev_counts_from_position(1, 1e30, 0, 0); // absurd input must not trap
check(enc()[4] === 2147483647, 'counts saturate');
x.spidar_dev_counts_from_position(1, NaN, 0, 0);
check(enc()[4] === -2147483648, 'NaN position gives defined counts');
x.spidar_dev_counts_from_position(1, -0.25, 0.35, 0);
x.spidar_dev_counts_from_position(0, 0.1, 0.45, 0.05); // the emulated right grip moved a little
send(0x01, [1]);
send(0x02, [...f32le(0.5, 20), ...u16le(100), ...u16le(500)]);
send(0x03);
tick(2);
check(ofType(0x81).length === 1 && ofType(0x81)[0].payload.length === 148, 'HELLO -> INFO');
check(ofType(0x84).length === 2, 'CONFIG and ARM acknowledged');
send(0x05, f32le(0, 0, 5, 0, 0, 0));
tick(10);
const state = ofType(0x82).at(-1).payload;
const sv = new DataView(state.buffer, state.byteOffset);
const pos0 = [68, 72, 76].map((o) => sv.getFloat32(o, true));
check(
  Math.hypot(pos0[0] - 0.1, pos0[1] - 0.45, pos0[2] - 0.05) < 1e-4,
  `STATE position of the emulated grip (${pos0})`,
);
check((sv.getUint16(92, true) & 1) === 1, 'STATE: armed');
check(
  tensions()
    .slice(0, 4)
    .some((v) => v > 1),
  'FORCE drives hand 0',
);
tick(120);
check(
  ofType(0x86).some((f) => f.payload[0] === 2),
  'no FORCE for 100 ms -> FAULT(watchdog)',
);
check(
  tensions().every((v) => v === 0.5),
  'tripped: all t_min',
);
console.log(`wasm module: ${checks} checks passed`);

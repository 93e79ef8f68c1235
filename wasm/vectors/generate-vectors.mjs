// Generates spidar-vectors.json, the shared test vectors of the SPIDAR-H protocol and
// solvers, with an implementation independent of the C core (double precision, written
// from docs/spidar-protocol.md). The C tests and the TypeScript driver tests both read
// the JSON; this script only makes it.
//   node generate-vectors.mjs          rewrite spidar-vectors.json
//   node generate-vectors.mjs --check  exit 1 if the file differs from what it would write
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const OUT = join(dirname(fileURLToPath(import.meta.url)), 'spidar-vectors.json');

// ---- bytes ----
const hex = (bytes) => Buffer.from(bytes).toString('hex');
const fromHex = (s) => [...Buffer.from(s, 'hex')];

function crc16(bytes) {
  // CRC-16/CCITT-FALSE, bit by bit
  let crc = 0xffff;
  for (const b of bytes) {
    crc ^= b << 8;
    for (let i = 0; i < 8; i++) crc = crc & 0x8000 ? ((crc << 1) ^ 0x1021) & 0xffff : (crc << 1) & 0xffff;
  }
  return crc;
}

function cobsEncode(data) {
  // blocks of up to 254 non-zero bytes, each led by its length + 1
  const out = [];
  let block = [];
  const flush = () => {
    out.push(block.length + 1, ...block);
    block = [];
  };
  for (let i = 0; i < data.length; i++) {
    if (data[i] === 0) {
      flush();
      continue;
    }
    block.push(data[i]);
    if (block.length === 254 && i + 1 < data.length) flush();
  }
  flush();
  return out;
}

function frameWire(type, seq, payload) {
  const raw = [type, seq, ...payload];
  const crc = crc16(raw);
  return [...cobsEncode([...raw, crc & 0xff, crc >> 8]), 0];
}

class Writer {
  constructor() {
    this.bytes = [];
  }
  u8(v) {
    this.bytes.push(v & 0xff);
    return this;
  }
  u16(v) {
    return this.u8(v).u8(v >> 8);
  }
  u32(v) {
    return this.u16(v & 0xffff).u16(v >>> 16);
  }
  i32(v) {
    return this.u32(v >>> 0);
  }
  f32(v) {
    const b = Buffer.alloc(4);
    b.writeFloatLE(v);
    this.bytes.push(...b);
    return this;
  }
  f32s(vs) {
    vs.flat(3).forEach((v) => this.f32(v));
    return this;
  }
}

// ---- messages, field layouts as in docs/spidar-protocol.md ----
const T = {
  HELLO: 1,
  CONFIG: 2,
  ARM: 3,
  DISARM: 4,
  FORCE: 5,
  PING: 6,
  INFO: 0x81,
  STATE: 0x82,
  PONG: 0x83,
  ACK: 0x84,
  NAK: 0x85,
  FAULT: 0x86,
};
const pack = {
  HELLO: (m) => new Writer().u8(m.version),
  CONFIG: (m) => new Writer().f32(m.t_min).f32(m.t_max).u16(m.watchdog_ms).u16(m.stream_hz),
  ARM: () => new Writer(),
  DISARM: () => new Writer(),
  FORCE: (m) => new Writer().f32s(m.force),
  PING: (m) => new Writer().u32(m.token),
  INFO: (m) =>
    new Writer()
      .u8(m.version)
      .u8(m.hands)
      .u8(m.wires_per_hand)
      .u8(0)
      .u32(m.device_id)
      .u16(m.loop_hz)
      .u16(m.max_payload)
      .f32(m.metres_per_count)
      .f32(m.grip_radius)
      .f32(m.tension_floor)
      .f32(m.tension_ceiling)
      .f32s(m.anchors)
      .f32s(m.home),
  STATE: (m) => {
    const w = new Writer().u32(m.time_us);
    m.enc.forEach((c) => w.i32(c));
    return w
      .f32s(m.tension)
      .f32s(m.pos)
      .u16(m.flags)
      .u8(m.pos_status[0])
      .u8(m.pos_status[1])
      .u16(m.rx_errors)
      .u8(m.last_force_seq);
  },
  PONG: (m) => new Writer().u32(m.token).u32(m.time_us),
  ACK: (m) => new Writer().u8(m.type).u8(m.seq),
  NAK: (m) => new Writer().u8(m.type).u8(m.seq).u8(m.reason),
  FAULT: (m) => new Writer().u8(m.code).u16(m.detail),
};

const geometry = {
  anchors: [
    [
      [1, 1, 1],
      [1, -1, -1],
      [-1, 1, -1],
      [-1, -1, 1],
    ],
    [
      [-1, -1, -1],
      [-1, 1, 1],
      [1, -1, 1],
      [1, 1, -1],
    ],
  ],
  home: [
    [0.25, 0.35, 0],
    [-0.25, 0.35, 0],
  ],
  metres_per_count: 3.14159265e-5,
  grip_radius: 0.03,
  tension_floor: 0.1,
  tension_ceiling: 25,
};

function message(name, msg, seq, fields) {
  const payload = pack[msg](fields).bytes;
  return {
    name,
    message: msg,
    type: T[msg],
    seq,
    fields,
    payload_hex: hex(payload),
    wire_hex: hex(frameWire(T[msg], seq, payload)),
  };
}

const frames = [
  message('HELLO v1', 'HELLO', 0, { version: 1 }),
  message('CONFIG defaults', 'CONFIG', 1, { t_min: 0.5, t_max: 20, watchdog_ms: 100, stream_hz: 500 }),
  message('ARM', 'ARM', 2, {}),
  message('FORCE both hands', 'FORCE', 3, {
    force: [
      [1.5, -2.25, 0],
      [0, 0.125, -4],
    ],
  }),
  message('FORCE zero (payload of zeros)', 'FORCE', 4, {
    force: [
      [0, 0, 0],
      [0, 0, 0],
    ],
  }),
  message('DISARM, seq wrapped', 'DISARM', 255, {}),
  message('PING', 'PING', 7, { token: 0xdeadbeef }),
  message('INFO default geometry', 'INFO', 0, {
    version: 1,
    hands: 2,
    wires_per_hand: 4,
    device_id: 0x5350_4431,
    loop_hz: 1000,
    max_payload: 240,
    metres_per_count: geometry.metres_per_count,
    grip_radius: geometry.grip_radius,
    tension_floor: geometry.tension_floor,
    tension_ceiling: geometry.tension_ceiling,
    anchors: geometry.anchors,
    home: geometry.home,
  }),
  message('STATE armed, hand 1 clamped', 'STATE', 42, {
    time_us: 123456789,
    enc: [0, 1, -1, 1000, -1000, 2147483647, -2147483648, 42],
    tension: [0.5, 0.75, 1, 2.5, 20, 0.5, 0.5, 0.5],
    pos: [
      [0.25, 0.375, 0],
      [-0.25, 0.5, -0.125],
    ],
    flags: 0x0055,
    pos_status: [0, 4],
    rx_errors: 3,
    last_force_seq: 41,
  }),
  message('PONG', 'PONG', 9, { token: 0xdeadbeef, time_us: 4000000000 }),
  message('ACK CONFIG', 'ACK', 10, { type: T.CONFIG, seq: 1 }),
  message('NAK ARM without CONFIG', 'NAK', 11, { type: T.ARM, seq: 2, reason: 5 }),
  message('FAULT watchdog', 'FAULT', 12, { code: 2, detail: 101 }),
];

// ---- CRC and COBS ----
const ascii = (s) => [...Buffer.from(s, 'ascii')];
const crcCases = [
  ['check string', ascii('123456789')],
  ['empty', []],
  ['single zero', [0]],
  ['HELLO v1 header+payload', [1, 0, 1]],
  ['all 0xFF x4', [0xff, 0xff, 0xff, 0xff]],
].map(([name, data]) => ({ name, data_hex: hex(data), crc: crc16(data) }));

const range = (a, b) => Array.from({ length: b - a + 1 }, (_, i) => a + i);
const cobsCases = [
  ['empty', []],
  ['one zero', [0x00]],
  ['two zeros', [0x00, 0x00]],
  ['zero inside', [0x11, 0x22, 0x00, 0x33]],
  ['no zero', [0x11, 0x22, 0x33, 0x44]],
  ['trailing zeros', [0x11, 0x00, 0x00, 0x00]],
  ['01..FE (254 non-zero, no trailing code)', range(1, 254)],
  ['00 01..FE', [0, ...range(1, 254)]],
  ['01..FF (255 non-zero)', range(1, 255)],
  ['02..FF 00', [...range(2, 255), 0]],
  ['03..FF 00 01', [...range(3, 255), 0, 1]],
].map(([name, data]) => ({ name, decoded_hex: hex(data), encoded_hex: hex(cobsEncode(data)) }));

const cobsInvalid = [
  ['block runs past the end', [0x05, 0x11, 0x22]],
  ['zero byte inside', [0x03, 0x11, 0x00]],
  ['zero code byte', [0x00]],
].map(([name, bytes]) => ({ name, encoded_hex: hex(bytes) }));

// ---- bad frames and stream cases ----
function corruptCrcWire() {
  const raw = [T.PING, 7, 0xef, 0xbe, 0xad, 0xde];
  const crc = crc16(raw) ^ 0x0001;
  return [...cobsEncode([...raw, crc & 0xff, crc >> 8]), 0];
}
const badFrames = [
  { name: 'CRC off by one bit', wire_hex: hex(corruptCrcWire()), error: 'bad_crc' },
  { name: 'COBS block past the end', wire_hex: '05112200', error: 'bad_cobs' },
  { name: 'three bytes: shorter than type+seq+crc', wire_hex: hex([...cobsEncode([1, 2, 3]), 0]), error: 'too_short' },
  { name: '246 non-zero bytes before the delimiter', wire_hex: hex([...Array(246).fill(0x01), 0]), error: 'oversize' },
];

const ping = fromHex(frames.find((f) => f.message === 'PING').wire_hex);
const hello = fromHex(frames[0].wire_hex);
const force = fromHex(frames[3].wire_hex);
const expectFrame = (f) => ({ type: f.type, seq: f.seq, payload_hex: f.payload_hex });
const counters = (c) => ({ frames: 0, bad_cobs: 0, bad_crc: 0, too_short: 0, oversize: 0, ...c });
const streams = [
  {
    name: 'two frames in one chunk',
    chunks: [[...hello, ...ping]],
    frames: [frames[0], frames[6]],
    counters: counters({ frames: 2 }),
  },
  { name: 'byte by byte', chunks: force.map((b) => [b]), frames: [frames[3]], counters: counters({ frames: 1 }) },
  {
    name: 'leading and repeated delimiters are idle',
    chunks: [[0, 0, 0], hello, [0, 0]],
    frames: [frames[0]],
    counters: counters({ frames: 1 }),
  },
  {
    name: 'split across the delimiter',
    chunks: [ping.slice(0, -1), ping.slice(-1)],
    frames: [frames[6]],
    counters: counters({ frames: 1 }),
  },
  {
    name: 'garbage without delimiter merges into the next frame',
    chunks: [[0x42, 0x43], hello, ping],
    frames: [frames[6]],
    counters: counters({ frames: 1, bad_cobs: 1 }),
  },
  {
    name: 'bad CRC then a good frame',
    chunks: [corruptCrcWire(), ping],
    frames: [frames[6]],
    counters: counters({ frames: 1, bad_crc: 1 }),
  },
  {
    name: 'oversize run then resync',
    chunks: [Array(300).fill(0x07), [0], hello],
    frames: [frames[0]],
    counters: counters({ frames: 1, oversize: 1 }),
  },
].map((s) => ({
  name: s.name,
  chunks_hex: s.chunks.map(hex),
  frames: s.frames.map(expectFrame),
  counters: s.counters,
}));

// ---- geometry: encoder counts to lengths ----
const sub = (a, b) => a.map((v, i) => v - b[i]);
const norm = (a) => Math.hypot(...a);
const lengthsFromCounts = [
  [0, [0, 0, 0, 0]],
  [0, [1000, -2000, 0, 12345]],
  [1, [-50000, 25000, 7, -7]],
].map(([hand, counts]) => ({
  hand,
  counts,
  lengths: geometry.anchors[hand].map(
    (a, w) => norm(sub(geometry.home[hand], a)) + counts[w] * geometry.metres_per_count,
  ),
  tolerance_m: 1e-6,
}));

// ---- position ----
const lengthsAt = (anchors, p) => anchors.map((a) => norm(sub(p, a)));
const positionCase = (
  name,
  hand,
  p,
  status,
  lengths = lengthsAt(geometry.anchors[hand], p),
  anchors = geometry.anchors[hand],
) => ({
  name,
  anchors,
  grip_radius: geometry.grip_radius,
  lengths,
  status,
  ...(status === 'ok' ? { position: p, tolerance_m: 1e-4 } : {}),
});
const coplanar = [
  [1, 1, 0],
  [1, -1, 0],
  [-1, 1, 0],
  [-1, -1, 0],
];
const position = [
  positionCase('right hand at home', 0, [0.25, 0.35, 0], 'ok'),
  positionCase('left hand at home', 1, [-0.25, 0.35, 0], 'ok'),
  positionCase('frame centre', 0, [0, 0, 0], 'ok'),
  positionCase('punch, far forward and high', 0, [0.1, 0.85, 0.4], 'ok'),
  positionCase('near a corner', 1, [-0.8, -0.8, -0.8], 'ok'),
  positionCase('outside the frame (x = 1.3 m)', 0, [1.3, 0.2, 0], 'outside'),
  positionCase('inside the frame but within the grip radius of a face', 0, [0.99, 0, 0], 'outside'),
  positionCase(
    'one wire 2 cm long: inconsistent lengths',
    0,
    null,
    'residual',
    lengthsAt(geometry.anchors[0], [0.2, 0.3, 0.1]).map((l, i) => (i === 2 ? l + 0.02 : l)),
  ),
  positionCase('coplanar anchors', 0, null, 'singular', [1.5, 1.5, 1.5, 1.5], coplanar),
  positionCase('negative length', 0, null, 'bad_input', [1, -1, 1, 1]),
];

// ---- tension ----
function nullVector(phi) {
  // phi: 3x4 (rows); n_i = (-1)^i det(phi without column i)
  const det3 = (m) =>
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const n = [0, 1, 2, 3].map((i) => (i % 2 ? -1 : 1) * det3(phi.map((row) => row.filter((_, j) => j !== i))));
  const s = n.reduce((a, b) => a + b, 0) > 0 ? 1 : -1;
  return n.map((v) => v * s);
}
function inv3(m) {
  const [a, b, c] = m[0],
    [d, e, f] = m[1],
    [g, h, i] = m[2];
  const A = e * i - f * h,
    B = -(d * i - f * g),
    C = d * h - e * g;
  const det = a * A + b * B + c * C;
  return [
    [A, -(b * i - c * h), b * f - c * e],
    [B, a * i - c * g, -(a * f - c * d)],
    [C, -(a * h - b * g), a * e - b * d],
  ].map((r) => r.map((v) => v / det));
}
// With eps, c -> 0 and a feasible force, the QP optimum is the least-norm t with Phi t = f
// inside the box: the minimum-norm solution plus the smallest positive multiple of the
// null vector that lifts every tension to t_min.
function exactTensions(anchors, p, f, tMin, tMax) {
  const u = anchors.map((a) => {
    const d = sub(a, p);
    const l = norm(d);
    return d.map((v) => v / l);
  });
  const phi = [0, 1, 2].map((k) => u.map((ui) => ui[k]));
  const ppt = phi.map((r) => phi.map((s) => r.reduce((acc, v, j) => acc + v * s[j], 0)));
  const y = inv3(ppt).map((r) => r.reduce((acc, v, j) => acc + v * f[j], 0));
  const t0 = u.map((ui) => ui.reduce((acc, v, k) => acc + v * y[k], 0));
  const n = nullVector(phi);
  const alpha = Math.max(...t0.map((t, i) => (tMin - t) / n[i]));
  const t = t0.map((v, i) => v + alpha * n[i]);
  if (Math.max(...t) > tMax) throw new Error('case is not feasible');
  return t;
}
const tensionCase = (name, p, f, expect) => {
  const anchors = geometry.anchors[0];
  const tMin = 0.5,
    tMax = 20;
  const exact = expect.exact ? exactTensions(anchors, p, f, tMin, tMax) : null;
  return {
    name,
    anchors,
    position: p,
    force: f,
    t_prev: exact ?? [tMin, tMin, tMin, tMin],
    t_min: tMin,
    t_max: tMax,
    tensions: exact,
    tolerance_n: exact ? 2e-3 : null,
    clamped: expect.clamped,
    fault: expect.fault ?? false,
  };
};
const tension = [
  tensionCase('zero force at the centre: all t_min', [0, 0, 0], [0, 0, 0], { exact: true, clamped: false }),
  tensionCase('5 N up at the centre', [0, 0, 0], [0, 0, 5], { exact: true, clamped: false }),
  tensionCase('3 N mixed at home', [0.25, 0.35, 0], [3, -2, 1], { exact: true, clamped: false }),
  tensionCase('8 N toward the user at a punch position', [0.1, 0.6, 0.2], [0, -8, 0], { exact: true, clamped: false }),
  tensionCase('zero force off centre', [0.2, -0.1, 0.3], [0, 0, 0], { exact: true, clamped: false }),
  tensionCase('200 N: beyond t_max, clamped', [0, 0, 0], [200, 0, 0], { exact: false, clamped: true }),
  tensionCase('grip on an anchor: fault, all t_min', [1, 1, 1], [1, 0, 0], {
    exact: false,
    clamped: true,
    fault: true,
  }),
];

const vectors = {
  format: 'spidar-vectors',
  protocol_version: 1,
  notes: [
    'Generated by wasm/vectors/generate-vectors.mjs; the protocol is docs/spidar-protocol.md.',
    'Bytes are lowercase hex strings. wire_hex is a complete frame on the wire: COBS body and the 0x00 delimiter; cobs encoded_hex has no delimiter.',
    'Float fields are decimals; pack them as float32 (round to nearest) and compare unpacked values with Math.fround(field).',
    'Position lengths are anchor-to-grip-centre distances in metres; position status names: ok, singular, not_converged, residual, outside, bad_input (codes 0..5).',
    'Tension cases use t_prev = the expected tensions (when given) so the smoothing term does not bias the check; the expected values are the eps -> 0 limit, hence tolerance_n; tensions null means only the flags and the bounds are checked.',
  ],
  crc16: crcCases,
  cobs: cobsCases,
  cobs_invalid: cobsInvalid,
  frames,
  bad_frames: badFrames,
  stream: streams,
  geometry,
  lengths_from_counts: lengthsFromCounts,
  position,
  tension,
};

const text = JSON.stringify(vectors, null, 1) + '\n';
if (process.argv.includes('--check')) {
  const current = readFileSync(OUT, 'utf8');
  if (current !== text) {
    console.error(`${OUT} is not what generate-vectors.mjs produces; run it and commit the result`);
    process.exit(1);
  }
  console.log('spidar-vectors.json is up to date');
} else {
  writeFileSync(OUT, text);
  console.log(`wrote ${OUT}`);
}

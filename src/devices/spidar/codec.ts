// Message payloads of protocol v1 (§2), packed and unpacked from one table of layouts. Framing (COBS,
// CRC) is the C core's (core.ts); this file only turns fields into payload bytes and back. Field names
// are the protocol document's, verbatim, so a payload can be checked against it and the shared vectors.
import type { Frame, SpidarCore } from './core';
import { MSG, PAYLOAD_BYTES, messageName, type MessageName } from './protocol';

type Scalar = 'u8' | 'u16' | 'u32' | 'i32' | 'f32';
/** name, type, and for arrays their shape; 'pad' bytes are reserved (sent as 0, not decoded). */
type FieldSpec = readonly [name: string, type: Scalar | 'pad', shape?: readonly number[]];

const LAYOUTS: Record<MessageName, readonly FieldSpec[]> = {
  HELLO: [['version', 'u8']],
  CONFIG: [
    ['t_min', 'f32'],
    ['t_max', 'f32'],
    ['watchdog_ms', 'u16'],
    ['stream_hz', 'u16'],
  ],
  ARM: [],
  DISARM: [],
  FORCE: [['force', 'f32', [2, 3]]],
  PING: [['token', 'u32']],
  INFO: [
    ['version', 'u8'],
    ['hands', 'u8'],
    ['wires_per_hand', 'u8'],
    ['reserved', 'pad'],
    ['device_id', 'u32'],
    ['loop_hz', 'u16'],
    ['max_payload', 'u16'],
    ['metres_per_count', 'f32'],
    ['grip_radius', 'f32'],
    ['tension_floor', 'f32'],
    ['tension_ceiling', 'f32'],
    ['anchors', 'f32', [2, 4, 3]],
    ['home', 'f32', [2, 3]],
  ],
  STATE: [
    ['time_us', 'u32'],
    ['enc', 'i32', [8]],
    ['tension', 'f32', [8]],
    ['pos', 'f32', [2, 3]],
    ['flags', 'u16'],
    ['pos_status', 'u8', [2]],
    ['rx_errors', 'u16'],
    ['last_force_seq', 'u8'],
  ],
  PONG: [
    ['token', 'u32'],
    ['time_us', 'u32'],
  ],
  ACK: [
    ['type', 'u8'],
    ['seq', 'u8'],
  ],
  NAK: [
    ['type', 'u8'],
    ['seq', 'u8'],
    ['reason', 'u8'],
  ],
  FAULT: [
    ['code', 'u8'],
    ['detail', 'u16'],
  ],
};

export interface MessageFields {
  HELLO: { version: number };
  CONFIG: { t_min: number; t_max: number; watchdog_ms: number; stream_hz: number };
  ARM: Record<string, never>;
  DISARM: Record<string, never>;
  /** Force on the user's hand, N, device frame: [right xyz, left xyz]. */
  FORCE: { force: number[][] };
  PING: { token: number };
  INFO: {
    version: number;
    hands: number;
    wires_per_hand: number;
    device_id: number;
    loop_hz: number;
    max_payload: number;
    metres_per_count: number;
    grip_radius: number;
    tension_floor: number;
    tension_ceiling: number;
    /** [hand][wire][xyz], m, device frame. */
    anchors: number[][][];
    /** [hand][xyz], m: grip centres where the encoders read zero. */
    home: number[][];
  };
  STATE: {
    time_us: number;
    enc: number[];
    tension: number[];
    pos: number[][];
    flags: number;
    pos_status: number[];
    rx_errors: number;
    last_force_seq: number;
  };
  PONG: { token: number; time_us: number };
  ACK: { type: number; seq: number };
  NAK: { type: number; seq: number; reason: number };
  FAULT: { code: number; detail: number };
}

const SIZE: Record<Scalar | 'pad', number> = { u8: 1, pad: 1, u16: 2, u32: 4, i32: 4, f32: 4 };

function write(view: DataView, at: number, type: Scalar | 'pad', v: number): void {
  if (type === 'u8') view.setUint8(at, v);
  else if (type === 'u16') view.setUint16(at, v, true);
  else if (type === 'u32') view.setUint32(at, v, true);
  else if (type === 'i32') view.setInt32(at, v, true);
  else if (type === 'f32') view.setFloat32(at, v, true);
}

function read(view: DataView, at: number, type: Scalar): number {
  if (type === 'u8') return view.getUint8(at);
  if (type === 'u16') return view.getUint16(at, true);
  if (type === 'u32') return view.getUint32(at, true);
  if (type === 'i32') return view.getInt32(at, true);
  return view.getFloat32(at, true);
}

const count = (shape: readonly number[] = []) => shape.reduce((a, b) => a * b, 1);

/** Nest a flat list into the given shape ([2, 3] → two lists of three). */
function nest(flat: number[], shape: readonly number[]): unknown {
  if (shape.length <= 1) return flat;
  const inner = count(shape.slice(1));
  return Array.from({ length: shape[0] }, (_, i) => nest(flat.slice(i * inner, (i + 1) * inner), shape.slice(1)));
}

/** The byte length a layout describes (equals PAYLOAD_BYTES for every message; checked by the tests). */
export function layoutBytes(name: MessageName): number {
  return LAYOUTS[name].reduce((n, [, type, shape]) => n + SIZE[type] * count(shape), 0);
}

export function encodePayload<K extends MessageName>(name: K, fields: MessageFields[K]): Uint8Array {
  const out = new Uint8Array(PAYLOAD_BYTES[name]);
  const view = new DataView(out.buffer);
  let at = 0;
  for (const [key, type, shape] of LAYOUTS[name]) {
    const raw = type === 'pad' ? 0 : (fields as Record<string, unknown>)[key];
    const values = shape ? (raw as unknown[]).flat(shape.length) : [raw];
    if (values.length !== count(shape))
      throw new Error(`${name}.${key} needs ${count(shape)} values, got ${values.length}`);
    for (const v of values as number[]) {
      write(view, at, type, v);
      at += SIZE[type];
    }
  }
  return out;
}

/** The fields of a payload, or undefined if its length is not the message's. */
export function decodePayload<K extends MessageName>(name: K, payload: Uint8Array): MessageFields[K] | undefined {
  if (payload.length !== PAYLOAD_BYTES[name]) return undefined;
  const view = new DataView(payload.buffer, payload.byteOffset, payload.byteLength);
  const out: Record<string, unknown> = {};
  let at = 0;
  for (const [key, type, shape] of LAYOUTS[name]) {
    if (type === 'pad') {
      at += 1;
      continue;
    }
    const values: number[] = [];
    for (let i = 0; i < count(shape); i++, at += SIZE[type]) values.push(read(view, at, type));
    out[key] = shape ? nest(values, shape) : values[0];
  }
  return out as MessageFields[K];
}

/** A frame on the wire for a message (the core frames it). */
export function encodeMessage<K extends MessageName>(
  core: SpidarCore,
  name: K,
  seq: number,
  fields: MessageFields[K],
): Uint8Array {
  return core.encode(MSG[name], seq, encodePayload(name, fields));
}

export type Decoded =
  | { [K in MessageName]: { kind: 'message'; name: K; seq: number; fields: MessageFields[K] } }[MessageName]
  | { kind: 'unknown_type'; type: number; seq: number }
  | { kind: 'bad_length'; name: MessageName; seq: number; length: number };

/** What a well-framed frame says: a message, or why it is malformed. */
export function decodeFrame(frame: Frame): Decoded {
  const name = messageName(frame.type);
  if (!name) return { kind: 'unknown_type', type: frame.type, seq: frame.seq };
  const fields = decodePayload(name, frame.payload);
  if (!fields) return { kind: 'bad_length', name, seq: frame.seq, length: frame.payload.length };
  return { kind: 'message', name, seq: frame.seq, fields } as Decoded;
}

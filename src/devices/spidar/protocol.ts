// SPIDAR-H protocol v1 constants (docs/spidar-protocol.md; mirrors wasm/spidar/protocol.h, which the C
// device core compiles against). The framing itself lives in the C core; these are the names the page uses.
import { defineCatalog } from '../../i18n/catalog';
import type { Label } from '../../i18n/lang';

/** The protocol version this page speaks (HELLO byte 0, INFO byte 0). */
export const PROTOCOL_VERSION = 1;
/** The WebAssembly ABI of public/wasm/spidar_core.wasm this page was written against (§5). */
export const CORE_ABI_VERSION = 1;

export const HANDS = 2;
export const WIRES_PER_HAND = 4;
export const WIRES = HANDS * WIRES_PER_HAND;

/** Device hand index (§2): 0 is the right hand, 1 the left. */
export const HAND_INDEX = { right: 0, left: 1 } as const;

export const MAX_PAYLOAD_BYTES = 240;

export const MSG = {
  HELLO: 0x01,
  CONFIG: 0x02,
  ARM: 0x03,
  DISARM: 0x04,
  FORCE: 0x05,
  PING: 0x06,
  INFO: 0x81,
  STATE: 0x82,
  PONG: 0x83,
  ACK: 0x84,
  NAK: 0x85,
  FAULT: 0x86,
} as const;
export type MessageName = keyof typeof MSG;

/** Payload length of each message type, bytes (every message has exactly one). */
export const PAYLOAD_BYTES: Record<MessageName, number> = {
  HELLO: 1,
  CONFIG: 12,
  ARM: 0,
  DISARM: 0,
  FORCE: 24,
  PING: 4,
  INFO: 148,
  STATE: 99,
  PONG: 8,
  ACK: 2,
  NAK: 3,
  FAULT: 3,
};

const NAME_OF_TYPE = new Map<number, MessageName>(Object.entries(MSG).map(([k, v]) => [v, k as MessageName]));
export const messageName = (type: number): MessageName | undefined => NAME_OF_TYPE.get(type);

/** STATE flags (§2.7). */
export const FLAG = {
  ARMED: 1 << 0,
  CLAMPED_H0: 1 << 1,
  CLAMPED_H1: 1 << 2,
  WATCHDOG_TRIPPED: 1 << 3,
  CONFIG_VALID: 1 << 4,
  FORCE_FAULT: 1 << 5,
  SESSION_OPEN: 1 << 6,
} as const;

/** NAK reasons (§2.9), by code, with the words the page shows (a code this page does not know: undefined). */
export const NAK_REASON: Readonly<Partial<Record<number, Label>>> = defineCatalog('spidar NAK reasons', {
  1: { en: 'no session (HELLO first)', ja: 'セッションがありません（先に HELLO）' },
  2: { en: 'wrong payload length', ja: 'ペイロードの長さが違います' },
  3: { en: 'a value is outside the device’s valid range', ja: '値がデバイスの有効範囲外です' },
  4: { en: 'the device is armed (DISARM first)', ja: 'デバイスが有効のままです（先に DISARM）' },
  5: { en: 'no CONFIG accepted yet', ja: 'まだ CONFIG が受け付けられていません' },
  6: { en: 'unknown message type', ja: '不明なメッセージ種別です' },
  7: { en: 'protocol version mismatch', ja: 'プロトコル バージョンが一致しません' },
});

export const FAULT_CODE = { BAD_FORCE: 1, WATCHDOG: 2, POSITION: 3 } as const;

/** Grip position status (§4.3), by code. */
export const POSITION_STATUS = ['ok', 'singular', 'not_converged', 'residual', 'outside', 'bad_input'] as const;
export type PositionStatus = (typeof POSITION_STATUS)[number];
export const positionStatusName = (code: number): PositionStatus | 'unknown' => POSITION_STATUS[code] ?? 'unknown';

/** Largest |force component| a device accepts in FORCE, N (§2.4). */
export const FORCE_COMPONENT_LIMIT_N = 1000;
/** CONFIG watchdog_ms range (§2.2). */
export const WATCHDOG_RANGE_MS = [10, 1000] as const;
/** CONFIG stream_hz range (§2.2). */
export const STREAM_RANGE_HZ = [1, 1000] as const;

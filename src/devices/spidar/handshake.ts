// What the host checks before a session opens (docs/spidar-protocol.md §3): that INFO describes a SPIDAR-H this
// page can drive (its protocol version, hands × wires, a possible geometry) and that the configuration fits the
// device's tension range and the protocol's ranges; and the CONFIG that carries the configuration.
import { defineCatalog, fill } from '../../i18n/catalog';
import type { Label } from '../../schema/param';
import { checkGeometry, geometryFromInfo } from './calibration';
import type { MessageFields } from './codec';
import { labelOf } from './labels';
import { HANDS, PROTOCOL_VERSION, STREAM_RANGE_HZ, WATCHDOG_RANGE_MS, WIRES_PER_HAND } from './protocol';

export interface SessionConfig {
  tMinN: number;
  tMaxN: number;
  watchdogMs: number;
  /** STATE stream rate asked of the device, Hz. */
  stateHz: number;
}

export function configFields(c: SessionConfig): MessageFields['CONFIG'] {
  return { t_min: c.tMinN, t_max: c.tMaxN, watchdog_ms: c.watchdogMs, stream_hz: c.stateHz };
}

const HANDSHAKE_TEXT = defineCatalog('spidar handshake', {
  version: {
    en: "The SPIDAR-H speaks protocol version {device}; this page speaks version {page}. Update the device's firmware or the page so that both speak the same version.",
    ja: 'SPIDAR-H はプロトコル バージョン {device}、このページはバージョン {page} です。デバイスのファームウェアかページを更新して、バージョンをそろえてください。',
  },
  shape: {
    en: 'The device reports {hands} hands × {wires} wires; a SPIDAR-H has {spidarHands} × {spidarWires}.',
    ja: 'デバイスは {hands} 手 × {wires} 本のワイヤと報告しています。SPIDAR-H は {spidarHands} × {spidarWires} です。',
  },
  geometry: {
    en: 'The SPIDAR-H reports an impossible geometry in INFO: {why}.',
    ja: 'SPIDAR-H が INFO であり得ない形状を報告しています：{why}。',
  },
  tensions: {
    en: 'The SPIDAR-H allows wire tensions from {floor} to {ceiling} N; the settings ask for t_min {tMin} N and t_max {tMax} N. Change them in Settings.',
    ja: 'SPIDAR-H のワイヤ張力は {floor}〜{ceiling} N ですが、設定は t_min {tMin} N、t_max {tMax} N です。設定で変更してください。',
  },
  ranges: {
    en: "The watchdog of {watchdog} ms or the STATE rate of {hz} Hz is outside the protocol's ranges.",
    ja: 'ウォッチドッグ {watchdog} ms または STATE 周波数 {hz} Hz がプロトコルの範囲外です。',
  },
});

/** Why this page cannot drive the device INFO describes, if it cannot. */
export function infoProblem(info: MessageFields['INFO']): Label | undefined {
  if (info.version !== PROTOCOL_VERSION)
    return fill(HANDSHAKE_TEXT.version, { device: info.version, page: PROTOCOL_VERSION });
  if (info.hands !== HANDS || info.wires_per_hand !== WIRES_PER_HAND)
    return fill(HANDSHAKE_TEXT.shape, {
      hands: info.hands,
      wires: info.wires_per_hand,
      spidarHands: HANDS,
      spidarWires: WIRES_PER_HAND,
    });
  try {
    checkGeometry(geometryFromInfo(info));
  } catch (e) {
    return fill(HANDSHAKE_TEXT.geometry, { why: labelOf(e) });
  }
  return undefined;
}

/** Why the configuration does not suit this device (its tension floor and ceiling), if it does not. */
export function configProblem(c: SessionConfig, info: MessageFields['INFO'] | undefined): Label | undefined {
  if (!info) return undefined;
  if (c.tMinN < info.tension_floor || c.tMaxN > info.tension_ceiling || c.tMinN > c.tMaxN)
    return fill(HANDSHAKE_TEXT.tensions, {
      floor: info.tension_floor.toFixed(2),
      ceiling: info.tension_ceiling.toFixed(1),
      tMin: c.tMinN,
      tMax: c.tMaxN,
    });
  if (
    c.watchdogMs < WATCHDOG_RANGE_MS[0] ||
    c.watchdogMs > WATCHDOG_RANGE_MS[1] ||
    c.stateHz < STREAM_RANGE_HZ[0] ||
    c.stateHz > STREAM_RANGE_HZ[1]
  )
    return fill(HANDSHAKE_TEXT.ranges, { watchdog: c.watchdogMs, hz: c.stateHz });
  return undefined;
}

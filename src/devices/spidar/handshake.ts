// What the host checks before a session opens (docs/spidar-protocol.md §3): that INFO describes a SPIDAR-H this
// page can drive (its protocol version, hands × wires, a possible geometry) and that the configuration fits the
// device's tension range and the protocol's ranges; and the CONFIG that carries the configuration.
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

/** Why this page cannot drive the device INFO describes, if it cannot. */
export function infoProblem(info: MessageFields['INFO']): Label | undefined {
  if (info.version !== PROTOCOL_VERSION)
    return {
      en:
        `The SPIDAR-H speaks protocol version ${info.version}; this page speaks version ${PROTOCOL_VERSION}. ` +
        "Update the device's firmware or the page so that both speak the same version.",
      ja:
        `SPIDAR-H はプロトコル バージョン ${info.version}、このページはバージョン ${PROTOCOL_VERSION} です。` +
        'デバイスのファームウェアかページを更新して、バージョンをそろえてください。',
    };
  if (info.hands !== HANDS || info.wires_per_hand !== WIRES_PER_HAND)
    return {
      en: `The device reports ${info.hands} hands × ${info.wires_per_hand} wires; a SPIDAR-H has ${HANDS} × ${WIRES_PER_HAND}.`,
      ja: `デバイスは ${info.hands} 手 × ${info.wires_per_hand} 本のワイヤと報告しています。SPIDAR-H は ${HANDS} × ${WIRES_PER_HAND} です。`,
    };
  try {
    checkGeometry(geometryFromInfo(info));
  } catch (e) {
    const why = labelOf(e);
    return {
      en: `The SPIDAR-H reports an impossible geometry in INFO: ${why.en}.`,
      ja: `SPIDAR-H が INFO であり得ない形状を報告しています：${why.ja}。`,
    };
  }
  return undefined;
}

/** Why the configuration does not suit this device (its tension floor and ceiling), if it does not. */
export function configProblem(c: SessionConfig, info: MessageFields['INFO'] | undefined): Label | undefined {
  if (!info) return undefined;
  const floor = info.tension_floor.toFixed(2);
  const ceiling = info.tension_ceiling.toFixed(1);
  if (c.tMinN < info.tension_floor || c.tMaxN > info.tension_ceiling || c.tMinN > c.tMaxN)
    return {
      en:
        `The SPIDAR-H allows wire tensions from ${floor} to ${ceiling} N; ` +
        `the settings ask for t_min ${c.tMinN} N and t_max ${c.tMaxN} N. Change them in Settings.`,
      ja:
        `SPIDAR-H のワイヤ張力は ${floor}〜${ceiling} N ですが、設定は t_min ${c.tMinN} N、t_max ${c.tMaxN} N です。` +
        '設定で変更してください。',
    };
  if (
    c.watchdogMs < WATCHDOG_RANGE_MS[0] ||
    c.watchdogMs > WATCHDOG_RANGE_MS[1] ||
    c.stateHz < STREAM_RANGE_HZ[0] ||
    c.stateHz > STREAM_RANGE_HZ[1]
  )
    return {
      en: `The watchdog of ${c.watchdogMs} ms or the STATE rate of ${c.stateHz} Hz is outside the protocol's ranges.`,
      ja: `ウォッチドッグ ${c.watchdogMs} ms または STATE 周波数 ${c.stateHz} Hz がプロトコルの範囲外です。`,
    };
  return undefined;
}

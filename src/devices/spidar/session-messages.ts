// What the session tells the user when the device refuses a frame, reports a fault, falls silent or does not
// answer: the sentences, in English and Japanese, from the protocol's codes.
import { BODY_TEXT } from '../../body/role-labels';
import { defineCatalog, fill } from '../../i18n/catalog';
import type { Label } from '../../schema/param';
import type { MessageFields } from './codec';
import { FAULT_CODE, NAK_REASON, PROTOCOL_VERSION, positionStatusName, type MessageName } from './protocol';

const SESSION_TEXT = defineCatalog('spidar session', {
  unknownReason: { en: 'reason {code}', ja: '理由 {code}' },
  requestRefused: {
    en: 'The SPIDAR-H refused {request}: {reason}.',
    ja: 'SPIDAR-H が {request} を拒否しました：{reason}。',
  },
  frameRefused: {
    en: 'The SPIDAR-H refused a frame (type 0x{type}, seq {seq}): {reason}.',
    ja: 'SPIDAR-H がフレームを拒否しました（type 0x{type}, seq {seq}）：{reason}。',
  },
  watchdog: {
    en: 'SPIDAR-H watchdog: no FORCE for {ms} ms, forces off (wires at t_min).',
    ja: 'SPIDAR-H のウォッチドッグ：{ms} ms の間 FORCE がなく、力を切りました（ワイヤは t_min）。',
  },
  watchdogRearming: {
    en: 'SPIDAR-H watchdog: no FORCE for {ms} ms, forces off (wires at t_min); re-arming.',
    ja: 'SPIDAR-H のウォッチドッグ：{ms} ms の間 FORCE がなく、力を切りました（ワイヤは t_min）。再び有効にします。',
  },
  badForce: {
    en: 'The SPIDAR-H rejected FORCE seq {seq}; wires at t_min until the next valid one.',
    ja: 'SPIDAR-H が FORCE（seq {seq}）を拒否しました。次の正しい FORCE までワイヤは t_min です。',
  },
  // The status is the protocol's name for it (§4.3), the same in both languages.
  position: {
    en: "SPIDAR-H {side} grip: position {status}; that hand's wires at t_min.",
    ja: 'SPIDAR-H の{side}グリップ：位置が {status} です。その手のワイヤは t_min です。',
  },
  silent: {
    en: 'No STATE from the SPIDAR-H for {ms} ms; opening a new session.',
    ja: 'SPIDAR-H から {ms} ms の間 STATE が届きません。新しいセッションを開きます。',
  },
  noHello: {
    en: 'No answer to HELLO after {attempts} tries: is this a SPIDAR-H (protocol v{version}), and is the baud rate right?',
    ja: 'HELLO を {attempts} 回送っても応答がありません。SPIDAR-H（プロトコル v{version}）か、ボーレートが正しいか確かめてください。',
  },
  noAnswer: {
    en: 'The SPIDAR-H did not answer {request} after {attempts} tries.',
    ja: 'SPIDAR-H が {request} に {attempts} 回とも応答しませんでした。',
  },
});

/** A NAK: of the request named (the session then fails), or of some other frame. */
export function nakMessage(n: MessageFields['NAK'], request?: MessageName): Label {
  const reason = NAK_REASON[n.reason] ?? fill(SESSION_TEXT.unknownReason, { code: n.reason });
  if (request) return fill(SESSION_TEXT.requestRefused, { request, reason });
  return fill(SESSION_TEXT.frameRefused, { type: n.type.toString(16), seq: n.seq, reason });
}

/** A FAULT the user should hear of (undefined for an unknown code); `rearming` if the session will ARM again. */
export function faultMessage(f: MessageFields['FAULT'], rearming: boolean): Label | undefined {
  if (f.code === FAULT_CODE.WATCHDOG)
    return fill(rearming ? SESSION_TEXT.watchdogRearming : SESSION_TEXT.watchdog, { ms: f.detail });
  if (f.code === FAULT_CODE.BAD_FORCE) return fill(SESSION_TEXT.badForce, { seq: f.detail });
  if (f.code === FAULT_CODE.POSITION) {
    const side = f.detail >> 8 === 0 ? BODY_TEXT.right : BODY_TEXT.left;
    return fill(SESSION_TEXT.position, { side, status: positionStatusName(f.detail & 0xff) });
  }
  return undefined;
}

/** An open session heard no STATE for silentMs and starts again. */
export function silentMessage(silentMs: number): Label {
  return fill(SESSION_TEXT.silent, { ms: silentMs.toFixed(0) });
}

/** A request unanswered after every try. */
export function noAnswerMessage(request: MessageName, attempts: number): Label {
  return request === 'HELLO'
    ? fill(SESSION_TEXT.noHello, { attempts, version: PROTOCOL_VERSION })
    : fill(SESSION_TEXT.noAnswer, { request, attempts });
}

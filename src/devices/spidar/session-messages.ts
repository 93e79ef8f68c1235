// What the session tells the user when the device refuses a frame, reports a fault, falls silent or does not
// answer: the sentences, in English and Japanese, from the protocol's codes.
import type { Label } from '../../schema/param';
import type { MessageFields } from './codec';
import { FAULT_CODE, NAK_REASON, PROTOCOL_VERSION, positionStatusName, type MessageName } from './protocol';

/** A NAK: of the request named (the session then fails), or of some other frame. */
export function nakMessage(n: MessageFields['NAK'], request?: MessageName): Label {
  const reason = NAK_REASON[n.reason] ?? { en: `reason ${n.reason}`, ja: `理由 ${n.reason}` };
  if (request)
    return {
      en: `The SPIDAR-H refused ${request}: ${reason.en}.`,
      ja: `SPIDAR-H が ${request} を拒否しました：${reason.ja}。`,
    };
  const frame = `type 0x${n.type.toString(16)}, seq ${n.seq}`;
  return {
    en: `The SPIDAR-H refused a frame (${frame}): ${reason.en}.`,
    ja: `SPIDAR-H がフレームを拒否しました（${frame}）：${reason.ja}。`,
  };
}

/** A FAULT the user should hear of (undefined for an unknown code); `rearming` if the session will ARM again. */
export function faultMessage(f: MessageFields['FAULT'], rearming: boolean): Label | undefined {
  if (f.code === FAULT_CODE.WATCHDOG)
    return {
      en: `SPIDAR-H watchdog: no FORCE for ${f.detail} ms, forces off (wires at t_min)${rearming ? '; re-arming' : ''}.`,
      ja: `SPIDAR-H のウォッチドッグ：${f.detail} ms の間 FORCE がなく、力を切りました（ワイヤは t_min）${rearming ? '。再び有効にします' : ''}。`,
    };
  if (f.code === FAULT_CODE.BAD_FORCE)
    return {
      en: `The SPIDAR-H rejected FORCE seq ${f.detail}; wires at t_min until the next valid one.`,
      ja: `SPIDAR-H が FORCE（seq ${f.detail}）を拒否しました。次の正しい FORCE までワイヤは t_min です。`,
    };
  if (f.code === FAULT_CODE.POSITION) {
    const right = f.detail >> 8 === 0;
    const status = positionStatusName(f.detail & 0xff);
    return {
      en: `SPIDAR-H ${right ? 'right' : 'left'} grip: position ${status}; that hand's wires at t_min.`,
      ja: `SPIDAR-H の${right ? '右' : '左'}グリップ：位置が ${status} です。その手のワイヤは t_min です。`,
    };
  }
  return undefined;
}

/** An open session heard no STATE for silentMs and starts again. */
export function silentMessage(silentMs: number): Label {
  const ms = silentMs.toFixed(0);
  return {
    en: `No STATE from the SPIDAR-H for ${ms} ms; opening a new session.`,
    ja: `SPIDAR-H から ${ms} ms の間 STATE が届きません。新しいセッションを開きます。`,
  };
}

/** A request unanswered after every try. */
export function noAnswerMessage(request: MessageName, attempts: number): Label {
  return request === 'HELLO'
    ? {
        en: `No answer to HELLO after ${attempts} tries: is this a SPIDAR-H (protocol v${PROTOCOL_VERSION}), and is the baud rate right?`,
        ja: `HELLO を ${attempts} 回送っても応答がありません。SPIDAR-H（プロトコル v${PROTOCOL_VERSION}）か、ボーレートが正しいか確かめてください。`,
      }
    : {
        en: `The SPIDAR-H did not answer ${request} after ${attempts} tries.`,
        ja: `SPIDAR-H が ${request} に ${attempts} 回とも応答しませんでした。`,
      };
}

// What the host tells the user: about finding and opening the port, the guided calibration and its import, and
// whether the avatar's hands follow the grips; in English and Japanese.
import type { Label } from '../../schema/param';

export const NO_WEB_SERIAL: Label = {
  en: 'This browser has no Web Serial (use Chrome or Edge, over https or localhost); the mouse stays in charge.',
  ja: 'このブラウザには Web Serial がありません（Chrome か Edge で、https か localhost から開いてください）。マウスで操作を続けます。',
};

export const NONE_CHOSEN: Label = {
  en: 'No SPIDAR-H was chosen (check the USB filters in Settings).',
  ja: 'SPIDAR-H が選ばれませんでした（設定の USB フィルタを確かめてください）。',
};

export const CALIBRATED: Label = {
  en: 'SPIDAR-H calibrated: the grips’ home is now the avatar’s guard. Saved in this browser.',
  ja: 'SPIDAR-H をキャリブレーションしました。グリップのホームがアバターのガードの位置になりました。このブラウザに保存しました。',
};

export const CONNECT_FIRST: Label = { en: 'connect the SPIDAR-H first', ja: '先に SPIDAR-H を接続してください' };

export const CONNECT_BEFORE_IMPORT: Label = {
  en: 'connect the SPIDAR-H before importing its calibration',
  ja: 'キャリブレーションを読み込む前に SPIDAR-H を接続してください',
};

export const filtersMessage = (why: Label): Label => ({
  en: `SPIDAR-H USB filters: ${why.en}; connecting to any port.`,
  ja: `SPIDAR-H の USB フィルタ：${why.ja}。どのポートにも接続します。`,
});

export const requestFailedMessage = (why: Label): Label => ({
  en: `The serial port could not be requested: ${why.en}`,
  ja: `シリアルポートを要求できませんでした：${why.ja}`,
});

export const coreFailedMessage = (why: Label): Label => ({
  en: `The SPIDAR-H driver could not load its WebAssembly core: ${why.en}`,
  ja: `SPIDAR-H のドライバが WebAssembly コアを読み込めませんでした：${why.ja}`,
});

export const retryingMessage = (why: Label): Label => ({
  en: `${why.en} Trying again while the SPIDAR-H stays plugged in (Disconnect stops it).`,
  ja: `${why.ja}SPIDAR-H が接続されている間、再試行します（「切断」で止まります）。`,
});

export const calibrationFailedMessage = (why: Label): Label => ({
  en: `Calibration failed: ${why.en}.`,
  ja: `キャリブレーションに失敗しました：${why.ja}。`,
});

export const otherDeviceMessage = (calibrationId: number, connectedId: number): Label => ({
  en: `this calibration is for device ${calibrationId}, the connected SPIDAR-H is ${connectedId}`,
  ja: `このキャリブレーションはデバイス ${calibrationId} のものです。接続中の SPIDAR-H は ${connectedId} です`,
});

/** What the page says when the avatar's hands start or stop following the grips. */
export function liveMessage(live: boolean, why: Label): Label {
  return live
    ? { en: 'SPIDAR-H: the avatar’s hands follow the grips.', ja: 'SPIDAR-H：アバターの手がグリップに従います。' }
    : {
        en: `SPIDAR-H: ${why.en}; the mouse drives the avatar’s hands.`,
        ja: `SPIDAR-H：${why.ja}。アバターの手はマウスで動きます。`,
      };
}

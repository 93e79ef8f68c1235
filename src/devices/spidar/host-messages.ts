// What the host tells the user: about finding and opening the port, the guided calibration and its import, the
// haptic worker, and whether the avatar's hands follow the grips; in English and Japanese.
import { defineCatalog, fill } from '../../i18n/catalog';
import type { Label } from '../../schema/param';

export const HOST_TEXT = defineCatalog('spidar host', {
  noWebSerial: {
    en: 'This browser has no Web Serial (use Chrome or Edge, over https or localhost); the mouse stays in charge.',
    ja: 'このブラウザには Web Serial がありません（Chrome か Edge で、https か localhost から開いてください）。マウスで操作を続けます。',
  },
  noneChosen: {
    en: 'No SPIDAR-H was chosen (check the USB filters in Settings).',
    ja: 'SPIDAR-H が選ばれませんでした（設定の USB フィルタを確かめてください）。',
  },
  calibrated: {
    en: 'SPIDAR-H calibrated: the grips’ home is now the avatar’s guard. Saved in this browser.',
    ja: 'SPIDAR-H をキャリブレーションしました。グリップのホームがアバターのガードの位置になりました。このブラウザに保存しました。',
  },
  connectFirst: { en: 'connect the SPIDAR-H first', ja: '先に SPIDAR-H を接続してください' },
  connectBeforeImport: {
    en: 'connect the SPIDAR-H before importing its calibration',
    ja: 'キャリブレーションを読み込む前に SPIDAR-H を接続してください',
  },
  filters: {
    en: 'SPIDAR-H USB filters: {why}; connecting to any port.',
    ja: 'SPIDAR-H の USB フィルタ：{why}。どのポートにも接続します。',
  },
  requestFailed: {
    en: 'The serial port could not be requested: {why}',
    ja: 'シリアルポートを要求できませんでした：{why}',
  },
  coreFailed: {
    en: 'The SPIDAR-H driver could not load its WebAssembly core: {why}',
    ja: 'SPIDAR-H のドライバが WebAssembly コアを読み込めませんでした：{why}',
  },
  workerFailed: {
    en: 'The SPIDAR-H haptic worker failed ({why}); the mouse stays in charge.',
    ja: 'SPIDAR-H のハプティクス用ワーカーが停止しました（{why}）。マウスで操作を続けます。',
  },
  retrying: {
    en: '{why} Trying again while the SPIDAR-H stays plugged in (Disconnect stops it).',
    ja: '{why}SPIDAR-H が接続されている間、再試行します（「切断」で止まります）。',
  },
  calibrationFailed: {
    en: 'Calibration failed: {why}.',
    ja: 'キャリブレーションに失敗しました：{why}。',
  },
  otherDevice: {
    en: 'this calibration is for device {calibrationId}, the connected SPIDAR-H is {connectedId}',
    ja: 'このキャリブレーションはデバイス {calibrationId} のものです。接続中の SPIDAR-H は {connectedId} です',
  },
  live: { en: 'SPIDAR-H: the avatar’s hands follow the grips.', ja: 'SPIDAR-H：アバターの手がグリップに従います。' },
  notLive: {
    en: 'SPIDAR-H: {why}; the mouse drives the avatar’s hands.',
    ja: 'SPIDAR-H：{why}。アバターの手はマウスで動きます。',
  },
});

/** What the page says when the avatar's hands start or stop following the grips. */
export const liveMessage = (live: boolean, why: Label): Label =>
  live ? HOST_TEXT.live : fill(HOST_TEXT.notLive, { why });

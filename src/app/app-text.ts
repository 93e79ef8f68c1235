// The page's own messages (src/app): start-up, the Sim β worker, the SPIDAR-H hand-over, URL parameters, and the
// refusals of rvh.step and rvh.punch, in Japanese and English.
import { defineCatalog } from '../i18n/catalog';
import { currentLang, type Label } from '../i18n/lang';

export const APP_TEXT = defineCatalog('app', {
  building: { en: 'Building the two humans…', ja: '二人の身体を組み立て中…' },
  startingBeta: { en: 'Starting Sim β, the prediction worker…', ja: '予測用のワーカー Sim β を起動中…' },
  couldNotStart: {
    en: 'The virtual human could not start.\n\n{error}\n\nReload the page to try again; if it keeps failing, check that the server is running (npm start).',
    ja: 'バーチャルヒューマンを起動できませんでした。\n\n{error}\n\nページを再読み込みしてください。繰り返し失敗する場合は、サーバーが動いているか（npm start）確認してください。',
  },
  workerFailed: {
    en: '{error}; a fresh Sim β worker takes the next prediction.',
    ja: '{error}。次の予測は新しい Sim β ワーカーが行います。',
  },
  simulationError: { en: 'Simulation error: {error}', ja: 'シミュレーションのエラー：{error}' },
  vhFell: {
    en: 'The VH fell at t = {t} s; both humans were reset to guard.',
    ja: 'VH が t = {t} s で倒れたため、二人とも構えに戻しました。',
  },
  clickOff: {
    en: 'Nothing to punch there: click on the VH (or nearer it) to punch.',
    ja: 'そこには打てるものがありません。VH（またはその近く）をクリックするとパンチします。',
  },
  notApplied: { en: 'Settings not applied: {error}', ja: '設定を適用できませんでした：{error}' },
  urlChoice: {
    en: '{param}={value} is not {choices}; using {fallback}',
    ja: '{param}={value} は {choices} のどれでもないため、{fallback} を使います',
  },
  urlSeed: {
    en: 'seed={value} is not a whole number; using {fallback}',
    ja: 'seed={value} は整数ではないため、{fallback} を使います',
  },
  stepCount: {
    en: 'rvh.step(n) needs a whole number of steps from 0 to {max}, got {got}',
    ja: 'rvh.step(n) のステップ数は 0〜{max} の整数にしてください（入力：{got}）',
  },
  punchObject: {
    en: 'rvh.punch needs an object, got {got}',
    ja: 'rvh.punch にはオブジェクトを渡してください（入力：{got}）',
  },
  punchHand: {
    en: 'rvh.punch: hand must be "left" or "right", got {got}',
    ja: 'rvh.punch: hand は "left" か "right" にしてください（入力：{got}）',
  },
  punchNumber: {
    en: 'rvh.punch: {name} must be a number in {interval}, got {got}',
    ja: 'rvh.punch: {name} は {interval} の数にしてください（入力：{got}）',
  },
  punchPoint: {
    en: 'rvh.punch: {name} must be [x, y, z], three finite numbers in metres, got {got}',
    ja: 'rvh.punch: {name} は [x, y, z]（メートル単位の有限な数 3 つ）にしてください（入力：{got}）',
  },
  punchOutside: {
    en: 'rvh.punch: {name} {got} is outside the scene (|x|, |y| ≤ {half} m, 0 ≤ z ≤ {top} m)',
    ja: 'rvh.punch: {name} {got} がシーンの外です（|x|, |y| ≤ {half} m、0 ≤ z ≤ {top} m）',
  },
  punchShape: {
    en: 'rvh.punch: shape must be "straight", "hook" or "uppercut", got {got}',
    ja: 'rvh.punch: shape は "straight"、"hook"、"uppercut" のいずれかにしてください（入力：{got}）',
  },
  punchRetarget: {
    en: 'rvh.punch: retarget must be { atShare, target }, got {got}',
    ja: 'rvh.punch: retarget は { atShare, target } にしてください（入力：{got}）',
  },
  notReady: { en: 'rvh is not ready yet: await rvh.ready', ja: 'rvh の準備がまだです：rvh.ready を待ってください' },
  fidelityMindOn: {
    en: 'compareSimBeta needs the VH mind off (predict=off or predictionEnabled = false)',
    ja: 'compareSimBeta は VH の予測をオフにして使ってください（predict=off か predictionEnabled = false）',
  },
  fidelityTimestep: {
    en: 'Δt1 ({beta} s) must be a whole multiple of Δt0 ({alpha} s)',
    ja: 'Δt1（{beta} s）は Δt0（{alpha} s）の整数倍にしてください',
  },
} as const);

/** An error for a script's caller, in the page's language. */
export const refusal = (message: Label): Error => new Error(message[currentLang()]);

// The study screens' text in Japanese and English: one catalog, registered with the page's others, so the catalog
// checks (both languages present, the same {param}s) cover it. Its keys are the names study.html's data-t uses.
import { defineCatalog, translator } from '../i18n/catalog';
import { LANGS, type Lang } from '../i18n/lang';

export const STUDY_TEXT = defineCatalog('study', {
  'setup.title': { en: 'Legibility study', ja: '反応動作の識別実験' },
  'setup.participant': { en: 'Participant ID', ja: '被験者 ID' },
  'setup.language': { en: 'Language', ja: '言語' },
  'setup.seed': { en: 'Seed (the order of the clips)', ja: 'シード（クリップの順序）' },
  'setup.design': { en: 'Design', ja: '実験条件' },
  'setup.paperDesign': { en: "The paper's design", ja: '論文の条件' },
  'setup.clipsPerCondition': { en: 'Clips per condition', ja: '条件ごとのクリップ数' },
  'setup.conditions': { en: 'Conditions', ja: '条件' },
  'setup.occlusions': { en: 'Share of the punch shown', ja: '攻撃動作の提示割合' },
  'setup.occlusionOption': { en: '{percent} %', ja: '{percent} %' },
  'setup.whole': { en: 'whole clip', ja: 'クリップ全体' },
  'setup.confidence': { en: 'Ask for a confidence rating after each answer', ja: '解答ごとに確信度を尋ねる' },
  'setup.training': {
    en: 'Practice trials with feedback (0 = none)',
    ja: 'フィードバック付きの練習試行数（0 = なし）',
  },
  'setup.trialCount': { en: '{count} trials, about {minutes} min', ja: '{count} 試行、約 {minutes} 分' },
  'setup.recording': { en: 'Recording the clips: {done} of {total}', ja: 'クリップを記録中：{done} / {total}' },
  'setup.start': { en: 'Start', ja: '開始' },
  'instructions.title': { en: 'Instructions', ja: '説明' },
  'instructions.body': {
    en: 'You will see short clips of a virtual human. An opponent you cannot see punches it at one of four regions: the left or the right of its head or of its chest. Left and right are the virtual human’s own, as in the pictures on the buttons. Each clip plays once; then choose the region that was attacked, with a button or the keys 1–4.',
    ja: 'バーチャルヒューマンの短い映像を見ていただきます。見えない相手が、バーチャルヒューマンの頭部または胸部の左右いずれか、計 4 か所のうち 1 か所を攻撃します。左右はボタンの図のとおり、バーチャルヒューマン自身から見た左右です。映像は 1 回だけ再生されます。再生後、攻撃された領域をボタンまたは 1〜4 のキーで選んでください。',
  },
  'instructions.training': {
    en: 'First come {count} practice trials: after each answer you will be told whether it was right.',
    ja: 'はじめに練習を {count} 試行行います。解答ごとに正解かどうかが表示されます。',
  },
  'instructions.main': {
    en: 'Now the study itself: {count} clips, with no feedback.',
    ja: 'ここから本番です。{count} 本の映像について、正誤は表示されません。',
  },
  'instructions.begin': { en: 'Begin', ja: 'はじめる' },
  'trial.progress': { en: 'Clip {n} of {total}', ja: '{n} / {total} 本目' },
  'trial.practice': { en: 'Practice', ja: '練習' },
  'trial.question': { en: 'Which region was attacked?', ja: 'どの領域が攻撃されましたか？' },
  'trial.stop': { en: 'Stop the session', ja: 'セッションを中止' },
  'trial.keys': { en: 'Click a region or press 1–4.', ja: '領域をクリックするか、1〜4 のキーを押してください。' },
  'region.head-left': { en: 'Head, the VH’s left', ja: '左頭' },
  'region.head-right': { en: 'Head, the VH’s right', ja: '右頭' },
  'region.chest-left': { en: 'Chest, the VH’s left', ja: '左胸' },
  'region.chest-right': { en: 'Chest, the VH’s right', ja: '右胸' },
  'confidence.question': { en: 'How sure are you?', ja: 'どのくらい自信がありますか？' },
  'confidence.1': { en: 'A guess', ja: '当て推量' },
  'confidence.2': { en: 'Unsure', ja: '自信がない' },
  'confidence.3': { en: 'Fairly sure', ja: 'やや自信がある' },
  'confidence.4': { en: 'Sure', ja: '自信がある' },
  'confidence.5': { en: 'Certain', ja: '確信している' },
  'feedback.correct': { en: 'Correct.', ja: '正解です。' },
  'feedback.incorrect': {
    en: 'Not this time: the attack was at {region}.',
    ja: '不正解です。攻撃されたのは{region}でした。',
  },
  'feedback.next': { en: 'Next', ja: '次へ' },
  'study.stopped': {
    en: 'The session was stopped after {n} of {total} clips. Its answers are kept.',
    ja: '{total} 本中 {n} 本でセッションを中止しました。回答は保存されています。',
  },
  'study.done': { en: 'Thank you. The study is over.', ja: 'ご協力ありがとうございました。実験は終了です。' },
  'results.title': { en: 'Results', ja: '結果' },
  'results.withReaction': { en: 'With reaction', ja: '反応動作を行う場合' },
  'results.withoutReaction': { en: 'Without reaction', ja: '反応動作を行わない場合' },
  'results.accuracy': { en: 'Accuracy: {value}', ja: '識別正答率：{value}' },
  'results.paper': { en: 'Paper (Fig. {figure})', ja: '論文（Fig. {figure}）' },
  'results.attacked': { en: 'Attacked region', ja: '正答' },
  'results.answered': { en: 'Answer', ja: '被験者の解答' },
  'results.answersPerRow': { en: '{count} answers', ja: '{count} 解答' },
  'results.participants': { en: 'Participants: {count}', ja: '被験者数：{count}' },
  'results.occlusion': { en: '{percent} % of the punch shown', ja: '攻撃動作の {percent} % を提示' },
  'results.noAnswers': { en: 'No answers yet.', ja: 'まだ解答がありません。' },
  'results.exportCsv': { en: 'Export CSV', ja: 'CSV を書き出す' },
  'results.exportJson': { en: 'Export JSON', ja: 'JSON を書き出す' },
  'results.import': { en: 'Import exports…', ja: '書き出したファイルを読み込む…' },
  'results.imported': {
    en: 'Imported {added} answers ({duplicates} were already here).',
    ja: '{added} 件の解答を読み込みました（{duplicates} 件は読み込み済み）。',
  },
  'results.clear': { en: 'Clear results', ja: '結果を消去' },
  'results.back': { en: 'Back to the set-up', ja: '設定に戻る' },
  'results.clearConfirm': {
    en: 'Delete all {count} stored answers? This cannot be undone.',
    ja: '保存されている {count} 件の解答をすべて削除しますか？元に戻せません。',
  },
  'observer.title': { en: 'Automated observer', ja: '自動観察者' },
  'observer.run': { en: 'Run the automated observer', ja: '自動観察者を実行' },
  'observer.whole': { en: 'Whole clip', ja: 'クリップ全体' },
  'observer.anticipation': {
    en: 'Anticipation window (from the punch start to when the fist is due)',
    ja: '予測区間（攻撃開始から拳の到達予定時刻まで）',
  },
  'observer.beforeContact': {
    en: 'Before contact (the anticipation window up to the first touch)',
    ja: '接触前（予測区間のうち最初の接触まで）',
  },
  'observer.method': {
    en: 'Leave-one-out, nearest attack centroid, over {clips} clips',
    ja: '1 個抜き交差検証、最近傍の攻撃重心、{clips} クリップ',
  },
  'error.participant': { en: 'Enter a participant ID.', ja: '被験者 ID を入力してください。' },
  'error.language': { en: 'Unknown language “{lang}”.', ja: '不明な言語「{lang}」です。' },
  'error.seed': {
    en: 'The seed must be a whole number from 0 to {max}.',
    ja: 'シードは 0 から {max} までの整数にしてください。',
  },
  'error.clipsPerCondition': {
    en: 'Clips per condition must be a positive multiple of {attacks} (there are {attacks} attacks).',
    ja: '条件ごとのクリップ数は {attacks} の正の倍数にしてください（攻撃は {attacks} 通りです）。',
  },
  'error.conditions': {
    en: 'Choose one or both conditions, each once.',
    ja: '条件を 1 つまたは 2 つ、重複なく選んでください。',
  },
  'error.occlusions': {
    en: 'Choose at least one share of the punch to show, each once.',
    ja: '攻撃動作の提示割合を 1 つ以上、重複なく選んでください。',
  },
  'error.occlusion': {
    en: 'A share of the punch shown must be above 0 and at most 1 (got {value}).',
    ja: '攻撃動作の提示割合は 0 より大きく 1 以下にしてください（{value}）。',
  },
  'error.training': {
    en: 'Practice trials must be a whole number, 0 or more.',
    ja: '練習試行数は 0 以上の整数にしてください。',
  },
  'error.import': { en: 'Could not import {file}: {reason}', ja: '{file} を読み込めませんでした：{reason}' },
  'error.storage': {
    en: 'The results could not be saved in this browser: {reason}',
    ja: 'このブラウザに結果を保存できませんでした：{reason}',
  },
  'error.clips': { en: 'The clips could not be recorded: {reason}', ja: 'クリップを記録できませんでした：{reason}' },
} as const);

export type StudyKey = keyof typeof STUDY_TEXT;

/** A study text in the page's language, a template's {param}s filled in. */
export const say = translator(STUDY_TEXT);

/** Each language's texts by key, as the e2e specs compare the screens with them. */
export const STRINGS = Object.fromEntries(
  LANGS.map((lang) => [lang, Object.fromEntries(Object.entries(STUDY_TEXT).map(([key, l]) => [key, l[lang]]))]),
) as Readonly<Record<Lang, Readonly<Record<StudyKey, string>>>>;

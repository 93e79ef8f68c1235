// The HUD in the page's language. The visitor HUD (the default): the VH's state in words, its prediction of the
// decision contact in one line, the round's score, and whether time is paused or slowed. The developer HUD: fps,
// Sim α step and draw times, real-time factor, dropped and held time; the mind's states and Sim β; the SPIDAR-H link.
import { BODY_TEXT, roleLabel } from '../body/role-labels';
import type { Side } from '../body/roles';
import type { HostStatus } from '../devices/spidar/host';
import { defineCatalog, fill } from '../i18n/catalog';
import type { Label, Lang } from '../i18n/lang';
import type { MindEvent, ReactionKind } from '../mind/events';
import type { MindSnapshot } from '../mind/mind';

export const HUD_TEXT = defineCatalog('hud', {
  // The visitor HUD.
  vhIs: { en: 'VH: {states}', ja: 'VH：{states}' },
  ready: { en: 'ready', ja: '構え' },
  dodging: { en: 'dodging', ja: 'よけている' },
  steppingBack: { en: 'stepping back', ja: '下がっている' },
  guarding: { en: 'guarding {side}', ja: '{side}腕でガード' },
  parrying: { en: 'parrying {side}', ja: '{side}腕で受け流し' },
  attacking: { en: 'attacking {side}', ja: '{side}手で攻撃' },
  noReaction: { en: 'VH: no reaction (prediction off)', ja: 'VH：反応なし（予測オフ）' },
  predictsNothing: { en: 'VH predicts: nothing coming', ja: 'VH の予測：接触なし' },
  predicts1: {
    en: 'VH predicts: your {avatar} will hit its {vh} {when} (p {p})',
    ja: 'VH の予測：あなたの{avatar}が VH の{vh}に当たる（{when}、確率 {p}）',
  },
  predicts2: {
    en: 'VH predicts: its {vh} will hit your {avatar} {when} (p {p})',
    ja: 'VH の予測：VH の{vh}があなたの{avatar}に当たる（{when}、確率 {p}）',
  },
  predicts3: {
    en: 'VH predicts: its {vh} will block your {avatar} {when} (p {p})',
    ja: 'VH の予測：VH の{vh}であなたの{avatar}を防ぐ（{when}、確率 {p}）',
  },
  predicts4: {
    en: 'VH predicts: your {avatar} will block its {vh} {when} (p {p})',
    ja: 'VH の予測：あなたが{avatar}で VH の{vh}を防ぐ（{when}、確率 {p}）',
  },
  predicts5: {
    en: 'VH predicts: its {vh} will touch your {avatar} {when} (p {p})',
    ja: 'VH の予測：VH の{vh}とあなたの{avatar}が触れる（{when}、確率 {p}）',
  },
  inSeconds: { en: 'in {s} s', ja: '{s} 秒後' },
  justNow: { en: 'just now', ja: 'たった今' },
  score: {
    en: 'Score: you landed {landed} · blocked {blocked} · dodged {dodged} · VH landed {onYou} of {vhAttacks}',
    ja: 'スコア：あなたの命中 {landed}・ブロック {blocked}・回避 {dodged}・VH の命中 {onYou}／{vhAttacks} 回',
  },
  paused: { en: 'Paused (Space resumes, . steps)', ja: '一時停止中（Space で再開、. で 1 フレーム）' },
  slowMotion: { en: 'Slow motion {scale}×', ja: 'スロー再生 {scale} 倍' },
  // The developer HUD.
  clockReal: { en: 'real time', ja: '実時間' },
  clockPaused: { en: 'paused', ja: '一時停止' },
  clockManual: { en: 'manual', ja: '手動' },
  timing: { en: 'fps {fps}   clock {clock}   t {t} s', ja: 'fps {fps}   時計 {clock}   t {t} s' },
  steps: {
    en: 'Sim α step {mean} µs mean, {p99} µs p99   draw {draw} ms (pixel ratio {ratio})',
    ja: 'Sim α の 1 ステップ 平均 {mean} µs、p99 {p99} µs   描画 {draw} ms（ピクセル比 {ratio}）',
  },
  realTime: {
    en: 'real-time factor {factor}   dropped {dropped} s   held for Sim β {held} s ({holds}×)   worker restarts {restarts}',
    ja: '実時間比 {factor}   切り捨て {dropped} s   Sim β 待ち {held} s（{holds} 回）   ワーカー再起動 {restarts} 回',
  },
  budget: {
    en: 'budget: step {stepUs} µs   plan {horizon} ms × K {members} ≈ {expected} ms   last {took} ms   late {late} of {results}   stale {stale}',
    ja: '予算：1 ステップ {stepUs} µs   計画 {horizon} ms × K {members} ≈ {expected} ms   直近 {took} ms   遅延 {late}／{results}   失効 {stale}',
  },
  input: { en: 'input {input}', ja: '入力 {input}' },
  mouseInput: { en: 'mouse ({hand} hand, plane {depth} m)', ja: 'マウス（{hand}手、手の平面 {depth} m）' },
  devScore: {
    en: 'score: you landed {landed}   blocked {blocked}   dodged {dodged}   VH landed {onYou} of {vhAttacks}',
    ja: 'スコア：あなたの命中 {landed}   ブロック {blocked}   回避 {dodged}   VH の命中 {onYou}／{vhAttacks} 回',
  },
  mindOff: { en: 'VH mind off (no reaction)', ja: 'VH の予測オフ（反応なし）' },
  states: {
    en: 'VH body {body}   left arm {left}   right arm {right}',
    ja: 'VH 体 {body}   左腕 {left}   右腕 {right}',
  },
  predicting: { en: 'predicting… ({contacts} contacts so far)', ja: '予測中…（接触 {contacts} 件）' },
  idle: { en: 'idle', ja: '待機' },
  beta: {
    en: 'Sim β {status}   look-ahead {ms} ms   speed {speed}× real time',
    ja: 'Sim β {status}   先読み {ms} ms   速さ 実時間の {speed} 倍',
  },
  decision: {
    en: 'decision {glyph} (VH {vh}, user {avatar}) at t={t} s, p {p} over {rollouts} rollouts',
    ja: '決定接触 {glyph}（VH {vh}、ユーザー {avatar}）t={t} s、確率 {p}（ロールアウト {rollouts} 本）',
  },
  noDecision: { en: 'decision —', ja: '決定接触 —' },
  noSerial: {
    en: 'SPIDAR-H: no Web Serial in this browser',
    ja: 'SPIDAR-H：このブラウザーには Web Serial がありません',
  },
  notConnected: { en: 'SPIDAR-H not connected', ja: 'SPIDAR-H 未接続' },
  mouseInCharge: { en: ' (mouse in charge)', ja: '（マウスで操作中）' },
  link: {
    en: 'SPIDAR-H {link}{mouse}   STATE {state} Hz   RTT {rtt}   FORCE {force} Hz',
    ja: 'SPIDAR-H {link}{mouse}   STATE {state} Hz   RTT {rtt}   FORCE {force} Hz',
  },
  linkErrors: {
    en: '  frame errors {errors} (device rx {rx})   watchdog trips {trips}   clamped: {clamped}',
    ja: '  フレームエラー {errors}（デバイス受信 {rx}）   ウォッチドッグ作動 {trips}   力の制限：{clamped}',
  },
  clampedHand: { en: '{side} {why}{grip}', ja: '{side} {why}{grip}' },
  clampedMax: { en: 'max force', ja: '最大力' },
  clampedDevice: { en: 'device', ja: 'デバイス' },
  clampedNo: { en: 'no', ja: 'なし' },
  grip: { en: ' (grip {status})', ja: '（グリップ {status}）' },
} as const);

export interface Score {
  landed: number;
  vhAttacks: number;
  landedOnYou: number;
  blocked: number;
  dodged: number;
}

export type Clock = 'real time' | 'paused' | 'manual';
const CLOCK_TEXT: Record<Clock, Label> = {
  'real time': HUD_TEXT.clockReal,
  paused: HUD_TEXT.clockPaused,
  manual: HUD_TEXT.clockManual,
};

const scoreParams = (s: Score) => ({
  landed: s.landed,
  onYou: s.landedOnYou,
  vhAttacks: s.vhAttacks,
  blocked: s.blocked,
  dodged: s.dodged,
});

// ---- The visitor HUD ----

/** The target motion each part of the VH is making: the latest reaction logged for it. */
export interface CurrentMoves {
  body?: ReactionKind;
  left?: ReactionKind;
  right?: ReactionKind;
}

/** The latest reaction of the body (a dodge or step back) and of each arm (a block or parry), newest first. */
export function currentMoves(events: readonly MindEvent[]): CurrentMoves {
  const moves: CurrentMoves = {};
  for (let i = events.length - 1; i >= 0 && !(moves.body && moves.left && moves.right); i--) {
    const e = events[i];
    if (e.kind !== 'reaction') continue;
    const part = e.arm ?? 'body';
    moves[part] ??= e.reaction;
  }
  return moves;
}

/** The VH's state in words: "dodging · guarding left", or "ready". */
export function vhStateLabel(state: MindSnapshot['state'], moves: CurrentMoves): Label {
  const words: Label[] = [];
  if (state.body === 'dodge') words.push(moves.body === 'step back' ? HUD_TEXT.steppingBack : HUD_TEXT.dodging);
  for (const side of ['left', 'right'] as const satisfies readonly Side[]) {
    const arm = state[side];
    const params = { side: BODY_TEXT[side] };
    if (arm === 'guard') words.push(fill(moves[side] === 'parry' ? HUD_TEXT.parrying : HUD_TEXT.guarding, params));
    if (arm === 'attack') words.push(fill(HUD_TEXT.attacking, params));
  }
  const states = words.length
    ? { en: words.map((w) => w.en).join(' · '), ja: words.map((w) => w.ja).join('・') }
    : HUD_TEXT.ready;
  return fill(HUD_TEXT.vhIs, { states });
}

/** A decision this long past is no longer news, s. */
const STALE_DECISION_S = 0.5;
const PREDICTS = [
  HUD_TEXT.predicts1,
  HUD_TEXT.predicts2,
  HUD_TEXT.predicts3,
  HUD_TEXT.predicts4,
  HUD_TEXT.predicts5,
] as const;

/** The decision contact in one line: "VH predicts: your right hand will hit its head in 0.18 s (p 0.80)". */
export function predictionLabel(decision: MindSnapshot['decision'], simTimeS: number): Label {
  const aheadS = decision ? decision.predictedTimeS - simTimeS : -Infinity;
  if (!decision || aheadS < -STALE_DECISION_S) return HUD_TEXT.predictsNothing;
  return fill(PREDICTS[decision.pattern - 1], {
    avatar: roleLabel(decision.avatar),
    vh: roleLabel(decision.vh),
    when: aheadS >= 0 ? fill(HUD_TEXT.inSeconds, { s: aheadS.toFixed(2) }) : HUD_TEXT.justNow,
    p: decision.probability.toFixed(2),
  });
}

export interface VisitorFigures {
  mind: MindSnapshot | undefined;
  /** Whether the VH predicts at all (off: the paper's "no reaction" condition). */
  predicting: boolean;
  moves: CurrentMoves;
  simTimeS: number;
  score: Score;
  clock: Clock;
  timeScale: number;
}

/** The visitor HUD's lines: the state first (drawn large), then the prediction, the score and the clock. */
export function formatVisitorHud(f: VisitorFigures, lang: Lang): string[] {
  const lines: Label[] = [];
  if (!f.mind || !f.predicting) lines.push(HUD_TEXT.noReaction);
  else lines.push(vhStateLabel(f.mind.state, f.moves), predictionLabel(f.mind.decision, f.simTimeS));
  lines.push(fill(HUD_TEXT.score, scoreParams(f.score)));
  if (f.clock === 'paused') lines.push(HUD_TEXT.paused);
  else if (f.timeScale < 1) lines.push(fill(HUD_TEXT.slowMotion, { scale: f.timeScale }));
  return lines.map((l) => l[lang]);
}

const drawn = new WeakMap<HTMLElement, string>();

/** Put the HUD's lines on the page: the visitor's one element a line (the first drawn large), the developer's as text. */
export function renderHud(el: HTMLElement, mode: 'visitor' | 'developer', lines: readonly string[]): void {
  const key = `${mode}\n${lines.join('\n')}`;
  if (drawn.get(el) === key) return;
  drawn.set(el, key);
  el.className = mode;
  if (mode === 'developer') el.textContent = lines.join('\n');
  else
    el.replaceChildren(
      ...lines.map((line, i) => {
        const div = el.ownerDocument.createElement('div');
        if (i === 0) div.className = 'hud-state';
        div.textContent = line;
        return div;
      }),
    );
}

// ---- The developer HUD ----

export interface HudFigures {
  fps: number;
  stepMeanUs: number;
  stepP99Us: number;
  /** Mean wall time to draw a frame, ms, and the pixel ratio drawn at. */
  drawMeanMs: number;
  pixelRatio: number;
  realTimeFactor: number;
  droppedS: number;
  /** Wall time Sim α held for late predictions, s, over this many holds. */
  heldS: number;
  holds: number;
  /** Sim β workers found dead and replaced. */
  workerRestarts: number;
  score: Score;
  clock: Clock;
  simTimeS: number;
  input: Label;
}

/** The mouse as the HUD's input: its hand and the hand plane's depth. */
export const mouseInputLabel = (hand: Side, depthM: number): Label =>
  fill(HUD_TEXT.mouseInput, { hand: BODY_TEXT[hand], depth: depthM.toFixed(2) });

export function formatHud(f: HudFigures, lang: Lang): string {
  return [
    fill(HUD_TEXT.timing, { fps: f.fps.toFixed(0), clock: CLOCK_TEXT[f.clock], t: f.simTimeS.toFixed(2) }),
    fill(HUD_TEXT.steps, {
      mean: f.stepMeanUs.toFixed(0),
      p99: f.stepP99Us.toFixed(0),
      draw: f.drawMeanMs.toFixed(1),
      ratio: f.pixelRatio.toFixed(2),
    }),
    fill(HUD_TEXT.realTime, {
      factor: f.realTimeFactor.toFixed(2),
      dropped: f.droppedS.toFixed(2),
      held: f.heldS.toFixed(2),
      holds: f.holds,
      restarts: f.workerRestarts,
    }),
    fill(HUD_TEXT.input, { input: f.input }),
    fill(HUD_TEXT.devScore, scoreParams(f.score)),
  ]
    .map((l) => l[lang])
    .join('\n');
}

/** The mind's lines: the three states, whether Sim β is predicting, its look-ahead and speed, the decision contact. */
export function formatMindHud(m: MindSnapshot | undefined, enabled: boolean, lang: Lang): string {
  if (!m || !enabled) return HUD_TEXT.mindOff[lang];
  const d = m.decision;
  return [
    fill(HUD_TEXT.states, m.state),
    fill(HUD_TEXT.beta, {
      status: m.predicting ? fill(HUD_TEXT.predicting, { contacts: m.contactsSoFar }) : HUD_TEXT.idle,
      ms: (m.lastLookAheadS * 1000).toFixed(0),
      speed: m.betaSpeed.toFixed(0),
    }),
    fill(HUD_TEXT.budget, {
      stepUs: m.budget.stepUs.toFixed(0),
      horizon: (m.budget.horizonS * 1000).toFixed(0),
      members: m.budget.members,
      expected: m.budget.expectedMs.toFixed(0),
      took: m.budget.lastTookMs.toFixed(0),
      late: m.budget.late,
      results: m.budget.results,
      stale: m.budget.stale,
    }),
    d
      ? fill(HUD_TEXT.decision, {
          glyph: d.glyph,
          vh: d.vh,
          avatar: d.avatar,
          t: d.predictedTimeS.toFixed(3),
          p: d.probability.toFixed(2),
          rollouts: Math.max(m.fan.length, 1),
        })
      : HUD_TEXT.noDecision,
  ]
    .map((l) => l[lang])
    .join('\n');
}

/** The SPIDAR-H lines: link state, STATE rate, PING/PONG round trip, FORCE rate, frame errors, clamping. */
export function formatSpidarHud(s: HostStatus, lang: Lang): string {
  if (!s.available) return HUD_TEXT.noSerial[lang];
  if (s.link === 'disconnected') return HUD_TEXT.notConnected[lang];
  const first = fill(HUD_TEXT.link, {
    link: s.link,
    mouse: s.live ? '' : HUD_TEXT.mouseInCharge,
    state: (s.stateRateHz ?? 0).toFixed(0),
    rtt: s.rttMs === undefined ? '—' : `${s.rttMs.toFixed(1)} ms`,
    force: (s.forceRateHz ?? 0).toFixed(0),
  });
  const clamped = (['right', 'left'] as const)
    .map((side) => {
      const h = s.hands?.[side];
      const reasons: Label[] = [];
      if (h?.clampedHost) reasons.push(HUD_TEXT.clampedMax);
      if (h?.clampedDevice) reasons.push(HUD_TEXT.clampedDevice);
      const why = reasons.map((w) => w[lang]).join('+');
      const grip = h && h.status !== 'ok' ? fill(HUD_TEXT.grip, { status: h.status })[lang] : '';
      return fill(HUD_TEXT.clampedHand, { side: BODY_TEXT[side], why: why || HUD_TEXT.clampedNo[lang], grip })[lang];
    })
    .join(lang === 'ja' ? '、' : ', ');
  const errors = fill(HUD_TEXT.linkErrors, {
    errors: s.frameErrors ?? 0,
    rx: s.deviceRxErrors ?? 0,
    trips: s.watchdogTrips ?? 0,
    clamped,
  });
  return `${first[lang]}\n${errors[lang]}`;
}

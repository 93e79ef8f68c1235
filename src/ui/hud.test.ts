import { describe, expect, it } from 'vitest';
import type { MindEvent } from '../mind/events';
import type { MindSnapshot } from '../mind/mind';
import { currentMoves, formatVisitorHud, predictionLabel, vhStateLabel, type VisitorFigures } from './hud';

const reaction = (reaction: string, arm?: 'left' | 'right'): MindEvent =>
  ({ t: 0, kind: 'reaction', id: 1, reaction, region: 'head', arm }) as MindEvent;

const decision = (pattern: 1 | 2 | 3 | 4 | 5, vh: string, avatar: string, predictedTimeS: number) =>
  ({ pattern, glyph: '①', vh, avatar, predictedTimeS, pos: [0, 0, 0], probability: 0.8 }) as MindSnapshot['decision'];

describe('the visitor HUD', () => {
  it('says the VH’s state in words, from the state machines and the latest reaction of each part', () => {
    const moves = currentMoves([
      reaction('slip'),
      reaction('parry', 'left'),
      reaction('step back'),
      reaction('block', 'right'),
    ]);
    expect(moves).toEqual({ body: 'step back', left: 'parry', right: 'block' });
    expect(vhStateLabel({ body: 'wait', left: 'wait', right: 'wait' }, moves)).toEqual({
      en: 'VH: ready',
      ja: 'VH：構え',
    });
    expect(vhStateLabel({ body: 'dodge', left: 'guard', right: 'wait' }, { body: 'slip', left: 'block' })).toEqual({
      en: 'VH: dodging · guarding left',
      ja: 'VH：よけている・左腕でガード',
    });
    expect(vhStateLabel({ body: 'dodge', left: 'guard', right: 'attack' }, moves).en).toBe(
      'VH: stepping back · parrying left · attacking right',
    );
  });

  it('gives the decision contact in one line: who hits what, how soon, how likely', () => {
    expect(predictionLabel(decision(1, 'head', 'right_hand', 1.18), 1)).toEqual({
      en: 'VH predicts: your right hand will hit its head in 0.18 s (p 0.80)',
      ja: 'VH の予測：あなたの右手が VH の頭に当たる（0.18 秒後、確率 0.80）',
    });
    expect(predictionLabel(decision(3, 'left_forearm', 'right_hand', 1), 1.1).en).toBe(
      'VH predicts: its left forearm will block your right hand just now (p 0.80)',
    );
    expect(predictionLabel(decision(2, 'left_hand', 'chest', 1), 2).en).toBe('VH predicts: nothing coming');
    expect(predictionLabel(undefined, 0).ja).toBe('VH の予測：接触なし');
  });

  it('shows the score and whether time is paused or slowed, in the page’s language', () => {
    const f: VisitorFigures = {
      mind: undefined,
      predicting: false,
      moves: {},
      simTimeS: 0,
      score: { landed: 1, vhAttacks: 5, landedOnYou: 2, blocked: 3, dodged: 4 },
      clock: 'real time',
      timeScale: 0.25,
    };
    expect(formatVisitorHud(f, 'en')).toEqual([
      'VH: no reaction (prediction off)',
      'Score: you landed 1 · blocked 3 · dodged 4 · VH landed 2 of 5',
      'Slow motion 0.25×',
    ]);
    expect(formatVisitorHud({ ...f, clock: 'paused' }, 'ja')).toEqual([
      'VH：反応なし（予測オフ）',
      'スコア：あなたの命中 1・ブロック 3・回避 4・VH の命中 2／5 回',
      '一時停止中（Space で再開、. で 1 フレーム）',
    ]);
  });
});

import { describe, expect, it } from 'vitest';
import { PAPER_DESIGN, trialList } from './design';
import type { Region } from './regions';
import {
  accuracy,
  aggregate,
  answerTo,
  confusionMatrix,
  diagonalMean,
  fromCsv,
  fromJson,
  select,
  studyExport,
  toCsv,
  toJson,
  type Answer,
} from './results';

let trial = 0;
function answer(region: Region, given: Region, more: Partial<Answer> = {}): Answer {
  return {
    participant: 'P01',
    trial: trial++,
    attack: { region, arm: 'left' },
    condition: 'reaction',
    occlusion: 1,
    answer: given,
    correct: region === given,
    responseMs: 1000 + trial,
    training: false,
    ...more,
  };
}

// 3 head-left (2 right), 2 head-right (1 right), 1 chest-left (wrong), no chest-right; one 'none' answer.
const answers: Answer[] = [
  answer('head-left', 'head-left'),
  answer('head-left', 'head-left'),
  answer('head-left', 'chest-left'),
  answer('head-right', 'head-right'),
  answer('head-right', 'head-left'),
  answer('chest-left', 'chest-right'),
  answer('chest-right', 'chest-right', { condition: 'none' }),
];

describe('confusion matrix and accuracy', () => {
  it('count answers by attacked region (rows) and answer (columns), in the paper order', () => {
    const m = confusionMatrix(select(answers, { condition: 'reaction' }));
    expect(m.counts).toEqual([
      [2, 0, 1, 0],
      [1, 1, 0, 0],
      [0, 0, 0, 1],
      [0, 0, 0, 0],
    ]);
    expect(m.answersPerRow).toEqual([3, 2, 1, 0]);
    expect(m.shares[0]).toEqual([2 / 3, 0, 1 / 3, 0]);
    expect(m.shares[1]).toEqual([0.5, 0.5, 0, 0]);
    expect(m.shares[3]).toEqual([0, 0, 0, 0]);
    expect(accuracy(select(answers, { condition: 'reaction' }))).toBeCloseTo(3 / 6, 12);
    expect(accuracy(answers)).toBeCloseTo(4 / 7, 12);
    expect(accuracy([])).toBe(0);
    expect(diagonalMean(m.shares)).toBeCloseTo((2 / 3 + 0.5 + 0 + 0) / 4, 12);
  });
  it('select by condition, occlusion and practice', () => {
    const mixed = [
      answer('head-left', 'head-left', { occlusion: 0.6 }),
      answer('head-left', 'head-right', { occlusion: 0.6, training: true }),
      ...answers,
    ];
    expect(select(mixed, { occlusion: 0.6 })).toHaveLength(2);
    expect(select(mixed, { occlusion: 0.6, training: false })).toHaveLength(1);
    expect(select(mixed, { condition: 'none' })).toHaveLength(1);
    expect(select(mixed, {})).toHaveLength(mixed.length);
  });
  it("the paper's accuracy (diagonal mean) is the share correct when regions are balanced", () => {
    const balanced = (['head-left', 'head-right', 'chest-left', 'chest-right'] as const).flatMap((r, i) => [
      answer(r, r),
      answer(r, i === 0 ? 'head-right' : r),
    ]);
    expect(diagonalMean(confusionMatrix(balanced).shares)).toBeCloseTo(accuracy(balanced), 12);
  });
  it('answerTo scores a trial', () => {
    const [t0] = trialList({ ...PAPER_DESIGN, seed: 3 });
    const a = answerTo(t0, { participant: 'P9', answer: t0.attack.region, responseMs: 812.5, confidence: 4 });
    expect(a).toStrictEqual({
      participant: 'P9',
      trial: 0,
      attack: t0.attack,
      condition: t0.condition,
      occlusion: 1,
      answer: t0.attack.region,
      correct: true,
      responseMs: 812.5,
      confidence: 4,
      training: false,
    });
    expect(answerTo(t0, { participant: 'P9', answer: 'chest-right', responseMs: 1 }).correct).toBe(
      t0.attack.region === 'chest-right',
    );
  });
});

const AWKWARD = ['a,b', 'say "hi"', 'two\nlines', 'crlf\r\nline', ' padded ', '被験者 01', '"', ',', '=1+1'];

describe('CSV', () => {
  it('has exactly the issue’s header for the paper design', () => {
    const csv = toCsv(answers);
    expect(csv.split('\r\n')[0]).toBe('participant,trial,attack,condition,occlusion,answer,correct,response_time_ms');
    expect(csv.split('\r\n')[1]).toBe('P01,0,head-left/left-arm,reaction,1,head-left,true,1001');
    expect(csv.split('\r\n')).toHaveLength(answers.length + 2);
  });
  it('round-trips awkward participant ids, confidence and practice answers exactly', () => {
    const all = AWKWARD.map((p, i) =>
      answer(i % 2 ? 'chest-left' : 'head-right', 'chest-left', {
        participant: p,
        occlusion: [0.6, 0.8, 1][i % 3],
        responseMs: 1234.5678901 * i,
        ...(i % 3 ? { confidence: 1 + (i % 5) } : {}),
        training: i < 2,
      }),
    );
    const csv = toCsv(all);
    expect(csv.split('\r\n')[0]).toMatch(/,response_time_ms,confidence,training$/);
    expect(fromCsv(csv)).toStrictEqual(all);
    expect(fromCsv(toCsv(answers))).toStrictEqual(answers);
    expect(fromCsv(`\uFEFF${csv.replace(/\r\n(?=[^"]*$)/g, '\n')}`)).toStrictEqual(all);
    expect(fromCsv(toCsv([]))).toEqual([]);
  });
  it('rejects malformed input, naming the line and the field', () => {
    const good = toCsv([answers[0], answer('head-right', 'head-right', { participant: 'two\nlines' }), answers[1]]);
    const lines = good.split('\r\n');
    const bad = (i: number, from: string, to: string) => {
      const l = [...lines];
      l[i] = l[i].replace(from, to);
      return l.join('\r\n');
    };
    // Line 2 is the first answer; the second spans lines 3 and 4 (one item of `lines`), so the third is on line 5.
    expect(() => fromCsv(bad(3, 'head-left/left-arm', 'head-top/left-arm'))).toThrow(/^line 5, attack: .*head-top/);
    expect(() => fromCsv(bad(1, ',true,', ',false,'))).toThrow(/^line 2, correct: says false/);
    expect(() => fromCsv(bad(1, ',true,', ',yes,'))).toThrow(/^line 2, correct: true or false/);
    expect(() => fromCsv(bad(1, ',1001', ','))).toThrow(/^line 2, response_time_ms: a time/);
    expect(() => fromCsv(bad(1, ',1001', ',-3'))).toThrow(/^line 2, response_time_ms/);
    expect(() => fromCsv(bad(1, ',0,', ',0.5,'))).toThrow(/^line 2, trial: a whole number/);
    expect(() => fromCsv(bad(1, ',1,', ',1.5,'))).toThrow(/^line 2, occlusion/);
    expect(() => fromCsv(bad(1, ',reaction,', ',maybe,'))).toThrow(/^line 2, condition/);
    expect(() => fromCsv(bad(1, ',head-left,true', ',head,true'))).toThrow(/^line 2, answer/);
    expect(() => fromCsv(bad(1, 'P01,', ',P01,'))).toThrow(/^line 2: 9 fields, but the header has 8/);
    expect(() => fromCsv(bad(0, 'trial', 'trials'))).toThrow(/^line 1: the header must be/);
    expect(() => fromCsv(bad(1, 'P01', 'P"01'))).toThrow(/^line 2: a quote inside an unquoted field/);
    expect(() => fromCsv(bad(1, 'P01', '"P01"x'))).toThrow(/^line 2: text after a closing quote/);
    expect(() => fromCsv(bad(2, 'lines"', 'lines"x'))).toThrow(/^line 4: text after a closing quote/);
    expect(() => fromCsv(`${lines[0]}\r\n"P01,0`)).toThrow(/^line 2: a quoted field is not closed/);
    expect(() => fromCsv('')).toThrow(/^line 1: no header/);
  });
});

describe('JSON', () => {
  it('round-trips an export', () => {
    const e = studyExport(answers, new Date('2025-01-02T03:04:05Z'));
    expect(e.exportedAt).toBe('2025-01-02T03:04:05.000Z');
    expect(fromJson(toJson(e))).toStrictEqual(e);
  });
  it('rejects what is not an export, saying where', () => {
    const e = studyExport(answers);
    expect(() => fromJson('{')).toThrow(/^not JSON/);
    expect(() => fromJson('[]')).toThrow(/not a study export/);
    expect(() => fromJson(JSON.stringify({ ...e, format: 'other' }))).toThrow(/^format/);
    expect(() => fromJson(JSON.stringify({ ...e, version: 2 }))).toThrow(/^version: 1 expected, got 2/);
    expect(() => fromJson(JSON.stringify({ ...e, exportedAt: 'yesterday' }))).toThrow(/^exportedAt/);
    const broken = { ...e, answers: [...e.answers] };
    broken.answers[3] = { ...broken.answers[3], attack: { region: 'head-right', arm: 'middle' } as never };
    expect(() => fromJson(JSON.stringify(broken))).toThrow(/^answers\[3\]\.attack/);
    broken.answers[3] = { ...answers[3], confidence: 6 };
    expect(() => fromJson(JSON.stringify(broken))).toThrow(/^answers\[3\]\.confidence/);
  });
});

describe('aggregate', () => {
  it('merges two exports into their union, dropping a duplicated answer', () => {
    const a = studyExport(answers.slice(0, 4));
    const b = studyExport([answers[3], ...answers.slice(4), answer('head-left', 'head-left', { participant: 'P02' })]);
    const merged = aggregate([a, b]);
    expect(merged.answers).toEqual([...answers, b.answers[4]]);
    expect(merged.duplicates).toBe(1);
    expect(merged.conflicts).toEqual([]);
    expect(aggregate([a, b, fromJson(toJson(b))]).answers).toEqual(merged.answers);
  });
  it('keeps the first of two different answers with the same identity, and reports the other', () => {
    const other = { ...answers[0], answer: 'head-right' as const, correct: false };
    const merged = aggregate([studyExport(answers), studyExport([other])]);
    expect(merged.answers).toEqual(answers);
    expect(merged.conflicts).toEqual([other]);
  });
});

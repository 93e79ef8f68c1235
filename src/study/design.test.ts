import { describe, expect, it } from 'vitest';
import { PAPER_DESIGN, trialList, validateDesign, type StudyDesign, type Trial } from './design';
import { ATTACKS, attackKey } from './regions';

const design = (d: Partial<StudyDesign> = {}): StudyDesign => ({ ...PAPER_DESIGN, participant: 'P01', ...d });
const count = (trials: Trial[], f: (t: Trial) => boolean) => trials.filter(f).length;

describe('study design', () => {
  it("the paper's is valid once a participant is named", () => {
    expect(validateDesign(design())).toEqual([]);
    expect(validateDesign(PAPER_DESIGN).map((i) => i.key)).toEqual(['error.participant']);
  });
  it('reports each problem, in words either language can show', () => {
    const issues = validateDesign(
      design({ clipsPerCondition: 12, seed: -1, conditions: [], occlusions: [0.6, 0.6, 1.2], training: 1.5 }),
    );
    expect(issues.map((i) => i.key)).toEqual([
      'error.seed',
      'error.clipsPerCondition',
      'error.conditions',
      'error.occlusions',
      'error.occlusion',
      'error.training',
    ]);
    expect(issues[1].message.en).toMatch(/positive multiple of 8/);
    expect(issues[4].message.ja).toMatch(/1\.2/);
    expect(() => trialList(design({ clipsPerCondition: 0 }))).toThrow(/multiple of 8/);
  });
});

describe('trial list', () => {
  it("gives the paper's 16 clips per condition, each attack twice, in one random order", () => {
    const trials = trialList(design());
    expect(trials).toHaveLength(32);
    expect(trials.map((x) => x.index)).toEqual(trials.map((_, i) => i));
    for (const condition of ['reaction', 'none'] as const)
      for (const a of ATTACKS) {
        const these = trials.filter((x) => x.condition === condition && attackKey(x.attack) === attackKey(a));
        expect(these.map((x) => x.variation).sort()).toEqual([0, 1]);
      }
    expect(count(trials, (x) => x.training || x.occlusion !== 1)).toBe(0);
    // Conditions are interleaved, not in blocks.
    expect(new Set(trials.slice(0, 16).map((x) => x.condition)).size).toBe(2);
  });
  it('balances every condition × occlusion, puts practice first, and never repeats a recording', () => {
    const trials = trialList(design({ occlusions: [0.6, 0.8, 1], training: 10 }));
    expect(trials).toHaveLength(10 + 2 * 3 * 16);
    expect(trials.slice(0, 10).every((x) => x.training)).toBe(true);
    const main = trials.slice(10);
    expect(main.every((x) => !x.training)).toBe(true);
    for (const condition of ['reaction', 'none'] as const)
      for (const occlusion of [0.6, 0.8, 1])
        for (const a of ATTACKS)
          expect(
            count(main, (x) => x.condition === condition && x.occlusion === occlusion && x.attack === a),
            `${condition} ${occlusion} ${attackKey(a)}`,
          ).toBe(2);
    // Practice: the 8 attacks with the first condition × occlusion, then a second round with the next.
    const practice = trials.slice(0, 10);
    expect(count(practice, (x) => x.condition === 'reaction' && x.occlusion === 0.6)).toBe(8);
    expect(count(practice, (x) => x.condition === 'reaction' && x.occlusion === 0.8)).toBe(2);
    expect(new Set(practice.filter((x) => x.occlusion === 0.6).map((x) => x.attack)).size).toBe(8);
    const recordings = trials.map((x) => `${attackKey(x.attack)} ${x.condition} ${x.variation}`);
    expect(new Set(recordings).size).toBe(trials.length);
  });
  it('is the same for the same seed and in another order for another', () => {
    const a = trialList(design({ seed: 7 }));
    expect(trialList(design({ seed: 7, participant: 'someone else' }))).toEqual(a);
    const b = trialList(design({ seed: 8 }));
    expect(b).not.toEqual(a);
    const cells = (ts: Trial[]) => ts.map((x) => `${attackKey(x.attack)} ${x.condition} ${x.variation}`).sort();
    expect(cells(b)).toEqual(cells(a));
  });
});

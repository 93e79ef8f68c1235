import { describe, expect, it } from 'vitest';
import { PAPER_RESULTS } from './paper-results';
import { diagonalMean } from './results';

describe("the paper's Fig. 17 and 18", () => {
  it('rows sum to 1 within the printed rounding', () => {
    for (const m of Object.values(PAPER_RESULTS))
      for (const row of m.shares) expect(Math.abs(row.reduce((s, x) => s + x, 0) - 1)).toBeLessThanOrEqual(0.0015);
  });
  it('diagonal means give the printed accuracies: 0.802 exactly, 0.3335 for the printed 0.333', () => {
    expect(diagonalMean(PAPER_RESULTS.reaction.shares).toFixed(3)).toBe('0.802');
    expect(PAPER_RESULTS.reaction.accuracy).toBe(0.802);
    // Fig. 18's printed shares are rounded; their diagonal mean is half a unit in the last place above 0.333.
    expect(diagonalMean(PAPER_RESULTS.none.shares)).toBeCloseTo(0.3335, 12);
    expect(PAPER_RESULTS.none.accuracy).toBe(0.333);
  });
  it('are counts out of 24 per row, whose diagonals give exactly 0.802 and 0.333', () => {
    for (const m of Object.values(PAPER_RESULTS)) {
      const counts = m.shares.map((row) => row.map((x) => Math.round(x * 24)));
      m.shares.forEach((row, i) => row.forEach((x, j) => expect(Math.abs(x - counts[i][j] / 24)).toBeLessThan(5e-4)));
      for (const row of counts) expect(row.reduce((s, c) => s + c, 0)).toBe(24);
      const diagonal = counts.reduce((s, row, i) => s + row[i], 0);
      expect((diagonal / 96).toFixed(3)).toBe(m.accuracy.toFixed(3));
    }
  });
});

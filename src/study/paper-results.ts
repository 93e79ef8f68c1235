// The paper's legibility results (4.3): Fig. 17 (with reaction) and Fig. 18 (without), as printed. Rows are the
// attacked region (正答), columns the observers' answer (被験者の解答), both in REGIONS' order: 左頭, 右頭, 左胸, 右胸.
//
// The printed shares are rounded to 3 decimals, so a few rows sum to 0.999 or 1.001. Each is n / 24 to within that
// rounding (so, it seems, 24 answers per region: the paper does not say), which gives Fig. 17's diagonal 77 / 96 = 0.802 and Fig. 18's 32 / 96 = 0.333,
// the printed accuracies. The mean of the printed diagonal matches for Fig. 17 (0.802) but is 0.3335 for Fig. 18,
// half a unit in the last place above its printed 0.333: the rounding of the shares, not a different definition.
import type { Condition } from './design';

export interface PaperMatrix {
  figure: number;
  condition: Condition;
  shares: number[][];
  /** 識別正答率 as printed under the figure. */
  accuracy: number;
}

export const PAPER_RESULTS: Readonly<Record<Condition, PaperMatrix>> = {
  reaction: {
    figure: 17,
    condition: 'reaction',
    shares: [
      [0.833, 0.083, 0.083, 0],
      [0.208, 0.708, 0, 0.083],
      [0.083, 0, 0.792, 0.125],
      [0, 0, 0.125, 0.875],
    ],
    accuracy: 0.802,
  },
  none: {
    figure: 18,
    condition: 'none',
    shares: [
      [0.625, 0.125, 0.25, 0],
      [0.417, 0.417, 0.083, 0.083],
      [0.25, 0.417, 0.167, 0.167],
      [0.125, 0.625, 0.125, 0.125],
    ],
    accuracy: 0.333,
  },
};

// The decision rule over predicted contacts (paper 3.4): high stops the prediction, medium keeps it going
// for a window, low keeps it going; the decision contact is the most important and, among equals, the earliest.
import type { Role } from '../body/roles';
import type { Vec3 } from '../math/vec';
import { IMPORTANCE_RANK, type Importance, type Pattern } from './classify';

export interface PredictedContact {
  vhRole: Role;
  userRole: Role;
  pattern: Pattern;
  importance: Importance;
  /** World position, m. */
  pos: Vec3;
  /** Position in each body's local frame, m. */
  vhLocal: Vec3;
  userLocal: Vec3;
  /** Sim α time when the prediction started (the real time), s. */
  realTimeS: number;
  /** Predicted time of the contact (Sim α clock), s. */
  predictedTimeS: number;
  normalForceN: number;
}

export function decisionContact(contacts: readonly PredictedContact[]): PredictedContact | undefined {
  let best: PredictedContact | undefined;
  for (const c of contacts) {
    if (!best) best = c;
    else {
      const d = IMPORTANCE_RANK[c.importance] - IMPORTANCE_RANK[best.importance];
      if (d > 0 || (d === 0 && c.predictedTimeS < best.predictedTimeS)) best = c;
    }
  }
  return best;
}

/** Whether the prediction should stop at predicted time t, given the contacts found so far. */
export function shouldStopPredicting(contacts: readonly PredictedContact[], t: number, mediumWindowS: number): boolean {
  let firstMedium = Infinity;
  for (const c of contacts) {
    if (c.importance === 'high') return true;
    if (c.importance === 'medium') firstMedium = Math.min(firstMedium, c.predictedTimeS);
  }
  return t >= firstMedium + mediumWindowS;
}

/** How much each importance counts when the patterns of an ensemble's rollouts are weighed by probability. */
export const IMPORTANCE_WEIGHT: Record<Importance, number> = { high: 1, medium: 0.3, low: 0.1 };

export interface EnsembleDecision {
  decision: PredictedContact | undefined;
  /** Share of the rollouts whose decision contact has the chosen pattern. */
  probability: number;
  /** Share of the rollouts per pattern (of their decision contacts). */
  patternShare: Partial<Record<Pattern, number>>;
}

/**
 * The decision of an ensemble (ours; the paper has one rollout): each rollout's decision contact votes for
 * its pattern; the pattern with the largest importance weight × probability wins (so a ① in a third of the
 * rollouts outweighs a ③ in the rest), and its contact is the earliest among the rollouts that predicted it,
 * so a dodge is paced for the soonest plausible hit. With one rollout it is that rollout's decision contact.
 */
export function ensembleDecision(decisions: readonly (PredictedContact | undefined)[]): EnsembleDecision {
  const n = decisions.length;
  const byPattern = new Map<Pattern, PredictedContact[]>();
  for (const d of decisions) if (d) byPattern.set(d.pattern, [...(byPattern.get(d.pattern) ?? []), d]);
  const patternShare: Partial<Record<Pattern, number>> = {};
  let best: { score: number; contacts: PredictedContact[] } | undefined;
  for (const [pattern, contacts] of byPattern) {
    patternShare[pattern] = contacts.length / n;
    const score = IMPORTANCE_WEIGHT[contacts[0].importance] * (contacts.length / n);
    const tie = best && score === best.score && contacts[0].pattern < best.contacts[0].pattern;
    if (!best || score > best.score || tie) best = { score, contacts };
  }
  if (!best) return { decision: undefined, probability: 0, patternShare };
  const decision = best.contacts.reduce((a, b) => (b.predictedTimeS < a.predictedTimeS ? b : a));
  return { decision, probability: best.contacts.length / n, patternShare };
}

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

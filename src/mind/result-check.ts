// A Sim β result is checked before the mind uses it: a worker that sends NaN, unknown bodies or times outside the
// horizon is faulty (a NaN contact once made Sim α diverge on every punch), so its result is dropped.
import { humanRoles } from '../body/roles';
import type { PredictedContact } from './decision';
import type { PredictionRequest, PredictionResult } from './sim-beta';

/** Slack on the horizon: a rollout may end one Sim β step past it, s. */
const HORIZON_SLACK_S = 0.05;
const KNOWN_ROLES = new Set<string>(humanRoles(false));

const finite = (xs: readonly number[]) => xs.every(Number.isFinite);

function contactProblem(
  c: PredictedContact,
  req: Pick<PredictionRequest, 'realTimeS' | 'horizonS'>,
): string | undefined {
  if (!KNOWN_ROLES.has(c.vhRole) || !KNOWN_ROLES.has(c.userRole)) return `unknown body ${c.vhRole} / ${c.userRole}`;
  if (!finite([...c.pos, ...c.vhLocal, ...c.userLocal, c.normalForceN, c.predictedTimeS]))
    return 'a contact that is not finite';
  if (c.predictedTimeS < req.realTimeS - 1e-9 || c.predictedTimeS > req.realTimeS + req.horizonS + HORIZON_SLACK_S)
    return `a contact at ${c.predictedTimeS} s, outside the horizon`;
  return undefined;
}

/** Why a result cannot be used for this request, or undefined when it can. */
export function resultProblem(
  req: Pick<PredictionRequest, 'id' | 'realTimeS' | 'horizonS'>,
  r: PredictionResult,
): string | undefined {
  if (r.id !== req.id) return `the answer to request ${r.id}, not ${req.id}`;
  if (!Number.isFinite(r.lookAheadS) || r.lookAheadS < 0 || r.lookAheadS > req.horizonS + HORIZON_SLACK_S)
    return `a look-ahead of ${r.lookAheadS} s`;
  if (!Number.isFinite(r.probability) || r.probability < 0 || r.probability > 1)
    return `a probability of ${r.probability}`;
  for (const c of [...r.contacts, ...(r.decision ? [r.decision] : [])]) {
    const p = contactProblem(c, req);
    if (p) return p;
  }
  if (!r.handPath.every((p) => finite(p))) return 'a hand path that is not finite';
  return undefined;
}

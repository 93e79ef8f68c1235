// Sim β fidelity (rvh.compareSimBeta): the worker predicts `steps` of its steps from Sim α's current state under
// Sim α's own controls; Sim α then takes the same time; the largest difference of any body's position. Needs
// the VH's mind off (its reactions would change the controls) and, for a bit-exact answer, Δt1 = Δt0.
import { fill } from '../i18n/catalog';
import { APP_TEXT, refusal } from './app-text';
import { HUMANS, humanRoles } from '../body/roles';
import type { Predictor } from '../mind/predictor';
import type { PredictionRequest, PredictionResult } from '../mind/sim-beta';
import type { SimAlpha } from '../game/sim-alpha';

export interface FidelityFigure {
  steps: number;
  maxDifferenceM: number;
  betaTimestepS: number;
}

export async function compareSimBeta(
  alpha: SimAlpha,
  predictor: Predictor,
  betaTimestepS: number,
  steps: number,
  /** Sim α's steps, through the page's stepper. */
  step: (n: number) => Promise<unknown>,
): Promise<FidelityFigure> {
  if (alpha.mind?.params.predictionEnabled) {
    throw refusal(APP_TEXT.fidelityMindOn);
  }
  const stride = Math.round(betaTimestepS / alpha.timestep);
  if (Math.abs(stride * alpha.timestep - betaTimestepS) > 1e-12) {
    throw refusal(fill(APP_TEXT.fidelityTimestep, { beta: betaTimestepS, alpha: alpha.timestep }));
  }
  const record = HUMANS.flatMap((human) => humanRoles(alpha.scene.upperBody).map((role) => ({ human, role })));
  const req: PredictionRequest = {
    id: -1,
    state: alpha.getState(),
    realTimeS: alpha.time,
    vhReaches: [],
    handPlans: alpha.handPlans(alpha.time),
    horizonS: steps * betaTimestepS,
    mediumWindowS: 10,
    record,
  };
  const result = await new Promise<PredictionResult>((resolve, reject) => {
    predictor.request(req, { onResult: resolve, onError: (m) => reject(new Error(m)) });
  });
  const beta = result.trajectory ?? [];
  let worst = 0;
  for (const row of beta) {
    await step(stride);
    alpha.world.positionsOf(record).forEach((x, k) => (worst = Math.max(worst, Math.abs(x - row[k]))));
  }
  return { steps: beta.length, maxDifferenceM: worst, betaTimestepS };
}

// Sim β (paper 3.3, Fig. 7): a second World of the same model, seeded with Sim α's integration state and
// stepped ahead with the same controllers; the VH continues its reaches and the user's hand follows its plan
// (the extrapolated trajectory for the hand judged likely to hit). A rollout classifies contacts between the
// humans as they are found and stops by the decision rule. The worker (src/workers/sim-beta.worker.ts) and the
// in-process predictor both run `rollout`.
import type { Side } from '../body/roles';
import type { Reach } from '../control/reach';
import type { Vec3 } from '../math/vec';
import { DivergenceError } from '../physics/sim';
import type { BodyRefName, World } from '../world/world';
import { classifyContact } from './classify';
import { stepCommands } from './commands';
import { decisionContact, ensembleDecision, shouldStopPredicting, type PredictedContact } from './decision';
import { handPlanTarget, type HandPlan } from './hand-plan';

export interface PredictionRequest {
  id: number;
  /** Sim α's mjSTATE_INTEGRATION state at the start of the prediction. */
  state: Float64Array;
  /** Sim α time of that state (the "real time" of the prediction), s. */
  realTimeS: number;
  vhReaches: Reach[];
  handPlans: Partial<Record<Side, HandPlan>>;
  /** An ensemble's further members: other plausible plans of the hands, each a rollout of its own (K − 1). */
  members?: Partial<Record<Side, HandPlan>>[];
  horizonS: number;
  mediumWindowS: number;
  /** Bodies whose positions to return every step (accuracy checks); usually none. */
  record?: BodyRefName[];
}

export type StopReason = 'high' | 'medium window' | 'horizon' | 'diverged';

export interface PredictionResult {
  id: number;
  contacts: PredictedContact[];
  decision?: PredictedContact;
  /** How far ahead of the request's real time the prediction reached, s. */
  lookAheadS: number;
  steps: number;
  stoppedBy: StopReason;
  /** The planned user-hand path, sampled every 10 ms up to the decision contact, for the overlay. */
  handPath: Vec3[];
  /** Recorded positions: per step, the requested bodies' positions flattened. */
  trajectory?: number[][];
  /** Each ensemble member's decision contact, in member order (one entry for a single rollout). */
  memberDecisions: (PredictedContact | undefined)[];
  /** Each member's planned hand path: the fan the overlay draws. */
  fan: Vec3[][];
  /** Share of the members whose decision contact has the pattern of `decision`. */
  probability: number;
}

const HAND_PATH_INTERVAL_S = 0.01;
/** Steps between the points where a rollout yields (to stream contacts, and to let a newer request pre-empt it). */
export const ROLLOUT_CHUNK_STEPS = 25;

/** Simulated seconds per wall second. */
export function predictionSpeed(lookAheadS: number, wallMs: number): number {
  return lookAheadS / Math.max(wallMs / 1000, 1e-9);
}

/**
 * One prediction: restore Sim α's state into `world`, step it under the request's commands, classify each new
 * contact pair, and stop by the decision rule or the horizon. Yields the contacts found in each chunk of
 * ROLLOUT_CHUNK_STEPS steps; returns the result.
 */
export function* rollout(world: World, req: PredictionRequest): Generator<PredictedContact[], PredictionResult, void> {
  if (req.state.length !== world.stateSize) {
    throw new Error(
      `Sim β state size ${world.stateSize} differs from Sim α's ${req.state.length}: are both on the same model?`,
    );
  }
  world.setState(req.state);
  const contacts: PredictedContact[] = [];
  const seen = new Set<string>();
  const trajectory: number[][] | undefined = req.record?.length ? [] : undefined;
  const end = req.realTimeS + req.horizonS;
  const commands = (t: number) => stepCommands(req.vhReaches, req.handPlans, t);
  let steps = 0;
  let stoppedBy: StopReason | undefined;
  while (!stoppedBy) {
    const found: PredictedContact[] = [];
    for (let i = 0; i < ROLLOUT_CHUNK_STEPS && !stoppedBy; i++) {
      try {
        world.step(commands);
      } catch (e) {
        if (!(e instanceof DivergenceError)) throw e;
        stoppedBy = 'diverged';
        break;
      }
      steps++;
      if (trajectory && req.record) trajectory.push(world.positionsOf(req.record));
      for (const c of world.contacts) {
        const key = `${c.vhRole}|${c.avatarRole}`;
        if (seen.has(key)) continue;
        seen.add(key);
        // A pair already touching at the first step is Sim α's present, not a prediction: a glove resting on the
        // avatar's arm was the earliest contact of every rollout, and each decision on it was already past.
        if (steps === 1) continue;
        const pc: PredictedContact = {
          vhRole: c.vhRole,
          userRole: c.avatarRole,
          ...classifyContact(c.vhRole, c.avatarRole),
          pos: c.pos,
          vhLocal: world.localPoint('vh', c.vhRole, c.pos),
          userLocal: world.localPoint('avatar', c.avatarRole, c.pos),
          realTimeS: req.realTimeS,
          predictedTimeS: world.time,
          normalForceN: c.normalForceN,
        };
        contacts.push(pc);
        found.push(pc);
      }
      if (contacts.some((c) => c.importance === 'high')) stoppedBy = 'high';
      else if (shouldStopPredicting(contacts, world.time, req.mediumWindowS)) stoppedBy = 'medium window';
      else if (world.time >= end - 1e-9) stoppedBy = 'horizon';
    }
    yield found;
  }
  const decision = decisionContact(contacts);
  return {
    id: req.id,
    contacts,
    decision,
    lookAheadS: world.time - req.realTimeS,
    steps,
    stoppedBy,
    handPath: plannedHandPath(req.handPlans, req.realTimeS, decision?.predictedTimeS ?? world.time),
    trajectory,
    memberDecisions: [decision],
    fan: [],
    probability: decision ? 1 : 0,
  };
}

/** The request of one ensemble member: its own hand plans, nothing recorded but for the first. */
const memberRequest = (req: PredictionRequest, k: number): PredictionRequest =>
  k === 0
    ? { ...req, members: undefined }
    : { ...req, handPlans: memberPlans(req)[k], members: undefined, record: undefined };

/** Every member's hand plans in member order: the request's own, then each of `members`. */
export const memberPlans = (req: PredictionRequest): PredictionRequest['handPlans'][] => [
  req.handPlans,
  ...(req.members ?? []),
];

/**
 * A prediction under uncertainty: one rollout per member (the request's plans, then each of `members`), run in
 * turn from the same state, yielding each chunk's contacts; the result weighs the members' decision contacts
 * by probability (ensembleDecision). With no members it is the single rollout of the paper.
 */
export function* ensembleRollout(
  world: World,
  req: PredictionRequest,
): Generator<PredictedContact[], PredictionResult, void> {
  const results: PredictionResult[] = [];
  for (let k = 0; k <= (req.members?.length ?? 0); k++) results.push(yield* rollout(world, memberRequest(req, k)));
  return combineResults(results);
}

/** One result from those of several members (or of several workers' shares of an ensemble), in member order. */
export function combineResults(parts: readonly PredictionResult[]): PredictionResult {
  const first = parts[0];
  const memberDecisions = parts.flatMap((p) => p.memberDecisions);
  const fan = parts.flatMap((p) => (p.fan.length ? p.fan : [p.handPath]));
  const { decision, probability } = ensembleDecision(memberDecisions);
  return {
    ...first,
    contacts: parts.flatMap((p) => p.contacts),
    decision,
    lookAheadS: Math.max(...parts.map((p) => p.lookAheadS)),
    steps: parts.reduce((acc, p) => acc + p.steps, 0),
    memberDecisions,
    fan,
    probability,
  };
}

/** Run a prediction (every member of its ensemble) to its end in this thread, passing each contact on as found. */
export function runRollout(
  world: World,
  req: PredictionRequest,
  onContact?: (c: PredictedContact) => void,
): PredictionResult {
  const run = ensembleRollout(world, req);
  for (;;) {
    const next = run.next();
    if (next.done) return next.value;
    if (onContact) for (const c of next.value) onContact(c);
  }
}

/** The planned user-hand path from `fromS` up to `untilS` (the decision contact, or the end of the look-ahead). */
function plannedHandPath(plans: PredictionRequest['handPlans'], fromS: number, untilS: number): Vec3[] {
  const all = Object.values(plans);
  const plan = all.find((p) => p.kind === 'fit' || p.kind === 'reach') ?? all[0];
  const path: Vec3[] = [];
  if (plan) for (let t = fromS; t <= untilS + 1e-9; t += HAND_PATH_INTERVAL_S) path.push(handPlanTarget(plan, t).pos);
  return path;
}

// Sim β (paper 3.3, Fig. 7): a second MuJoCo instance of the same model, seeded with Sim α's integration
// state, stepped ahead with the same controllers; the VH continues its reaches and the user's hand follows
// its plan (the extrapolated trajectory for the hand judged likely to hit). Contacts between the humans are
// classified as they are found, and the decision rule says when to stop. Runs in the worker
// (src/workers/sim-beta.worker.ts) and, for tests and benchmarks, in-process.
import type { SceneOptions } from '../body/mjcf';
import type { HumanId, Role, Side } from '../body/roles';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from '../control/gains';
import { controlBoth, rigHumans, type Rigs } from '../control/humans';
import { reachTargets, type Reach } from '../control/reach';
import { rotateInverse, sub, toVec3, type Vec3 } from '../math/vec';
import { handPlanTarget, handTargets, type HandPlan } from './hand-plan';
import type { Mujoco } from '../physics/load-mujoco';
import { DivergenceError, Sim } from '../physics/sim';
import { generateSceneMjcf } from '../body/mjcf';
import { classifyContact } from './classify';
import { decisionContact, shouldStopPredicting, type PredictedContact } from './decision';

export interface PredictionRequest {
  id: number;
  /** Sim α's mjSTATE_INTEGRATION state at the start of the prediction. */
  state: Float64Array;
  /** Sim α time of that state (the "real time" of the prediction), s. */
  realTimeS: number;
  vhReaches: Reach[];
  handPlans: Partial<Record<Side, HandPlan>>;
  horizonS: number;
  mediumWindowS: number;
  /** Bodies whose positions to return every step (accuracy checks); usually none. */
  record?: { human: HumanId; role: Role }[];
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
}

const HAND_PATH_INTERVAL_S = 0.01;

export class SimBeta {
  readonly sim: Sim;
  private readonly rigs: Rigs;
  private readonly scratch = { p: new Float64Array(3), q: new Float64Array(4), o: new Float64Array(3) };

  constructor(mj: Mujoco, scene: SceneOptions, gains: ControlGains = DEFAULT_CONTROL_GAINS) {
    this.sim = new Sim(mj, generateSceneMjcf(scene));
    this.rigs = rigHumans(this.sim, scene, gains);
  }

  /** Start a prediction; step it with advance() until it reports done. */
  begin(req: PredictionRequest): PredictionRun {
    return new PredictionRun(this, req);
  }

  /** One Sim β step under the request's commands. */
  stepOnce(req: PredictionRequest): void {
    const t = this.sim.time;
    this.sim.beginStep();
    controlBoth(this.sim, this.rigs, { bodyTargets: reachTargets(req.vhReaches, t) }, { bodyTargets: handTargets(req.handPlans, t) });
    this.sim.endStep();
  }

  /** A world point in a body's local frame (relative to its centre of mass, axes of the body frame). */
  local(human: HumanId, role: Role, p: Vec3): Vec3 {
    const b = this.sim.bodyId(human, role);
    const c = this.sim.pos(b, this.scratch.p);
    const q = this.sim.quat(b, this.scratch.q);
    return rotateInverse(q, sub(p, c));
  }

  record(bodies: { human: HumanId; role: Role }[]): number[] {
    return bodies.flatMap((b) => toVec3(this.sim.pos(this.sim.bodyId(b.human, b.role), this.scratch.o)));
  }

  dispose(): void {
    this.sim.dispose();
  }
}

/** One prediction in progress; the worker advances it in chunks so a newer request can pre-empt it. */
export class PredictionRun {
  private readonly contacts: PredictedContact[] = [];
  private readonly seen = new Set<string>();
  private readonly trajectory: number[][] | undefined;
  private steps = 0;
  private stoppedBy: StopReason | undefined;

  constructor(
    private readonly beta: SimBeta,
    readonly req: PredictionRequest,
  ) {
    if (req.state.length !== beta.sim.stateSize) throw new Error(`Sim β state size ${beta.sim.stateSize} differs from Sim α's ${req.state.length}: are both on the same model?`);
    beta.sim.setState(req.state);
    this.trajectory = req.record?.length ? [] : undefined;
  }

  get done(): boolean {
    return this.stoppedBy !== undefined;
  }

  /** Run up to maxSteps; returns contacts found in this chunk. */
  advance(maxSteps: number): PredictedContact[] {
    const found: PredictedContact[] = [];
    const sim = this.beta.sim;
    const end = this.req.realTimeS + this.req.horizonS;
    for (let i = 0; i < maxSteps && !this.stoppedBy; i++) {
      try {
        this.beta.stepOnce(this.req);
      } catch (e) {
        if (!(e instanceof DivergenceError)) throw e;
        this.stoppedBy = 'diverged';
        break;
      }
      this.steps++;
      if (this.trajectory && this.req.record) this.trajectory.push(this.beta.record(this.req.record));
      for (const c of sim.contacts) {
        const key = `${c.vhRole}|${c.avatarRole}`;
        if (this.seen.has(key)) continue;
        this.seen.add(key);
        const pc: PredictedContact = {
          vhRole: c.vhRole,
          userRole: c.avatarRole,
          ...classifyContact(c.vhRole, c.avatarRole),
          pos: c.pos,
          vhLocal: this.beta.local('vh', c.vhRole, c.pos),
          userLocal: this.beta.local('avatar', c.avatarRole, c.pos),
          realTimeS: this.req.realTimeS,
          predictedTimeS: sim.time,
          normalForceN: c.normalForceN,
        };
        this.contacts.push(pc);
        found.push(pc);
      }
      if (this.contacts.some((c) => c.importance === 'high')) this.stoppedBy = 'high';
      else if (shouldStopPredicting(this.contacts, sim.time, this.req.mediumWindowS)) this.stoppedBy = 'medium window';
      else if (sim.time >= end - 1e-9) this.stoppedBy = 'horizon';
    }
    return found;
  }

  result(): PredictionResult {
    const decision = decisionContact(this.contacts);
    // The planned hand path up to the decision contact (or the end of the look-ahead), for the overlay.
    const handPath: Vec3[] = [];
    const plan = Object.values(this.req.handPlans).find((p) => p.kind === 'fit') ?? Object.values(this.req.handPlans)[0];
    const until = decision?.predictedTimeS ?? this.beta.sim.time;
    if (plan) {
      for (let t = this.req.realTimeS; t <= until + 1e-9; t += HAND_PATH_INTERVAL_S) handPath.push(handPlanTarget(plan, t).pos);
    }
    return {
      id: this.req.id,
      contacts: [...this.contacts],
      decision,
      lookAheadS: this.beta.sim.time - this.req.realTimeS,
      steps: this.steps,
      stoppedBy: this.stoppedBy ?? 'horizon',
      handPath,
      trajectory: this.trajectory,
    };
  }

  /** Run to the end (in-process use). */
  finish(): PredictionResult {
    while (!this.done) this.advance(1000);
    return this.result();
  }
}

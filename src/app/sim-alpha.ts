// Sim α: the real-time world. Each step: input source → avatar hand targets, controllers of both humans,
// one MuJoCo step, cross-human contacts logged (DESIGN.md §1).
import { generateSceneMjcf, type SceneOptions } from '../body/mjcf';
import { HUMANS, SIDES, hand, humanRoles, type HumanId, type Role, type Side } from '../body/roles';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from '../control/gains';
import { controlBoth, rigHumans, type Rigs } from '../control/humans';
import { reachTargets } from '../control/reach';
import { durationForPeakSpeed } from '../control/min-jerk';
import { dist, toVec3, type Vec3 } from '../math/vec';
import { handTargets, type HandPlan } from '../mind/hand-plan';
import { PUNCH_RETURN_S, punchEndS, type Punch } from '../input/punch';
import { IDLE_SOURCE, type InputSource } from '../input/source';
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import type { Mujoco } from '../physics/load-mujoco';
import { Sim, type HumanContact } from '../physics/sim';
import type { Mind, MindSnapshot, MindWorld } from '../mind/mind';
import { RollingStats } from '../math/rolling-stats';

export interface BodyState {
  pos: Vec3;
  vel: Vec3;
  quat: [number, number, number, number];
}

export interface WorldState {
  time: number;
  vh: Record<string, BodyState>;
  avatar: Record<string, BodyState>;
  contacts: { vh: Role; avatar: Role; pos: Vec3; normalForceN: number }[];
  mind?: MindSnapshot;
}

export interface PunchRequest {
  hand: Side;
  target: Vec3;
  /** Seconds from now until the fist arrives; default from the peak speed. */
  duration?: number;
  peakSpeedMps?: number;
}

export const DEFAULT_PUNCH_PEAK_SPEED_MPS = 5;

export class SimAlpha implements MindWorld {
  readonly sim: Sim;
  private readonly rigs: Rigs;
  /** The VH's mind; without one the VH only holds its guard. */
  mind: Mind | undefined;
  private readonly roles: Role[];
  /** Guard hand positions of each human, world, from the reset pose. */
  readonly guardHands: Record<HumanId, Record<Side, Vec3>>;
  private punches: Punch[] = [];
  input: InputSource = IDLE_SOURCE;
  readonly stepMicros = new RollingStats(4096);
  private readonly tmp = { p: new Float64Array(3), v: new Float64Array(3), q: new Float64Array(4) };

  constructor(
    mj: Mujoco,
    readonly scene: SceneOptions,
    gains: ControlGains = DEFAULT_CONTROL_GAINS,
  ) {
    this.sim = new Sim(mj, generateSceneMjcf(scene));
    this.rigs = rigHumans(this.sim, scene, gains);
    this.roles = humanRoles(scene.upperBody);
    const handsOf = (h: HumanId) => ({ left: this.bodyPos(h, 'left_hand'), right: this.bodyPos(h, 'right_hand') });
    this.guardHands = { vh: handsOf('vh'), avatar: handsOf('avatar') };
  }

  get time(): number {
    return this.sim.time;
  }
  get timestep(): number {
    return this.sim.timestep;
  }
  get contacts(): readonly HumanContact[] {
    return this.sim.contacts;
  }

  bodyPos(human: HumanId, role: Role): Vec3 {
    return toVec3(this.sim.pos(this.sim.bodyId(human, role), this.tmp.p));
  }
  bodyVel(human: HumanId, role: Role): Vec3 {
    return toVec3(this.sim.vel(this.sim.bodyId(human, role), this.tmp.v));
  }
  vhCentreOfMass(): Vec3 {
    return toVec3(this.sim.centreOfMass('vh', this.tmp.p));
  }
  getState(): Float64Array {
    return this.sim.getState();
  }

  reset(): void {
    this.sim.reset();
    this.punches = [];
    this.mind?.reset();
  }

  /**
   * What each avatar hand does now: a running scripted punch, else the input source's target, else its
   * guard. The same plans, sent to Sim β, make it apply exactly Sim α's controls.
   */
  handPlans(t: number): Record<Side, HandPlan> {
    const plans = {} as Record<Side, HandPlan>;
    for (const side of SIDES) {
      const punch = this.punches.find((p) => p.hand === side && t <= punchEndS(p));
      const source = punch ? undefined : this.input.handTarget(side, t);
      plans[side] = punch ? { kind: 'punch', punch, home: this.guardHands.avatar[side] } : source ? { kind: 'hold', pos: source.pos, vel: source.vel } : { kind: 'hold', pos: this.guardHands.avatar[side] };
    }
    return plans;
  }

  /** One Sim α step; returns the cross-human contacts it found. */
  stepOnce(): readonly HumanContact[] {
    const t0 = performance.now();
    const t = this.sim.time;
    this.punches = this.punches.filter((p) => t <= punchEndS(p));
    this.sim.beginStep();
    const vhReaches = this.mind ? this.mind.update(this) : [];
    controlBoth(this.sim, this.rigs, { bodyTargets: reachTargets(vhReaches, t) }, { bodyTargets: handTargets(this.handPlans(t), t) });
    this.sim.endStep();
    this.stepMicros.push((performance.now() - t0) * 1000);
    return this.sim.contacts;
  }

  /** Advance n steps; the body pairs of the two humans that touched meanwhile. */
  step(n: number): TouchedPair[] {
    const log = new ContactLog();
    for (let i = 0; i < n; i++) log.record(this.sim.time, this.stepOnce());
    return log.touched();
  }

  /** Advance n steps; under the manual clock, waits for a prediction whose result is due before going on. */
  async stepAwaitingMind(n: number): Promise<TouchedPair[]> {
    const log = new ContactLog();
    for (let i = 0; i < n; i++) {
      const due = this.mind?.waitFor(this.sim.time);
      if (due) await due;
      log.record(this.sim.time, this.stepOnce());
    }
    return log.touched();
  }

  /** Throw a minimum-jerk punch with the avatar's hand at a world point (replacing one already running). */
  punch(req: PunchRequest): Punch {
    const from = this.bodyPos('avatar', hand(req.hand));
    const durationS = req.duration ?? durationForPeakSpeed(dist(from, req.target), req.peakSpeedMps ?? DEFAULT_PUNCH_PEAK_SPEED_MPS);
    if (!(durationS > 0) || !req.target.every(Number.isFinite)) throw new Error('a punch needs a finite target and a positive duration');
    const p: Punch = { hand: req.hand, from, target: [...req.target], home: this.guardHands.avatar[req.hand], startS: this.sim.time, durationS, returnS: PUNCH_RETURN_S };
    this.punches = [...this.punches.filter((q) => q.hand !== req.hand), p];
    return p;
  }

  state(): WorldState {
    const out: WorldState = { time: this.sim.time, vh: {}, avatar: {}, contacts: [] };
    const { p, v, q } = this.tmp;
    for (const human of HUMANS) {
      for (const role of this.roles) {
        const b = this.sim.bodyId(human, role);
        this.sim.pos(b, p);
        this.sim.vel(b, v);
        this.sim.quat(b, q);
        out[human][role] = { pos: toVec3(p), vel: toVec3(v), quat: [q[0], q[1], q[2], q[3]] };
      }
    }
    out.mind = this.mind?.snapshot();
    out.contacts = this.sim.contacts.map((c) => ({ vh: c.vhRole, avatar: c.avatarRole, pos: c.pos, normalForceN: c.normalForceN }));
    return out;
  }

  dispose(): void {
    this.sim.dispose();
  }
}

// Sim α: the real-time World. Its commands each step come from the VH's mind (the reaches) and the avatar's
// hand plans (a scripted punch, the input source, or guard); its contacts are logged (docs/design-notes.md §1).
import type { SceneOptions } from '../body/mjcf';
import { HUMANS, SIDES, hand, humanRoles, type HumanId, type Role, type Side } from '../body/roles';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from '../control/gains';
import { durationForPeakSpeed } from '../control/min-jerk';
import {
  PUNCH_RETURN_S,
  PUNCH_STOP_CONTACT_N,
  punchEndS,
  punchStopped,
  shapedPunch,
  type Punch,
  type PunchRetarget,
  type PunchShape,
} from '../input/punch';
import { IDLE_SOURCE, type InputSource } from '../input/source';
import { RollingStats } from '../math/rolling-stats';
import { dist, type Vec3 } from '../math/vec';
import { stepCommands } from '../mind/commands';
import { handPlanTarget, type HandPlan } from '../mind/hand-plan';
import type { Mind, MindSnapshot } from '../mind/mind';
import type { ThreatTarget } from '../mind/trigger';
import type { MindWorld } from '../mind/world-view';
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import type { Mujoco } from '../physics/load-mujoco';
import type { HumanContact } from '../physics/sim';
import { FALL_SHARE } from '../world/push-trial';
import { World } from '../world/world';
import { EMPTY_SCORE, punchOutcome, touchOf, userFistOf, type Score, type Touch } from './score';

export interface BodyState {
  pos: Vec3;
  vel: Vec3;
  quat: [number, number, number, number];
}

export interface SimAlphaSnapshot {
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
  /** Peak hand speed when no duration is given, m/s (the click-punch setting). */
  peakSpeedMps?: number;
  /** A curved path (src/input/punch.ts); straight by default. */
  shape?: PunchShape;
  /** How far a hook or uppercut bends, as a share of the distance. */
  bendShare?: number;
  /** A feint: the hand stops at this share of its path and goes back. */
  feintShare?: number;
  /** The punch switches to another target at a share of its path. */
  retarget?: PunchRetarget;
}

/** How long the VH lies fallen (waist below FALL_SHARE of its standing height) before both humans are reset, s. */
export const FALLEN_RESET_S = 1;

export class SimAlpha implements MindWorld {
  readonly world: World;
  /** The VH's mind; without one the VH only holds its guard. */
  mind: Mind | undefined;
  private readonly roles: Role[];
  /** Guard hand positions of each human, world, from the reset pose. */
  readonly guardHands: Record<HumanId, Record<Side, Vec3>>;
  /** The VH's head and chest in the guard stance, world, with the fist's touching distance (MindWorld.vhTargets). */
  readonly vhTargets: Record<'head' | 'chest', ThreatTarget>;
  private punches: Punch[] = [];
  input: InputSource = IDLE_SOURCE;
  readonly stepMicros = new RollingStats(4096);
  /** Every body pair that touched since the last reset, in any clock (rvh.touched()). */
  readonly touchedSinceReset = new ContactLog();
  /** The round's score (rvh.score()); a reset of the humans keeps it. */
  score: Score = { ...EMPTY_SCORE };
  /** Each touch that has just begun (the page flashes and plays it). */
  onTouch: (t: Touch) => void = () => {};
  /** After every step (the page records frames for its replay). */
  onStep: () => void = () => {};
  /** The VH lay fallen FALLEN_RESET_S and both humans were reset to guard, at Sim α time tS (the page says so). */
  onFallen: (tS: number) => void = () => {};
  /** The VH's waist height standing in guard, m, and since when it has been below FALL_SHARE of it, s. */
  private readonly standingWaistZ: number;
  private fallenSinceS: number | undefined;
  /** The VH bodies each running user punch's fist has touched. */
  private readonly punchTouches = new Map<Punch, Set<Role>>();
  /** The body pairs touching after the last step (a touch begins when its pair was not). */
  private touching = new Set<string>();

  constructor(
    mj: Mujoco,
    readonly scene: SceneOptions,
    gains: ControlGains = DEFAULT_CONTROL_GAINS,
  ) {
    this.world = new World(mj, scene, gains);
    this.roles = humanRoles(scene.upperBody);
    const handsOf = (h: HumanId) => ({ left: this.bodyPos(h, 'left_hand'), right: this.bodyPos(h, 'right_hand') });
    this.guardHands = { vh: handsOf('vh'), avatar: handsOf('avatar') };
    // Touching distance: the body's mean half-axis plus the fist's (the ellipsoids' size on average over directions).
    const halfAxis = (human: HumanId, role: Role) => {
      const sizes = this.sim
        .geoms()
        .flatMap((g) => (g.body?.human === human && g.body.role === role ? [...g.size] : []));
      return sizes.reduce((a, b) => a + b, 0) / sizes.length;
    };
    const fist = Math.max(halfAxis('avatar', 'left_hand'), halfAxis('avatar', 'right_hand'));
    const target = (role: 'head' | 'chest') => ({ pos: this.bodyPos('vh', role), reachM: halfAxis('vh', role) + fist });
    this.vhTargets = { head: target('head'), chest: target('chest') };
    this.standingWaistZ = this.bodyPos('vh', 'waist')[2];
  }

  get sim() {
    return this.world.sim;
  }
  get time(): number {
    return this.world.time;
  }
  get timestep(): number {
    return this.world.timestep;
  }
  get contacts(): readonly HumanContact[] {
    return this.world.contacts;
  }

  bodyPos(human: HumanId, role: Role): Vec3 {
    return this.world.bodyPos(human, role);
  }
  bodyVel(human: HumanId, role: Role): Vec3 {
    return this.world.bodyVel(human, role);
  }
  vhCentreOfMass(): Vec3 {
    return this.world.centreOfMass('vh');
  }
  getState(): Float64Array {
    return this.world.getState();
  }

  reset(): void {
    this.world.reset();
    this.punches = [];
    this.punchTouches.clear();
    this.touching.clear();
    this.touchedSinceReset.clear();
    this.fallenSinceS = undefined;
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
      const guard = this.guardHands.avatar[side];
      if (punch) plans[side] = { kind: 'punch', punch, home: guard };
      else plans[side] = source ? { kind: 'hold', pos: source.pos, vel: source.vel } : { kind: 'hold', pos: guard };
    }
    return plans;
  }

  /** One Sim α step: the mind decides the VH's reaches on this step's kinematics; returns the contacts found. */
  tick(): readonly HumanContact[] {
    const t0 = performance.now();
    const t = this.world.time;
    for (const p of this.punches) if (t > punchEndS(p)) this.endPunch(p);
    this.punches = this.punches.filter((p) => t <= punchEndS(p));
    const contacts = this.world.step((now) =>
      stepCommands(this.mind ? this.mind.update(this) : [], this.handPlans(now), now),
    );
    this.touchedSinceReset.record(t, contacts);
    this.scoreContacts(contacts);
    this.watchFall();
    this.stepMicros.push((performance.now() - t0) * 1000);
    this.onStep();
    return contacts;
  }

  /**
   * A VH on its own feet can fall (a balance its motors cannot keep): lying FALLEN_RESET_S, both humans are reset to
   * guard, as a person would get up, and the page says so.
   */
  private watchFall(): void {
    const t = this.world.time;
    if (this.bodyPos('vh', 'waist')[2] >= FALL_SHARE * this.standingWaistZ) {
      this.fallenSinceS = undefined;
      return;
    }
    this.fallenSinceS ??= t;
    if (t - this.fallenSinceS < FALLEN_RESET_S) return;
    this.reset();
    this.onFallen(t);
  }

  /** Touches that begin this step, the VH bodies each running punch's fist met, and the fists stopped (punchStopped). */
  private scoreContacts(contacts: readonly HumanContact[]): void {
    const now = new Set<string>();
    const stopped = new Set<Punch>();
    for (const c of contacts) {
      const key = `${c.vhRole}|${c.avatarRole}`;
      now.add(key);
      const side = userFistOf(c);
      const punch = side && this.punches.find((p) => p.hand === side);
      if (punch) {
        this.punchTouches.get(punch)?.add(c.vhRole);
        if (c.normalForceN >= PUNCH_STOP_CONTACT_N) stopped.add(punch);
      }
      const touch = this.touching.has(key) ? undefined : touchOf(c);
      if (!touch) continue;
      if (touch.kind === 'on you') this.score.landedOnYou++;
      this.onTouch(touch);
    }
    this.touching = now;
    for (const p of stopped) this.stop(p);
  }

  /** A punch whose fist the VH stopped goes home from where the fist is (input/punch.ts: punchStopped). */
  private stop(p: Punch): void {
    const stopped = punchStopped(p, this.world.time, this.bodyPos('avatar', hand(p.hand)));
    if (stopped === p) return;
    this.punches = this.punches.map((q) => (q === p ? stopped : q));
    this.punchTouches.set(stopped, this.punchTouches.get(p) ?? new Set());
    this.punchTouches.delete(p);
  }

  /** A punch that ends (or is replaced) counts as landed, blocked or dodged. */
  private endPunch(p: Punch): void {
    const touched = this.punchTouches.get(p);
    if (!touched) return;
    this.punchTouches.delete(p);
    const outcome = punchOutcome(touched);
    this.score[outcome]++;
  }

  resetScore(): void {
    this.score = { ...EMPTY_SCORE };
  }

  /** The user's hand: the target the avatar's hand follows (MindWorld.userHand). */
  userHand(side: Side): { pos: Vec3; vel: Vec3 } {
    return handPlanTarget(this.handPlans(this.world.time)[side], this.world.time);
  }

  /** Advance n steps; the body pairs of the two humans that touched meanwhile. */
  run(n: number): TouchedPair[] {
    const log = new ContactLog();
    for (let i = 0; i < n; i++) log.record(this.world.time, this.tick());
    return log.touched();
  }

  /**
   * Advance n steps; under the manual clock, waits for a prediction whose result is due before going on. The
   * touched pairs are added to `log` (a caller's, over several calls) and returned.
   */
  async runAwaitingMind(n: number, log = new ContactLog()): Promise<TouchedPair[]> {
    for (let i = 0; i < n; i++) {
      const due = this.mind?.waitFor(this.world.time);
      if (due) await due;
      log.record(this.world.time, this.tick());
    }
    return log.touched();
  }

  /**
   * Throw a punch with the avatar's hand at a world point (replacing one already running): a straight
   * minimum-jerk punch, or a shaped one (hook, uppercut, feint, retarget; src/input/punch.ts). It starts where the
   * user's hand is (the target the avatar's hand follows), so the hand the mind watches moves on without a jump
   * when the avatar's hand still lags a mouse move.
   */
  punch(req: PunchRequest): Punch {
    const from = this.userHand(req.hand).pos;
    if (req.duration === undefined && req.peakSpeedMps === undefined) {
      throw new Error('a punch needs a duration or a peak speed');
    }
    if (!req.target.every(Number.isFinite)) throw new Error('a punch needs a finite target');
    const home = this.guardHands.avatar[req.hand];
    const startS = this.world.time;
    const shaped = req.shape !== undefined || req.feintShare !== undefined || req.retarget !== undefined;
    let p: Punch;
    if (shaped) {
      const spec = { ...req, from, target: [...req.target] as Vec3, home, startS, peakSpeedMps: req.peakSpeedMps ?? 1 };
      p = shapedPunch(spec);
      if (req.duration !== undefined) p = { ...p, durationS: req.duration };
    } else {
      const durationS = req.duration ?? durationForPeakSpeed(dist(from, req.target), req.peakSpeedMps ?? NaN);
      p = { hand: req.hand, from, target: [...req.target], home, startS, durationS, returnS: PUNCH_RETURN_S };
    }
    if (!(p.durationS > 0)) throw new Error('a punch needs a positive duration');
    this.throwPunch(p);
    return p;
  }

  /** Run a punch already built (e.g. from the bench's punch library), replacing one of the same hand. */
  throwPunch(p: Punch): void {
    for (const q of this.punches) if (q.hand === p.hand) this.endPunch(q);
    this.punches = [...this.punches.filter((q) => q.hand !== p.hand), p];
    this.punchTouches.set(p, new Set());
  }

  /** Every body's pose and velocity, the contacts of the last step and the mind's state (rvh.state()). */
  snapshot(): SimAlphaSnapshot {
    const out: SimAlphaSnapshot = { time: this.world.time, vh: {}, avatar: {}, contacts: [] };
    const w = this.world;
    for (const human of HUMANS) {
      for (const role of this.roles) {
        out[human][role] = { pos: w.bodyPos(human, role), vel: w.bodyVel(human, role), quat: w.bodyQuat(human, role) };
      }
    }
    out.mind = this.mind?.snapshot();
    out.contacts = w.contacts.map((c) => ({
      vh: c.vhRole,
      avatar: c.avatarRole,
      pos: c.pos,
      normalForceN: c.normalForceN,
    }));
    return out;
  }

  dispose(): void {
    this.world.dispose();
  }
}

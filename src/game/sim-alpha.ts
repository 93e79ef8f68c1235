// Sim α: the real-time World. Its commands each step come from the VH's mind (the reaches) and the avatar's
// hand plans (a scripted punch, the input source, or guard); its contacts are logged (docs/design-notes.md §1).
import type { SceneOptions } from '../body/mjcf';
import { HUMANS, SIDES, hand, humanRoles, type HumanId, type Role, type Side } from '../body/roles';
import { DEFAULT_CONTROL_GAINS, type ControlGains } from '../control/gains';
import { punchEndS, punchStopped, requestedPunch, type Punch, type PunchRequest } from '../input/punch';
import { IDLE_SOURCE, type InputSource } from '../input/source';
import { RollingStats } from '../math/rolling-stats';
import type { Vec3 } from '../math/vec';
import { stepCommands } from '../mind/commands';
import { avatarHandTarget, type AvatarHandPlan } from '../input/hand-plan';
import type { Mind, MindSnapshot } from '../mind/mind';
import type { ThreatTarget } from '../mind/trigger';
import type { MindWorld } from '../mind/world-view';
import { ContactLog, type TouchedPair } from '../physics/contact-log';
import type { Mujoco } from '../physics/load-mujoco';
import type { HumanContact } from '../physics/sim';
import { World } from '../world/world';
import { FallWatch } from './fall-watch';
import { Referee } from './referee';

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

export class SimAlpha implements MindWorld {
  readonly world: World;
  /** The VH's mind; without one the VH only holds its guard. */
  mind: Mind | undefined;
  private readonly roles: Role[];
  /** Guard hand positions of each human, world, from the reset pose. */
  readonly guardHands: Record<HumanId, Record<Side, Vec3>>;
  /** The VH's head and chest in the guard stance at its start, world, with the fist's touching distance. */
  private readonly guardTargets: Record<'head' | 'chest', ThreatTarget>;
  /** The middle of the VH's feet at its start, world, m (none for an upper body). */
  private readonly homeFeet: Vec3 | undefined;
  private punches: Punch[] = [];
  input: InputSource = IDLE_SOURCE;
  readonly stepMicros = new RollingStats(4096);
  /** Every body pair that touched since the last reset, in any clock (rvh.touched()). */
  readonly touchedSinceReset = new ContactLog();
  /** The round's score and its touches (the page's rules: game/referee.ts); a reset of the humans keeps the score. */
  referee = new Referee();
  /** After every step (the page records frames for its replay). */
  onStep: () => void = () => {};
  /** The VH lay fallen FALLEN_RESET_S and both humans were reset to guard, at Sim α time tS (the page says so). */
  onFallen: (tS: number) => void = () => {};
  private readonly fallWatch: FallWatch;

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
    this.guardTargets = { head: target('head'), chest: target('chest') };
    this.homeFeet = scene.upperBody ? undefined : this.feetMiddle();
    this.fallWatch = new FallWatch(this.bodyPos('vh', 'waist')[2]);
  }

  /**
   * The VH's head and chest in the guard stance over its feet where they now stand, with the fist's touching distance
   * (MindWorld.vhTargets). A dodge does not move them; a step does: a VH that stepped 0.4 m forwards and stood there
   * was not threatened by punches at its own head.
   */
  get vhTargets(): Record<'head' | 'chest', ThreatTarget> {
    const home = this.homeFeet;
    if (!home) return this.guardTargets;
    const f = this.feetMiddle();
    const moved = (t: ThreatTarget): ThreatTarget => ({
      ...t,
      pos: [t.pos[0] + f[0] - home[0], t.pos[1] + f[1] - home[1], t.pos[2]],
    });
    return { head: moved(this.guardTargets.head), chest: moved(this.guardTargets.chest) };
  }

  private feetMiddle(): Vec3 {
    const l = this.bodyPos('vh', 'left_foot');
    const r = this.bodyPos('vh', 'right_foot');
    return [(l[0] + r[0]) / 2, (l[1] + r[1]) / 2, 0];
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
    this.referee.humansReset();
    this.touchedSinceReset.clear();
    this.fallWatch.reset();
    this.mind?.reset();
  }

  /**
   * What each avatar hand does now: a running scripted punch, else the input source's target, else its
   * guard. The same plans, sent to Sim β, make it apply exactly Sim α's controls.
   */
  handPlans(t: number): Record<Side, AvatarHandPlan> {
    const plans = {} as Record<Side, AvatarHandPlan>;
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
    this.input.update?.(t);
    for (const p of this.punches) if (t > punchEndS(p)) this.referee.ended(p);
    this.punches = this.punches.filter((p) => t <= punchEndS(p));
    const contacts = this.world.step((now) =>
      stepCommands(this.mind ? this.mind.update(this) : [], this.handPlans(now), now),
    );
    this.touchedSinceReset.record(t, contacts);
    const mindState = this.mind?.state;
    this.referee.vhAttacking((arm) => mindState?.[arm] === 'attack');
    for (const p of this.referee.contacts(contacts, this.punches)) this.stop(p);
    const afterS = this.world.time;
    if (this.fallWatch.update(afterS, this.bodyPos('vh', 'waist')[2])) {
      // The time it was stood up at, read before the reset sets the world's clock back to 0.
      this.reset();
      this.onFallen(afterS);
    }
    this.stepMicros.push((performance.now() - t0) * 1000);
    this.onStep();
    return contacts;
  }

  /** A punch whose fist the VH stopped goes home from where the fist is (input/punch.ts: punchStopped). */
  private stop(p: Punch): void {
    const stopped = punchStopped(p, this.world.time, this.bodyPos('avatar', hand(p.hand)));
    if (stopped === p) return;
    this.punches = this.punches.map((q) => (q === p ? stopped : q));
    this.referee.replaced(p, stopped);
  }

  get score() {
    return this.referee.score;
  }

  resetScore(): void {
    this.referee.resetScore();
  }

  /** The user's hand: the target the avatar's hand follows (MindWorld.userHand). */
  userHand(side: Side): { pos: Vec3; vel: Vec3 } {
    return avatarHandTarget(this.handPlans(this.world.time)[side], this.world.time);
  }

  /** Advance n steps; the body pairs of the two humans that touched meanwhile. */
  run(n: number): TouchedPair[] {
    const log = new ContactLog();
    for (let i = 0; i < n; i++) log.record(this.world.time, this.tick());
    return log.touched();
  }

  /**
   * Throw a punch with the avatar's hand at a world point (replacing one already running): a straight
   * minimum-jerk punch, or a shaped one (hook, uppercut, feint, retarget; src/input/punch.ts). It starts where the
   * user's hand is (the target the avatar's hand follows), so the hand the mind watches moves on without a jump
   * when the avatar's hand still lags a mouse move.
   */
  punch(req: PunchRequest): Punch {
    const p = requestedPunch(req, this.userHand(req.hand).pos, this.guardHands.avatar[req.hand], this.world.time);
    this.throwPunch(p);
    return p;
  }

  /** Run a punch already built (e.g. from the bench's punch library), replacing one of the same hand. */
  throwPunch(p: Punch): void {
    for (const q of this.punches) if (q.hand === p.hand) this.referee.ended(q);
    this.punches = [...this.punches.filter((q) => q.hand !== p.hand), p];
    this.referee.started(p);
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

// Reactions (paper 3.5–3.6, Fig. 2's right half): the three state machines driven by the decision contact, and
// the target motions they start: a dodge of head and chest, a guard of forearm and hand (Table 1, Figs. 10–11),
// each a minimum-jerk reach. A part returns to wait when its reach ends, or a contact stops it.
import { SIDES, type Role, type Side } from '../body/roles';
import type { Reach } from '../control/reach';
import { add, dist, dot, norm, scale, sub, type Vec3 } from '../math/vec';
import type { PredictedContact } from './decision';
import type { LogEvent, Part, ReactionKind } from './events';
import type { MindParams } from './params';
import { reacting, transition, WAITING, type ActionEvent, type ActionState } from './state-machine';
import { chooseMoves, isStraightPunch, parryTarget, stepBackShift } from './repertoire';
import { dodgeDuration, dodgeTarget, guardDuration, guardTarget } from './targets';
import type { MindWorld } from './world-view';

const PARTS = ['body', 'left', 'right'] as const;

/** A new ① whose contact moved this far from the one being answered is a new target (a retargeted punch), m. */
export const REVISE_DISTANCE_M = 0.1;

/**
 * Which dodge a body move is: for the head, a slip when it moves more sideways than back (along the punch),
 * else a lean back; the chest leans.
 */
export function dodgeKind(primary: Role, move: Vec3, punchDir: Vec3): ReactionKind {
  if (primary !== 'head') return 'lean';
  const len = norm(punchDir);
  const back = len > 0 ? dot(move, punchDir) / len : 0;
  const side = norm(sub(move, scale(punchDir, len > 0 ? back / len : 0)));
  return side > back ? 'slip' : 'lean back';
}

const stateOf = (s: ActionState, part: Part) => (part === 'body' ? s.body : s[part]);

/** The arm a VH hand or forearm belongs to. */
const armOf = (role: Role): Side | undefined =>
  role.endsWith('_hand') || role.endsWith('_forearm') ? (role.startsWith('left') ? 'left' : 'right') : undefined;

export class Reactions {
  state: ActionState = WAITING;
  private reaches: Record<Part, Reach[]> = { body: [], left: [], right: [] };
  private partEnd: Record<Part, number> = { body: Infinity, left: Infinity, right: Infinity };
  /** The ① being answered: the VH body and the contact point. */
  private answering: { vhRole: Role; pos: Vec3 } | undefined;
  /** Arms guarding where they are, for a ③ (braceInPlace), not yet for a ①. */
  private bracedInPlace: Record<Side, boolean> = { left: false, right: false };

  constructor(
    private readonly params: MindParams,
    private readonly log: LogEvent,
  ) {}

  reset(): void {
    this.answering = undefined;
    this.bracedInPlace = { left: false, right: false };
    this.state = WAITING;
    this.reaches = { body: [], left: [], right: [] };
    this.partEnd = { body: Infinity, left: Infinity, right: Infinity };
  }

  /** All reaches the VH is following. */
  all(): Reach[] {
    return [...this.reaches.body, ...this.reaches.left, ...this.reaches.right];
  }

  /** Step the state machines; a part that returns to wait drops its reaches. Returns the state before. */
  fire(e: ActionEvent): ActionState {
    const from = this.state;
    this.state = transition(this.state, e);
    for (const part of PARTS) {
      if (stateOf(this.state, part) === 'wait' && stateOf(from, part) !== 'wait') {
        this.reaches[part] = [];
        this.partEnd[part] = Infinity;
      }
    }
    return from;
  }

  /** A part's reaches (an attack's strike) and the time the part returns to wait. */
  start(part: Part, reaches: Reach[], endS: number): void {
    this.reaches[part] = reaches;
    this.partEnd[part] = endS;
  }

  /**
   * Parts whose reach ended, or that a contact stopped, return to wait. While `threatened` (the hand being
   * answered still threatens) a dodge or guard holds on past its end: it ends with the threat (threatOver).
   */
  finishReaches(w: MindWorld, threatened: boolean): void {
    const t = w.time;
    for (const part of PARTS) {
      const armState = part === 'body' ? undefined : this.state[part];
      if (stateOf(this.state, part) === 'wait') continue;
      const holds = threatened && (part === 'body' || armState === 'guard');
      const roles = this.reaches[part].map((r) => r.role);
      // A guard is meant to be hit; attacks stop on a light touch, dodges give up under a heavy one.
      const limit =
        armState === 'guard'
          ? Infinity
          : armState === 'attack'
            ? this.params.attackStopContactN
            : this.params.reachAbandonContactN;
      const hit = w.contacts.some((c) => roles.includes(c.vhRole) && c.normalForceN > limit);
      if (hit || (t >= this.partEnd[part] && !holds)) {
        this.fire({ kind: 'done', part });
        this.log({ t, kind: 'done', part, reason: hit ? 'contact' : 'finished', to: { ...this.state } });
      }
    }
  }

  /** The threat being answered is over (a feint stopped short): the dodge and guards end. */
  threatOver(w: MindWorld): void {
    this.answering = undefined;
    if (!reacting(this.state)) return;
    this.fire({ kind: 'over' });
    this.log({ t: w.time, kind: 'revised', why: 'threat over', to: { ...this.state } });
  }

  /** A prediction's decision contact: the state machines step, and a ① starts (or hurries) the dodge and guard. */
  /**
   * A due decision. A late one (balance first) is answered by the arms alone: its body move would start with the
   * fist already near, too fast for the torque VH's balance (a lean back started 150 ms late threw it).
   */
  decide(w: MindWorld, d: PredictedContact, id: number, late = false): void {
    const prior = this.answering;
    const retarget =
      d.pattern === 1 && prior && (prior.vhRole !== d.vhRole || dist(prior.pos, d.pos) > REVISE_DISTANCE_M);
    const blockArm = this.params.braceOnBlock ? armOf(d.vhRole) : undefined;
    // An arm already guarding stays the guard for the same punch: swapped for the other one late, the block came
    // too late (the fist landed 22 ms after the swap).
    const guarding = SIDES.filter((a) => this.state[a] === 'guard');
    const from = this.fire({
      kind: 'decision',
      pattern: d.pattern,
      preferredGuard: !retarget && guarding.length === 1 ? guarding[0] : this.betterGuardArm(w, d),
      blockArm,
    });
    if (d.pattern === 3 && blockArm && from[blockArm] === 'wait' && this.state[blockArm] === 'guard') {
      this.braceInPlace(w, d, blockArm, id);
    }
    if (d.pattern === 1) {
      this.answering = { vhRole: d.vhRole, pos: d.pos };
      // A new target is answered afresh, from where the body now is; the same one only hurries.
      this.react(w, d, retarget ? WAITING : from, id, retarget === true, late);
      if (retarget) this.log({ t: w.time, kind: 'revised', why: 'new target', to: { ...this.state } });
    }
    this.log({
      t: w.time,
      kind: 'decision',
      id,
      pattern: d.pattern,
      importance: d.importance,
      vh: d.vhRole,
      avatar: d.userRole,
      predictedTimeS: d.predictedTimeS,
      from,
      to: { ...this.state },
    });
  }

  /** A ③ on a waiting arm: it braces where it is until the predicted contact has passed. */
  private braceInPlace(w: MindWorld, d: PredictedContact, arm: Side, id: number): void {
    const t0 = w.time;
    const tf = Math.max(t0 + this.params.guardMinDurationS, d.predictedTimeS);
    const hold = (role: Role): Reach => {
      const at = w.bodyPos('vh', role);
      return { role, from: at, to: at, t0, tf, brace: true };
    };
    this.log({ t: t0, kind: 'reaction', id, reaction: 'block', region: d.vhRole, arm });
    this.start(arm, [hold(`${arm}_forearm`), hold(`${arm}_hand`)], tf + this.params.reachHoldS);
    this.bracedInPlace[arm] = true;
  }

  private guardPoint(w: MindWorld, d: PredictedContact, arm: Side): Vec3 {
    return guardTarget(w.bodyPos('avatar', d.userRole), d.pos, w.bodyPos('vh', `${arm}_forearm`), this.params.guardS);
  }

  private betterGuardArm(w: MindWorld, d: PredictedContact): Side {
    const cost = (arm: Side) => dist(this.guardPoint(w, d, arm), w.bodyPos('vh', `${arm}_forearm`));
    return cost('left') <= cost('right') ? 'left' : 'right';
  }

  /**
   * Reaches for the new dodge and guard (Table 1, Figs. 10–11, and the repertoire's step back and parry). A part
   * that was already dodging or guarding keeps its target (a fresh dodge from where the body now is would add up)
   * and only hurries if the new prediction puts the contact earlier.
   */
  private react(
    w: MindWorld,
    d: PredictedContact,
    from: ActionState,
    id: number,
    retargeted: boolean,
    armsOnly: boolean,
  ): void {
    const t0 = w.time;
    const t1 = d.predictedTimeS;
    const p = this.params;
    const a = w.bodyPos('avatar', d.userRole);
    const straight = isStraightPunch(a, w.bodyVel('avatar', d.userRole), d.pos);
    const moves = chooseMoves(d.vhRole, t1 - t0, straight, retargeted, p);
    const hurry = (part: Part, tf: number) => {
      if (tf >= this.reaches[part][0].tf) return;
      this.reaches[part] = this.reaches[part].map((r) => ({ ...r, from: w.bodyPos('vh', r.role), t0, tf }));
      this.partEnd[part] = tf + p.reachHoldS;
    };
    const dodgeTf = t0 + dodgeDuration(t0, t1, p.dodgeTimeShare, p.dodgeMinDurationS);
    // Late, a body move already under way goes on as it was (not hurried), and none starts.
    if (this.state.body === 'dodge' && from.body === 'dodge' && this.reaches.body.length) {
      if (!armsOnly) hurry('body', dodgeTf);
    } else if (this.state.body === 'dodge' && armsOnly) this.fire({ kind: 'done', part: 'body' });
    else if (this.state.body === 'dodge') {
      const [reaction, reaches] = moves.body === 'step back' ? this.stepBack(w, a, d.pos) : this.dodge(w, a, d);
      this.log({ t: t0, kind: 'reaction', id, reaction, region: d.vhRole });
      this.start(
        'body',
        reaches.map((r) => ({ ...r, t0, tf: dodgeTf })),
        dodgeTf + p.reachHoldS,
      );
    }
    const guardTf = t0 + guardDuration(t0, t1, p.guardU, p.guardMinDurationS);
    for (const arm of SIDES) {
      if (this.state[arm] !== 'guard') continue;
      // A guard already answering a ① re-aims at the newer prediction's line (and hurries if that is sooner); one
      // braced in place for a ③ moves to meet the ①.
      const again = from[arm] === 'guard' && this.reaches[arm].length > 0 && !this.bracedInPlace[arm];
      this.bracedInPlace[arm] = false;
      const fa = w.bodyPos('vh', `${arm}_forearm`);
      const hd = w.bodyPos('vh', `${arm}_hand`);
      // A block puts the forearm across the punch line; a parry puts the hand on it and sweeps across.
      const handTo = moves.arm === 'parry' ? parryTarget(a, d.pos, hd, p.guardS, p.parrySweepM) : undefined;
      const forearmTo = handTo ? add(handTo, sub(fa, hd)) : this.guardPoint(w, d, arm);
      const to = { forearm: forearmTo, hand: handTo ?? add(forearmTo, sub(hd, fa)) };
      if (again) {
        hurry(arm, guardTf);
        this.reaches[arm] = this.reaches[arm].map((r) => ({
          ...r,
          to: r.role === `${arm}_forearm` ? to.forearm : to.hand,
        }));
        continue;
      }
      this.log({ t: t0, kind: 'reaction', id, reaction: moves.arm, region: d.vhRole, arm });
      this.start(
        arm,
        [
          { role: `${arm}_forearm`, from: fa, to: to.forearm, t0, tf: guardTf, brace: true },
          { role: `${arm}_hand`, from: hd, to: to.hand, t0, tf: guardTf, brace: true },
        ],
        guardTf + p.reachHoldS,
      );
    }
  }

  /** Table 1's dodge of the body the punch aims at (head or chest), the other following part of the way. */
  private dodge(w: MindWorld, a: Vec3, d: PredictedContact): [ReactionKind, BodyReach[]] {
    const p = this.params;
    const primary: Role = d.vhRole === 'chest' ? 'chest' : 'head';
    const follower: Role = primary === 'head' ? 'chest' : 'head';
    const b = w.bodyPos('vh', primary);
    const { r } = dodgeTarget(a, b, d.pos, p.dodgeS, p.dodgeU, p.dodgeMinDistanceM, a, p.dodgeBackShare);
    const fb = w.bodyPos('vh', follower);
    return [
      dodgeKind(primary, sub(r, b), sub(d.pos, a)),
      [
        { role: primary, from: b, to: r },
        { role: follower, from: fb, to: add(fb, scale(sub(r, b), p.dodgeFollowShare)) },
      ],
    ];
  }

  /** The whole body moves back along the punch: the waist (the pelvis hold's target), chest and head alike. */
  private stepBack(w: MindWorld, a: Vec3, c: Vec3): [ReactionKind, BodyReach[]] {
    const shift = stepBackShift(a, c, this.params.stepBackM);
    const move = (role: Role): BodyReach => {
      const at = w.bodyPos('vh', role);
      return { role, from: at, to: add(at, shift) };
    };
    return ['step back', [move('waist'), move('chest'), move('head')]];
  }
}

/** A body move of a dodge or step back, before its times are set. */
type BodyReach = Omit<Reach, 't0' | 'tf'>;

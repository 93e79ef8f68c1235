// The mind's event log (rvh.events()): predictions, their results, decisions, attacks, finished reaches, errors.
import type { Role, Side } from '../body/roles';
import type { Pattern } from './classify';
import type { ActionState } from './state-machine';

/**
 * The reaction repertoire: dodges of the head (slip sideways, lean back), of the chest (lean), a step back of the
 * whole body, and the arm's block or parry.
 */
export type ReactionKind = 'slip' | 'lean back' | 'lean' | 'step back' | 'block' | 'parry';

/** A part of the VH the state machines drive. */
export type Part = 'body' | Side;

export type MindEvent =
  | { t: number; kind: 'prediction'; id: number; hand: Side; speedMps: number; timeToContactS: number }
  | {
      t: number;
      kind: 'result';
      id: number;
      lookAheadS: number;
      stoppedBy: string;
      contacts: number;
      /** The busiest worker's compute time, and the wall time from request to arrival (modelled under the manual
       * clock), ms; late: after the deadline. */
      wallMs: number;
      tookMs: number;
      late: boolean;
    }
  | {
      t: number;
      kind: 'decision';
      id: number;
      pattern: Pattern;
      importance: string;
      vh: Role;
      avatar: Role;
      predictedTimeS: number;
      from: ActionState;
      to: ActionState;
    }
  | { t: number; kind: 'attack'; arm: Side; region: 'head' | 'chest'; strikeS: number }
  /** A target motion started for a ① (Table 1, and ours): what it is, the VH body the punch aims at, the arm. */
  | { t: number; kind: 'reaction'; id: number; reaction: ReactionKind; region: Role; arm?: Side }
  /** The reaction was changed: the threat ended (a feint), or the punch changed its target. */
  | { t: number; kind: 'revised'; why: 'threat over' | 'new target'; to: ActionState }
  | { t: number; kind: 'done'; part: Part; reason: 'finished' | 'contact'; to: ActionState }
  | { t: number; kind: 'error'; message: string };

export type LogEvent = (e: MindEvent) => void;

/** The log keeps the newest events only, so a long session does not grow without bound. */
export const MAX_LOGGED_EVENTS = 5000;

/** An append-only list that forgets its oldest entries beyond a capacity. */
export class BoundedLog<T> {
  private entries: T[] = [];
  constructor(private readonly capacity: number) {}
  push(e: T): void {
    this.entries.push(e);
    if (this.entries.length > 2 * this.capacity) this.entries = this.entries.slice(-this.capacity);
  }
  items(): T[] {
    return this.entries.slice(-this.capacity);
  }
  clear(): void {
    this.entries = [];
  }
}

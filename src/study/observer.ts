// The automated observer: tells the attacked region from the VH's motion alone, as the paper's observers did
// (4.3), so every change to the VH's behaviour can be scored for legibility without people.
import type { Role } from '../body/roles';
import { sub } from '../math/vec';
import type { Clip } from './clip';
import { CONDITIONS, type Condition } from './design';
import { accuracy, confusionMatrix, type ConfusionMatrix, type Scored } from './results';
import { ATTACKS, sameAttack, type Attack, type Region } from './regions';

/**
 * The whole clip; the anticipation window, from the punch start to when the fist is due; and the part of it
 * before the first touch of the two humans, which a hit cannot give away (a landed fist shows where it landed).
 */
export type ObserverWindow = 'whole' | 'anticipation' | 'before contact';
export const OBSERVER_WINDOWS: readonly ObserverWindow[] = ['whole', 'anticipation', 'before contact'];

/** Where in the window the displacements are sampled, as shares of it. */
export const FEATURE_FRACTIONS: readonly number[] = [0.25, 0.5, 0.75, 1];
/** The bodies whose motion is read: the ones a reaction moves (dodges move the head and chest, blocks the arms). */
export const FEATURE_ROLES: readonly Role[] = ['head', 'chest', 'left_hand', 'right_hand'];
/** Read too when every clip has them. */
export const OPTIONAL_FEATURE_ROLES: readonly Role[] = ['left_forearm', 'right_forearm'];

/** A feature whose spread over the training clips is below this carries nothing (and cannot be standardised). */
const MIN_SPREAD = 1e-12;

export function windowOf(clip: Clip, window: ObserverWindow): [number, number] {
  const first = clip.frames[0].t;
  const last = clip.frames[clip.frames.length - 1].t;
  const due =
    window === 'before contact' ? Math.min(clip.contactDueS, clip.firstContactS ?? Infinity) : clip.contactDueS;
  const [start, end] = window === 'whole' ? [first, last] : [Math.max(first, clip.punchStartS), Math.min(last, due)];
  if (!(end > start)) throw new Error(`clip ${clip.id}: its ${window} window is empty (${start} to ${end} s)`);
  return [start, end];
}

/** The roles to read in these clips: FEATURE_ROLES, and the optional ones every frame of every clip has. */
export function featureRoles(clips: readonly Clip[]): Role[] {
  const inAll = (role: Role) => clips.every((c) => c.frames.every((f) => role in f.bodies));
  const missing = FEATURE_ROLES.filter((r) => !inAll(r));
  if (missing.length) throw new Error(`the automated observer needs ${missing.join(', ')} in every frame`);
  return [...FEATURE_ROLES, ...OPTIONAL_FEATURE_ROLES.filter(inAll)];
}

/** A body's position at time t, linear between frames. */
function positionAt(clip: Clip, role: Role, t: number): [number, number, number] {
  const f = clip.frames;
  let i = 0;
  while (i < f.length - 2 && f[i + 1].t < t) i++;
  const a = f[i].bodies[role]!.pos;
  if (f.length === 1) return [...a];
  const b = f[i + 1].bodies[role]!.pos;
  const s = Math.min(1, Math.max(0, (t - f[i].t) / (f[i + 1].t - f[i].t)));
  return [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])];
}

/**
 * Each role's visible displacement from where it was at the window's start, at each of FEATURE_FRACTIONS of the
 * window, concatenated (role by role, x y z): 3 × roles × fractions numbers.
 */
export function clipFeatures(
  clip: Clip,
  window: ObserverWindow,
  roles: readonly Role[] = featureRoles([clip]),
): number[] {
  const [start, end] = windowOf(clip, window);
  return roles.flatMap((role) => {
    const p0 = positionAt(clip, role, start);
    return FEATURE_FRACTIONS.flatMap((f) => sub(positionAt(clip, role, start + f * (end - start)), p0).map(visible));
  });
}

/**
 * Motion an observer can see: a displacement shrunk by VISIBLE_MOTION_M towards 0 (and 0 below it). Without it, the
 * machine read the VH's sub-millimetre settling, whose length differs by attack, and named the region with no
 * reaction to see.
 */
export const VISIBLE_MOTION_M = 0.005;
const visible = (x: number): number => Math.sign(x) * Math.max(0, Math.abs(x) - VISIBLE_MOTION_M);

export interface ObserverScore {
  condition: Condition;
  window: ObserverWindow;
  clips: number;
  matrix: ConfusionMatrix;
  accuracy: number;
  /** Each clip's guessed region, in the clips' order. */
  guesses: (Scored & { id: string })[];
}

/**
 * Leave-one-out over the clips of each condition: each clip is classified by the others of its condition, its
 * features standardised by their mean and spread over those others, as the region of the nearest attack centroid.
 * Centroids are per attack rather than per region because the VH may answer one region differently for each arm
 * (a hook from the other side), which would put a region's clips in two clusters. One score per condition present.
 */
export function leaveOneOut(clips: readonly Clip[], window: ObserverWindow): ObserverScore[] {
  const roles = featureRoles(clips);
  return CONDITIONS.flatMap((condition) => {
    const group = clips.filter((c) => c.condition === condition);
    if (!group.length) return [];
    if (group.length < 2) throw new Error(`leave-one-out needs at least 2 clips of condition ${condition}`);
    const features = group.map((c) => clipFeatures(c, window, roles));
    const guesses = group.map((clip, i) => ({
      id: clip.id,
      attack: clip.attack,
      answer: nearestCentroid(
        features[i],
        features.filter((_, j) => j !== i),
        group.filter((_, j) => j !== i).map((c) => c.attack),
      ),
    }));
    return [
      {
        condition,
        window,
        clips: group.length,
        matrix: confusionMatrix(guesses),
        accuracy: accuracy(guesses),
        guesses,
      },
    ];
  });
}

function nearestCentroid(x: readonly number[], train: readonly number[][], attacks: readonly Attack[]): Region {
  const n = train.length;
  const mean = x.map((_, k) => train.reduce((s, f) => s + f[k], 0) / n);
  const spread = x.map((_, k) => Math.sqrt(train.reduce((s, f) => s + (f[k] - mean[k]) ** 2, 0) / n));
  const z = (f: readonly number[]) => f.map((v, k) => (spread[k] > MIN_SPREAD ? (v - mean[k]) / spread[k] : 0));
  const zx = z(x);
  let best: Region = ATTACKS[0].region;
  let bestD = Infinity;
  // A tie goes to the first attack in ATTACKS' order.
  for (const attack of ATTACKS) {
    const members = train.filter((_, j) => sameAttack(attacks[j], attack)).map(z);
    if (!members.length) continue;
    const d = zx.reduce((s, v, k) => s + (v - members.reduce((m, f) => m + f[k], 0) / members.length) ** 2, 0);
    if (d < bestD) [best, bestD] = [attack.region, d];
  }
  return best;
}

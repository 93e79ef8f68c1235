// rvh.punch's input check: every field of a scripted punch, with a message that names the field and what it got
// (a NaN target diverged the simulation; a string duration was joined into the arrival time).
import { fill } from '../i18n/catalog';
import { APP_TEXT, refusal } from './app-text';

/** A punch target must lie within this box around the scene's origin (the two humans stand within 1 m), m. */
const SCENE_HALF_WIDTH_M = 2;
const SCENE_TOP_M = 2.5;
/** Longest punch, s; fastest, m/s. */
const MAX_PUNCH_DURATION_S = 5;
const MAX_PUNCH_SPEED_MPS = 20;

const show = (x: unknown): string => (typeof x === 'string' ? `"${x}"` : (JSON.stringify(x) ?? String(x)));

function finiteIn(name: string, x: unknown, lo: number, hi: number, loOpen = false): void {
  if (typeof x !== 'number' || !Number.isFinite(x) || x > hi || (loOpen ? x <= lo : x < lo))
    throw refusal(fill(APP_TEXT.punchNumber, { name, interval: `${loOpen ? '(' : '['}${lo}, ${hi}]`, got: show(x) }));
}

function point(name: string, x: unknown): void {
  if (!Array.isArray(x) || x.length !== 3 || !x.every((v) => typeof v === 'number' && Number.isFinite(v)))
    throw refusal(fill(APP_TEXT.punchPoint, { name, got: show(x) }));
  const [px, py, pz] = x as number[];
  if (Math.abs(px) > SCENE_HALF_WIDTH_M || Math.abs(py) > SCENE_HALF_WIDTH_M || pz < 0 || pz > SCENE_TOP_M)
    throw refusal(fill(APP_TEXT.punchOutside, { name, got: show(x), half: SCENE_HALF_WIDTH_M, top: SCENE_TOP_M }));
}

/** Throws an Error naming the first bad field (callers from JavaScript can pass anything). */
export function checkPunch(p: unknown): void {
  if (typeof p !== 'object' || p === null) throw refusal(fill(APP_TEXT.punchObject, { got: show(p) }));
  const r = p as Record<string, unknown>;
  if (r.hand !== 'left' && r.hand !== 'right') throw refusal(fill(APP_TEXT.punchHand, { got: show(r.hand) }));
  point('target', r.target);
  if (r.duration !== undefined) finiteIn('duration (s)', r.duration, 0, MAX_PUNCH_DURATION_S, true);
  if (r.peakSpeedMps !== undefined) finiteIn('peakSpeedMps', r.peakSpeedMps, 0, MAX_PUNCH_SPEED_MPS, true);
  if (r.shape !== undefined && !['straight', 'hook', 'uppercut'].includes(r.shape as string))
    throw refusal(fill(APP_TEXT.punchShape, { got: show(r.shape) }));
  if (r.bendShare !== undefined) finiteIn('bendShare', r.bendShare, 0, 1);
  if (r.feintShare !== undefined) finiteIn('feintShare', r.feintShare, 0, 1, true);
  if (r.retarget !== undefined) {
    if (typeof r.retarget !== 'object' || r.retarget === null)
      throw refusal(fill(APP_TEXT.punchRetarget, { got: show(r.retarget) }));
    const rt = r.retarget as Record<string, unknown>;
    finiteIn('retarget.atShare', rt.atShare, 0, 1, true);
    point('retarget.target', rt.target);
  }
}

// Linear velocities from mjData's cvel, which holds each body's [ω, v] with v taken at the subtree centre of mass
// of the body's tree root, not at the body.
import type { HumanId } from '../body/roles';
import type { DataArrays } from './data-views';
import type { ModelIndex } from './model-index';

/** World velocity of a body's centre of mass: cvel's v shifted from the root's subtree centre of mass. */
export function bodyVelocity(
  v: Pick<DataArrays, 'cvel' | 'xipos' | 'subtreeCom'>,
  rootId: Int32Array,
  body: number,
  out: Float64Array,
): Float64Array {
  const { cvel: c, xipos: x, subtreeCom: s } = v;
  const r = rootId[body];
  const dx = x[3 * body] - s[3 * r];
  const dy = x[3 * body + 1] - s[3 * r + 1];
  const dz = x[3 * body + 2] - s[3 * r + 2];
  const wx = c[6 * body];
  const wy = c[6 * body + 1];
  const wz = c[6 * body + 2];
  out[0] = c[6 * body + 3] + wy * dz - wz * dy;
  out[1] = c[6 * body + 4] + wz * dx - wx * dz;
  out[2] = c[6 * body + 5] + wx * dy - wy * dx;
  return out;
}

/** Mass-weighted mean of a human's body velocities. */
export function humanVelocity(
  v: Pick<DataArrays, 'cvel' | 'xipos' | 'subtreeCom'>,
  index: Pick<ModelIndex, 'rootId' | 'humanBodies' | 'bodyMassKg'>,
  human: HumanId,
  out: Float64Array,
): Float64Array {
  const bodyVel = new Float64Array(3);
  out.fill(0);
  let mass = 0;
  for (const b of index.humanBodies[human]) {
    bodyVelocity(v, index.rootId, b, bodyVel);
    const m = index.bodyMassKg[b];
    for (let i = 0; i < 3; i++) out[i] += m * bodyVel[i];
    mass += m;
  }
  for (let i = 0; i < 3; i++) out[i] /= mass;
  return out;
}

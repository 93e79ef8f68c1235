// Task-space PD (paper 3.1): f = k (x_g − x) + b (ẋ_g − ẋ), and its rotational twin, capped.
import { add, clampNorm, quatErrorVec, scale, sub, type Vec3 } from '../math/vec';

export function pdForce(
  x: ArrayLike<number>,
  v: ArrayLike<number>,
  xg: ArrayLike<number>,
  vg: ArrayLike<number>,
  k: number,
  b: number,
  maxN = Infinity,
): Vec3 {
  return clampNorm(add(scale(sub(xg, x), k), scale(sub(vg, v), b)), maxN);
}

/** τ = k_r · rotvec(q_g q⁻¹) + k_w (ω_g − ω). */
export function pdTorque(
  q: ArrayLike<number>,
  w: ArrayLike<number>,
  qg: ArrayLike<number>,
  wg: ArrayLike<number>,
  kr: number,
  kw: number,
  maxNm = Infinity,
): Vec3 {
  return clampNorm(add(scale(quatErrorVec(qg, q), kr), scale(sub(wg, w), kw)), maxNm);
}

// 3 × 3 matrices as three row vectors (pure).
import { add, dot, scale, type Vec3 } from './vec';

export type Mat3 = [Vec3, Vec3, Vec3];

/** m v. */
export const mulMat3 = (m: Mat3, v: Vec3): Vec3 => [dot(m[0], v), dot(m[1], v), dot(m[2], v)];

/** mᵀ v: the inverse rotation when m is a rotation. */
export const mulMat3T = (m: Mat3, v: Vec3): Vec3 => add(add(scale(m[0], v[0]), scale(m[1], v[1])), scale(m[2], v[2]));

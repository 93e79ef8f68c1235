// Small 3-vector and quaternion helpers (pure; arrays in, arrays out). Quaternions are MuJoCo's (w x y z).
export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];

export const add = (a: ArrayLike<number>, b: ArrayLike<number>): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: ArrayLike<number>, b: ArrayLike<number>): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: ArrayLike<number>, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const norm = (a: ArrayLike<number>): number => Math.sqrt(dot(a, a));
export const dist = (a: ArrayLike<number>, b: ArrayLike<number>): number => norm(sub(a, b));
export const toVec3 = (a: ArrayLike<number>): Vec3 => [a[0], a[1], a[2]];
export const cross = (a: ArrayLike<number>, b: ArrayLike<number>): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
/** x limited to [lo, hi]. */
export const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));

/** Clamp a vector's length to at most max. */
export function clampNorm(a: Vec3, max: number): Vec3 {
  // hypot, not √(a·a): the square of a finite but huge force overflows to Infinity, which scaled the force to 0.
  const n = Math.hypot(a[0], a[1], a[2]);
  return n > max ? scale(a, max / n) : a;
}

/** Rotation vector (axis × angle, shortest way) that takes orientation q to orientation target (w x y z). */
export function quatErrorVec(target: ArrayLike<number>, q: ArrayLike<number>): Vec3 {
  // e = target * conj(q), expressed in the world frame.
  const [tw, tx, ty, tz] = [target[0], target[1], target[2], target[3]];
  const [qw, qx, qy, qz] = [q[0], -q[1], -q[2], -q[3]];
  let ew = tw * qw - tx * qx - ty * qy - tz * qz;
  let ex = tw * qx + tx * qw + ty * qz - tz * qy;
  let ey = tw * qy - tx * qz + ty * qw + tz * qx;
  let ez = tw * qz + tx * qy - ty * qx + tz * qw;
  if (ew < 0) {
    ew = -ew;
    ex = -ex;
    ey = -ey;
    ez = -ez;
  }
  const s = Math.sqrt(ex * ex + ey * ey + ez * ez);
  if (s < 1e-12) return [0, 0, 0];
  const angle = 2 * Math.atan2(s, ew);
  return [(ex / s) * angle, (ey / s) * angle, (ez / s) * angle];
}

/** An angle brought into (−π, π], rad. */
export function wrapAngle(a: number): number {
  return Math.atan2(Math.sin(a), Math.cos(a));
}

/** Roll, pitch and yaw (about x, y, z, applied z-y-x) of a unit quaternion (w x y z), rad. */
export function rollPitchYaw(q: ArrayLike<number>): Vec3 {
  const [w, x, y, z] = [q[0], q[1], q[2], q[3]];
  return [
    Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
    Math.asin(clamp(2 * (w * y - z * x), -1, 1)),
    Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)),
  ];
}

/** Rotate v by the inverse of unit quaternion q: a world direction in the frame q describes. */
export function rotateInverse(q: ArrayLike<number>, v: ArrayLike<number>): Vec3 {
  const [w, x, y, z] = [q[0], -q[1], -q[2], -q[3]];
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/** The height of the lowest corner of a box (centre, orientation q as w x y z, half axes), m. */
export function boxLowestZ(centre: ArrayLike<number>, q: ArrayLike<number>, halfAxes: ArrayLike<number>): number {
  const [w, x, y, z] = [q[0], q[1], q[2], q[3]];
  // The world z row of the box's rotation matrix: how much each half axis reaches down.
  const row = [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)];
  return centre[2] - (Math.abs(row[0]) * halfAxes[0] + Math.abs(row[1]) * halfAxes[1] + Math.abs(row[2]) * halfAxes[2]);
}

// Initial orientation as the parameters panel shows it: XYZ Euler angles in degrees, to and
// from the design's unit quaternion [x, y, z, w] (body → world, three.js 'XYZ' order).

import type { Quat } from './types.js';

export type { Quat };
export type Degrees3 = [number, number, number];

const RAD = Math.PI / 180;

/** Hamilton product a ⊗ b of [x, y, z, w] quaternions (b first, then a). */
export function multiplyQuaternions(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/** q = qx(a) · qy(b) · qz(c): rotate about x, then the new y, then the new z. */
export function quaternionFromEulerDegrees([a, b, c]: Degrees3): Quat {
  const [cx, sx] = [Math.cos((a * RAD) / 2), Math.sin((a * RAD) / 2)];
  const [cy, sy] = [Math.cos((b * RAD) / 2), Math.sin((b * RAD) / 2)];
  const [cz, sz] = [Math.cos((c * RAD) / 2), Math.sin((c * RAD) / 2)];
  return [
    sx * cy * cz + cx * sy * sz,
    cx * sy * cz - sx * cy * sz,
    cx * cy * sz + sx * sy * cz,
    cx * cy * cz - sx * sy * sz,
  ];
}

export function eulerDegreesFromQuaternion([x, y, z, w]: Quat): Degrees3 {
  const n = Math.hypot(x, y, z, w) || 1;
  [x, y, z, w] = [x / n, y / n, z / n, w / n];
  // Rotation matrix entries needed for the XYZ decomposition.
  const m11 = 1 - 2 * (y * y + z * z);
  const m12 = 2 * (x * y - z * w);
  const m13 = 2 * (x * z + y * w);
  const m22 = 1 - 2 * (x * x + z * z);
  const m23 = 2 * (y * z - x * w);
  const m32 = 2 * (y * z + x * w);
  const m33 = 1 - 2 * (x * x + y * y);
  const b = Math.asin(Math.max(-1, Math.min(1, m13)));
  let a: number;
  let c: number;
  if (Math.abs(m13) < 0.9999999) {
    a = Math.atan2(-m23, m33);
    c = Math.atan2(-m12, m11);
  } else {
    a = Math.atan2(m32, m22);
    c = 0;
  }
  const round = (v: number) => Math.round((v / RAD) * 1e6) / 1e6;
  return [round(a), round(b), round(c)];
}

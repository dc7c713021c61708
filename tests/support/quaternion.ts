// Quaternion arithmetic the fall tests check orientations with.
import type { Quat, Vec3 } from '../../web/design/types.js';

/** v rotated by the unit quaternion q = [x, y, z, w] (body to world). */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const [x, y, z, w] = q;
  const [a, b, c] = v;
  const tx = 2 * (y * c - z * b);
  const ty = 2 * (z * a - x * c);
  const tz = 2 * (x * b - y * a);
  return [
    a + w * tx + (y * tz - z * ty),
    b + w * ty + (z * tx - x * tz),
    c + w * tz + (x * ty - y * tx),
  ];
}

// Normalisation of quaternions and rotation axes read from a design: any non-zero finite
// vector is scaled to unit length, and one already unit (to 1e−12) is kept bit for bit.
import { UNIT_LENGTH_TOLERANCE } from './limits.js';

/**
 * `v / |v|`, or `v` itself (same values) where |v| is within 1e−12 of 1, so that
 * normalising twice changes nothing and a saved design reads back identical.
 * Returns null for the zero vector. Safe against overflow and underflow of |v|.
 */
export function normalisedOrNull<T extends number[]>(v: T): T | null {
  const length = Math.hypot(...v);
  if (Math.abs(length - 1) <= UNIT_LENGTH_TOLERANCE) return [...v] as T;
  let largest = 0;
  for (const x of v) largest = Math.max(largest, Math.abs(x));
  if (largest === 0) return null;
  const scaled = v.map((x) => x / largest);
  const scaledLength = Math.hypot(...scaled);
  return scaled.map((x) => x / scaledLength) as T;
}

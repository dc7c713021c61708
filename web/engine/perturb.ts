// Perturbed starts of a design, for the "many worlds" view (Twigg & James 2007, cited by the
// paper) of `hedgehog ensemble` (formats.md "New commands"; the scene's variation uses the
// same words): the design's orientation tilted by up to `tilt` degrees about a random
// horizontal axis, angular velocity changed by up to `spin` rad/s per body axis, and a
// horizontal throw of up to `throw` m/s. Built on the design's `initial` values (not on the
// packed simulation parameters), so it does not depend on their layout. Deterministic for a
// seed.
import type { InitialState, Quat, Vec3 } from '../design/types.js';
import { multiplyQuaternions as multiply } from '../design/orientation.js';

/** A small deterministic generator (mulberry32): uniform in [0, 1), the same for a seed. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface StartSpread {
  /** Largest tilt, degrees. */
  tilt: number;
  /** Largest change of each body-frame angular velocity component, rad/s. */
  spin: number;
  /** Largest horizontal throw speed, m/s. */
  throw: number;
}

/**
 * `count` starts: the first is `initial` itself, start i ≥ 1 is drawn from mulberry32
 * (`seededRandom`) seeded with `seed`, seven uniform numbers u₁…u₇ per
 * start, always all seven in this order whatever the spread (so that start i's tilt does not
 * change when only the spin or the throw spread does):
 * - tilt angle (2u₁ − 1)·tilt about the horizontal axis (cos h, 0, sin h), h = 2π·u₂, applied
 *   in the world frame (t ⊗ q);
 * - ω_a += (2u − 1)·spin for the body axes x, y, z (u₃, u₄, u₅);
 * - velocity += r·(cos φ, 0, sin φ), r = throw·√u₆ (uniform over the disk of radius
 *   `throw`), φ = 2π·u₇.
 */
export function perturbedStarts(
  initial: InitialState,
  count: number,
  seed: number,
  spread: StartSpread,
): InitialState[] {
  const next = seededRandom(seed);
  const starts: InitialState[] = [structuredClone(initial)];
  for (let i = 1; i < count; i++) {
    const angle = ((next() * 2 - 1) * spread.tilt * Math.PI) / 180;
    const heading = next() * 2 * Math.PI;
    const s = Math.sin(angle / 2);
    const tilt: Quat = [Math.cos(heading) * s, 0, Math.sin(heading) * s, Math.cos(angle / 2)];
    const angularVelocity = initial.angularVelocity.map(
      (w) => w + (next() * 2 - 1) * spread.spin,
    ) as Vec3;
    const r = spread.throw * Math.sqrt(next());
    const phi = next() * 2 * Math.PI;
    const [vx, vy, vz] = initial.velocity;
    starts.push({
      ...structuredClone(initial),
      orientation: multiply(tilt, initial.orientation),
      velocity: [vx + r * Math.cos(phi), vy, vz + r * Math.sin(phi)],
      angularVelocity,
    });
  }
  return starts;
}

// The "many worlds" view (Twigg & James 2007, cited by the paper): the same design dropped
// from slightly perturbed starts. Perturbations are deterministic for a given seed.
import { SIM_OFFSETS, SIM_PARAM_COUNT } from '../design/sim-layout.js';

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

/**
 * `count` copies of the packed simulation parameters, the first unchanged, the others with
 * the orientation tilted by up to `tiltDegrees` about a random horizontal axis and the
 * position moved by up to 5 cm.
 */
export function ensembleStarts(
  params: Float64Array,
  count: number,
  seed: number,
  tiltDegrees = 10,
) {
  if (params.length !== SIM_PARAM_COUNT) throw new Error('ensembleStarts: bad parameter block');
  const next = seededRandom(seed);
  const starts: Float64Array[] = [params.slice()];
  for (let i = 1; i < count; i++) {
    const p = params.slice();
    const angle = ((next() * 2 - 1) * (tiltDegrees * Math.PI)) / 180;
    const heading = next() * 2 * Math.PI;
    // Tilt quaternion about the horizontal axis (cos h, 0, sin h), applied in world: t * q.
    const s = Math.sin(angle / 2);
    const t = [Math.cos(heading) * s, 0, Math.sin(heading) * s, Math.cos(angle / 2)];
    const o = SIM_OFFSETS['initial.orientation'];
    const q = [p[o], p[o + 1], p[o + 2], p[o + 3]];
    p[o] = t[3] * q[0] + t[0] * q[3] + t[1] * q[2] - t[2] * q[1];
    p[o + 1] = t[3] * q[1] - t[0] * q[2] + t[1] * q[3] + t[2] * q[0];
    p[o + 2] = t[3] * q[2] + t[0] * q[1] - t[1] * q[0] + t[2] * q[3];
    p[o + 3] = t[3] * q[3] - t[0] * q[0] - t[1] * q[1] - t[2] * q[2];
    const x = SIM_OFFSETS['initial.position'];
    p[x] += (next() * 2 - 1) * 0.05;
    p[x + 2] += (next() * 2 - 1) * 0.05;
    starts.push(p);
  }
  return starts;
}

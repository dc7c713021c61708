// Brush regions of a hedgehog along a fall (for `follow`): the sample directions that the
// fall's wind directions pass near, in a few groups. The wind directions of the frames (body
// frame, model.md "Directions") are grouped by k-means on the sphere (seeded by farthest
// points, so the groups spread over the path); each region is the samples within `radius` of
// its group's centre, weighted by a smooth brush falloff w = (1 − (θ/radius)²)², as the
// editor's brush weights its arrows, rounded to 3 decimals to keep links short.
import type { Vec3 } from '../design/types.js';

export interface BrushRegion {
  /** Unit direction, body frame. */
  centre: Vec3;
  indices: number[];
  /** In (0, 1], one per index. */
  weights: number[];
}

function dot(a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): number {
  return a[i] * b[j] + a[i + 1] * b[j + 1] + a[i + 2] * b[j + 2];
}

/** Up to `count` centres of the unit directions `dirs` (3 per direction). */
export function directionCentres(dirs: Float64Array, count: number): Vec3[] {
  const n = dirs.length / 3;
  if (n === 0) return [];
  const centres: number[] = [];
  // Farthest-point seeds from the mean direction.
  const mean = [0, 0, 0];
  for (let i = 0; i < n; i++) for (let k = 0; k < 3; k++) mean[k] += dirs[3 * i + k];
  const ml = Math.hypot(...mean) || 1;
  centres.push(...mean.map((x) => x / ml));
  while (centres.length / 3 < count) {
    let far = -1;
    let farCos = Infinity;
    for (let i = 0; i < n; i++) {
      let nearest = -Infinity;
      for (let c = 0; c < centres.length; c += 3)
        nearest = Math.max(nearest, dot(dirs, 3 * i, centres, c));
      if (nearest < farCos) {
        farCos = nearest;
        far = i;
      }
    }
    if (farCos > 0.9999) break; // every direction sits on a centre already
    centres.push(dirs[3 * far], dirs[3 * far + 1], dirs[3 * far + 2]);
  }
  const k = centres.length / 3;
  for (let iteration = 0; iteration < 12; iteration++) {
    const sums = new Float64Array(3 * k);
    for (let i = 0; i < n; i++) {
      let best = 0;
      let bestCos = -Infinity;
      for (let c = 0; c < k; c++) {
        const cos = dot(dirs, 3 * i, centres, 3 * c);
        if (cos > bestCos) {
          bestCos = cos;
          best = c;
        }
      }
      for (let d = 0; d < 3; d++) sums[3 * best + d] += dirs[3 * i + d];
    }
    for (let c = 0; c < k; c++) {
      const l = Math.hypot(sums[3 * c], sums[3 * c + 1], sums[3 * c + 2]);
      if (l > 0) for (let d = 0; d < 3; d++) centres[3 * c + d] = sums[3 * c + d] / l;
    }
  }
  return Array.from({ length: k }, (_, c) => [
    centres[3 * c],
    centres[3 * c + 1],
    centres[3 * c + 2],
  ]);
}

/** The samples within `radius` (rad) of `centre`, brush-weighted (at least `minimum` of them). */
export function regionAround(
  samples: Float64Array,
  centre: Vec3,
  radius: number,
  minimum = 4,
): BrushRegion {
  let r = radius;
  for (;;) {
    const indices: number[] = [];
    const weights: number[] = [];
    const cosR = Math.cos(r);
    for (let i = 0; i < samples.length / 3; i++) {
      const cos = dot(samples, 3 * i, centre, 0);
      if (cos < cosR) continue;
      const theta = Math.acos(Math.min(1, cos));
      const w = (1 - (theta / r) ** 2) ** 2;
      indices.push(i);
      weights.push(Math.max(0.001, Math.round(w * 1000) / 1000));
    }
    if (indices.length >= minimum || r >= Math.PI) return { centre, indices, weights };
    r *= 1.5;
  }
}

/** Regions along the wind directions `dirs` of a fall: at most `count`, each of `radius`. */
export function regionsAlong(
  samples: Float64Array,
  dirs: Float64Array,
  count: number,
  radius: number,
): BrushRegion[] {
  return directionCentres(dirs, count).map((c) => regionAround(samples, c, radius));
}

// The bluff-body correction of a preset's sampled force field (model.md "Presets from
// geometry": the per-face model needs one for bluff solids; docs/presets.md "The sphere").
//
// The per-face (Newtonian-like) model puts pressure only on the windward faces and none in the
// wake, so a closed solid's drag coefficient comes out near 2 (a sphere: 32/15 = 2.13, exactly
// along d), where a real bluff body at these Reynolds numbers has about 0.47 (sphere): the flow
// separates and the wake's base pressure, not modelled per face, sets the drag. The correction
// keeps the model's distribution over directions and scales both loads by one factor
//   s = C_D,real / C_D,model,   C_D,model = mean_i (F_i · d_i) / S_mean,
// the mean over the M samples of the drag area along the wind over the body's mean projected
// area S_mean, which for a convex body is a quarter of its surface area (Cauchy's formula).
// Torque is scaled alike (the same pressures, smaller).
import type { TriangleMesh } from '../core/core.js';

/** Surface area of a triangle mesh, Σ |(b − a) × (c − a)| / 2. */
export function surfaceArea(mesh: TriangleMesh): number {
  const v = mesh.vertices;
  const t = mesh.triangles;
  let area = 0;
  for (let f = 0; f < t.length; f += 3) {
    const [a, b, c] = [3 * t[f], 3 * t[f + 1], 3 * t[f + 2]];
    const u = [v[b] - v[a], v[b + 1] - v[a + 1], v[b + 2] - v[a + 2]];
    const w = [v[c] - v[a], v[c + 1] - v[a + 1], v[c + 2] - v[a + 2]];
    area +=
      0.5 *
      Math.hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
  }
  return area;
}

/** mean_i F_i · d_i over the samples: the field's mean drag area along the wind, m². */
export function meanDragArea(force: ArrayLike<number>, dirs: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 0; i < dirs.length; i += 3) {
    sum += force[i] * dirs[i] + force[i + 1] * dirs[i + 1] + force[i + 2] * dirs[i + 2];
  }
  return sum / (dirs.length / 3);
}

/** The factor s that gives the sampled field the drag coefficient `dragCoefficient`. */
export function bluffBodyScale(
  mesh: TriangleMesh,
  force: ArrayLike<number>,
  dirs: ArrayLike<number>,
  dragCoefficient: number,
): number {
  const modelCd = meanDragArea(force, dirs) / (surfaceArea(mesh) / 4);
  if (!(modelCd > 0)) throw new Error('bluff-body correction: the sampled field has no drag');
  return dragCoefficient / modelCd;
}

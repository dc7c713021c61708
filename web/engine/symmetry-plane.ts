// The body's mirror plane, found once per body mesh in the worker (the mirror option of the
// editor, web/editor/mirror.ts, uses it): the coordinate and principal planes tried, each
// scored by the mean distance from a reflected vertex to its nearest vertex (a k-d tree,
// O(V log V)).
import type { Vec3 } from '../design/types.js';
import type { SymmetryPlane } from '../design/view-model.js';
import { symmetricEigen } from './symmetric-eigen.js';

export type { SymmetryPlane };

/** Below this relative error the body counts as symmetric (above it, "approximately"). */
export const SYMMETRIC_ERROR = 0.01;

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

export function reflect(v: ArrayLike<number>, n: Vec3): Vec3 {
  const k = 2 * dot(v, n);
  return [v[0] - k * n[0], v[1] - k * n[1], v[2] - k * n[2]];
}

/**
 * The best mirror plane of a mesh (vertices x, y, z in the body frame): the three coordinate
 * planes and the three planes of the vertices' principal axes are tried; among those as good
 * as the best, the one whose normal has the middle extent wins (a leaf's midrib plane: it holds
 * the leaf's long axis and its normal, not the leaf's own flat plane). Null without vertices.
 */
export function findSymmetryPlane(vertices: Float64Array): SymmetryPlane | null {
  const count = Math.floor(vertices.length / 3);
  if (count === 0) return null;
  let radius = 0;
  for (let i = 0; i < count; i++) {
    radius = Math.max(
      radius,
      Math.hypot(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]),
    );
  }
  if (!(radius > 0)) return null;
  const candidates: { normal: Vec3; name: string }[] = [
    { normal: [1, 0, 0], name: 'x = 0' },
    { normal: [0, 1, 0], name: 'y = 0' },
    { normal: [0, 0, 1], name: 'z = 0' },
  ];
  for (const normal of principalAxes(vertices)) {
    // A principal axis along a coordinate axis is that candidate already.
    if (Math.max(...normal.map(Math.abs)) < 1 - 1e-9)
      candidates.push({ normal, name: 'principal plane' });
  }
  const tree = new KdTree(vertices);
  const scored = candidates.map((c) => ({
    ...c,
    error: reflectionError(vertices, c.normal, tree) / radius,
    extent: extentAlong(vertices, c.normal),
  }));
  const best = Math.min(...scored.map((s) => s.error));
  const tied = scored.filter((s) => s.error <= best + 0.002);
  const extents = tied.map((s) => s.extent).sort((a, b) => a - b);
  const middle = extents[(extents.length - 1) >> 1];
  // Coordinate planes come first, so a tie between equal extents keeps the simpler name.
  const chosen = tied.find((s) => s.extent === middle) ?? tied[0];
  return { normal: chosen.normal, error: chosen.error, name: chosen.name };
}

/** Mean distance from each reflected vertex to its nearest vertex (a k-d tree: O(V log V)). */
function reflectionError(vertices: Float64Array, normal: Vec3, tree: KdTree): number {
  const count = vertices.length / 3;
  let sum = 0;
  for (let i = 0; i < count; i++) {
    const r = reflect(vertices.subarray(3 * i, 3 * i + 3), normal);
    sum += Math.sqrt(tree.nearestSquared(r));
  }
  return sum / count;
}

/** A balanced k-d tree of points (x, y, z), split at the median of the widest axis. */
class KdTree {
  /** The points' indices, each subtree a contiguous range with its split point in the middle. */
  private readonly order: Int32Array;
  private readonly axis: Uint8Array;

  constructor(private readonly points: Float64Array) {
    const count = Math.floor(points.length / 3);
    this.order = Int32Array.from({ length: count }, (_, i) => i);
    this.axis = new Uint8Array(count);
    this.build(0, count);
  }

  private build(lo: number, hi: number): void {
    if (hi - lo <= 1) return;
    const p = this.points;
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (let k = lo; k < hi; k++) {
      const i = this.order[k];
      for (let a = 0; a < 3; a++) {
        min[a] = Math.min(min[a], p[3 * i + a]);
        max[a] = Math.max(max[a], p[3 * i + a]);
      }
    }
    const spans = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
    const axis = spans.indexOf(Math.max(...spans));
    const slice = Array.from(this.order.subarray(lo, hi)).sort(
      (u, v) => p[3 * u + axis] - p[3 * v + axis],
    );
    this.order.set(slice, lo);
    const mid = (lo + hi) >> 1;
    this.axis[mid] = axis;
    this.build(lo, mid);
    this.build(mid + 1, hi);
  }

  /** The squared distance from `q` to the nearest point (exact). */
  nearestSquared(q: ArrayLike<number>): number {
    let best = Infinity;
    const p = this.points;
    const visit = (lo: number, hi: number): void => {
      if (hi <= lo || best === 0) return;
      const mid = (lo + hi) >> 1;
      const i = this.order[mid];
      const dx = p[3 * i] - q[0];
      const dy = p[3 * i + 1] - q[1];
      const dz = p[3 * i + 2] - q[2];
      best = Math.min(best, dx * dx + dy * dy + dz * dz);
      if (hi - lo === 1) return;
      const axis = this.axis[mid];
      const d = q[axis] - p[3 * i + axis];
      const [near, far] =
        d < 0
          ? [
              [lo, mid],
              [mid + 1, hi],
            ]
          : [
              [mid + 1, hi],
              [lo, mid],
            ];
      visit(near[0], near[1]);
      if (d * d < best) visit(far[0], far[1]);
    };
    visit(0, this.order.length);
    return best;
  }
}

function extentAlong(vertices: Float64Array, n: Vec3): number {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < vertices.length; i += 3) {
    const s = vertices[i] * n[0] + vertices[i + 1] * n[1] + vertices[i + 2] * n[2];
    lo = Math.min(lo, s);
    hi = Math.max(hi, s);
  }
  return hi - lo;
}

/** Eigenvectors of the vertices' second-moment matrix about the origin (cyclic Jacobi). */
function principalAxes(vertices: Float64Array): Vec3[] {
  const a = [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (let i = 0; i < vertices.length; i += 3) {
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) a[r][c] += vertices[i + r] * vertices[i + c];
  }
  const v = symmetricEigen(a).vectors;
  return [0, 1, 2].map((col) => {
    const axis: Vec3 = [v[0][col], v[1][col], v[2][col]];
    const n = Math.hypot(...axis) || 1;
    return axis.map((x) => x / n) as Vec3;
  });
}

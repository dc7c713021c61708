// The mirror option: the body's symmetry plane (found from its mesh), the sample that mirrors
// each sample, and the mirrored copy of an edit, so that a mirrored stroke is two plain
// history entries of model.md (tied into one undo step by history-steps.ts).
//
// Under the reflection S = I − 2nnᵀ through the plane (normal n, through the centre of mass):
// a force is a polar vector, F(Sd) = S F(d); a torque is an axial vector, τ(Sd) = det(S) S τ(d)
// = −S τ(d). A rotation Rot(a, θ) of the arrows becomes S Rot(a, θ) S = Rot(−S a, θ) for both
// fields (the sign of an axial field cancels in a linear map); scale, smooth and reset keep
// their parameters; set's vector becomes S v (force) or −S v (torque).
import type { FieldEdit, FieldName, HistoryEntry, Vec3 } from '../design/types.js';
import { isParamsEntry } from '../design/types.js';
import { symmetricEigen } from '../engine/symmetric-eigen.js';

export interface SymmetryPlane {
  /** Unit normal of the plane (body frame); the plane passes through the centre of mass. */
  normal: Vec3;
  /** Mean distance from a reflected vertex to the nearest vertex, over the body's radius. */
  error: number;
  /** Short name for tooltips: "x = 0", "y = 0", "z = 0" or "principal plane". */
  name: string;
}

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
  const scored = candidates.map((c) => ({
    ...c,
    error: reflectionError(vertices, c.normal) / radius,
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

/** For each sample direction, the index of the sample nearest its mirror image. */
export function mirrorMap(directions: Float64Array, normal: Vec3): Int32Array {
  const count = Math.floor(directions.length / 3);
  const map = new Int32Array(count);
  for (let i = 0; i < count; i++) {
    const r = reflect(directions.subarray(3 * i, 3 * i + 3), normal);
    let best = -Infinity;
    for (let j = 0; j < count; j++) {
      const c =
        r[0] * directions[3 * j] + r[1] * directions[3 * j + 1] + r[2] * directions[3 * j + 2];
      if (c > best) {
        best = c;
        map[i] = j;
      }
    }
  }
  return map;
}

/**
 * The mirrored copy of an edit: on the mirror images of its samples that it does not already
 * edit (a sample near the plane is edited once, not twice), with the same weights and the
 * reflected parameters; null where no sample is left (and for a change of parameters, which
 * has no samples).
 */
export function mirrorEntry(entry: FieldEdit, normal: Vec3, map: Int32Array): FieldEdit | null;
export function mirrorEntry(
  entry: HistoryEntry,
  normal: Vec3,
  map: Int32Array,
): HistoryEntry | null;
export function mirrorEntry(
  entry: HistoryEntry,
  normal: Vec3,
  map: Int32Array,
): HistoryEntry | null {
  if (isParamsEntry(entry)) return null;
  const own = new Set(entry.indices);
  const weights = new Map<number, number>();
  entry.indices.forEach((i, k) => {
    const j = map[i];
    if (j === undefined || own.has(j)) return;
    const w = entry.weights?.[k] ?? 1;
    weights.set(j, Math.max(w, weights.get(j) ?? 0));
  });
  if (weights.size === 0) return null;
  const indices = [...weights.keys()];
  const mirrored: FieldEdit = { ...structuredClone(entry), indices };
  delete mirrored.weights;
  const w = indices.map((j) => weights.get(j) as number);
  if (w.some((x) => x !== 1)) mirrored.weights = w;
  if (entry.op === 'rotate' && entry.axis) {
    mirrored.axis = reflect(entry.axis, normal).map((x) => -x) as Vec3;
  }
  if (entry.op === 'set' && entry.vector) {
    mirrored.vector = reflectValue(entry.field, entry.vector, normal);
  }
  return mirrored;
}

/** A field value reflected: S v for the force (polar), −S v for the torque (axial). */
export function reflectValue(field: FieldName, v: ArrayLike<number>, normal: Vec3): Vec3 {
  const r = reflect(v, normal);
  return field === 'torque' ? [-r[0], -r[1], -r[2]] : r;
}

function reflectionError(vertices: Float64Array, normal: Vec3): number {
  const count = vertices.length / 3;
  let sum = 0;
  for (let i = 0; i < count; i++) {
    const r = reflect(vertices.subarray(3 * i, 3 * i + 3), normal);
    let best = Infinity;
    for (let j = 0; j < count && best > 0; j++) {
      const dx = vertices[3 * j] - r[0];
      const dy = vertices[3 * j + 1] - r[1];
      const dz = vertices[3 * j + 2] - r[2];
      best = Math.min(best, dx * dx + dy * dy + dz * dz);
    }
    sum += Math.sqrt(best);
  }
  return sum / count;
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

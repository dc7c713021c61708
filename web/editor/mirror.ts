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
import { reflect } from '../engine/symmetry-plane.js';

export type { SymmetryPlane } from '../engine/symmetry-plane.js';
export { findSymmetryPlane, reflect, SYMMETRIC_ERROR } from '../engine/symmetry-plane.js';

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

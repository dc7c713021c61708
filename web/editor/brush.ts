// The brush: the arrows whose base lies within a screen radius r of the cursor, on the side
// of the sphere that faces the camera, weighted by a smooth falloff (1 at the centre, 0 at r).
import * as THREE from 'three';
import type { WeightedIndices } from './selection.js';
import { SMALLEST_WEIGHT } from './selection.js';

export const MIN_BRUSH_RADIUS = 6;
export const MAX_BRUSH_RADIUS = 240;

/** w(s) = (1 − s²)², s = distance / r: flat at the centre, zero with zero slope at the rim. */
export function falloff(distance: number, radius: number): number {
  const s = distance / radius;
  return s >= 1 ? 0 : (1 - s * s) ** 2;
}

export interface ScreenPoint {
  x: number;
  y: number;
}

/**
 * `directions` (M × 3, unit, scene frame = body frame) seen by `camera` in a viewport of
 * `width` × `height` CSS pixels; the arrows under a brush at `cursor` of radius `radius`.
 */
export function brushFootprint(
  directions: Float64Array,
  camera: THREE.Camera,
  width: number,
  height: number,
  cursor: ScreenPoint,
  radius: number,
): WeightedIndices {
  const indices: number[] = [];
  const weights: number[] = [];
  const eye = camera.getWorldPosition(new THREE.Vector3());
  const p = new THREE.Vector3();
  for (let i = 0; i < directions.length / 3; i++) {
    p.set(directions[3 * i], directions[3 * i + 1], directions[3 * i + 2]);
    // Front-facing: the outward normal p points toward the eye, (eye − p) · p > 0.
    if (eye.dot(p) - p.lengthSq() <= 0) continue;
    p.project(camera);
    const x = ((p.x + 1) / 2) * width;
    const y = ((1 - p.y) / 2) * height;
    const w = falloff(Math.hypot(x - cursor.x, y - cursor.y), radius);
    if (w >= SMALLEST_WEIGHT) {
      indices.push(i);
      weights.push(Math.round(w * 1e4) / 1e4);
    }
  }
  return { indices, weights };
}

/** Where the ray through the cursor meets the sphere of `radius`, or null if it misses. */
export function pickSphere(
  camera: THREE.Camera,
  ndc: THREE.Vector2,
  radius = 1,
): THREE.Vector3 | null {
  const ray = new THREE.Raycaster();
  ray.setFromCamera(ndc, camera);
  const hit = new THREE.Vector3();
  return ray.ray.intersectSphere(new THREE.Sphere(new THREE.Vector3(), radius), hit) ? hit : null;
}

/** The point of the sphere nearest to the ray through the cursor (on its rim if it misses). */
export function nearestOnSphere(
  camera: THREE.Camera,
  ndc: THREE.Vector2,
  radius = 1,
): THREE.Vector3 {
  const hit = pickSphere(camera, ndc, radius);
  if (hit) return hit;
  const ray = new THREE.Raycaster();
  ray.setFromCamera(ndc, camera);
  const closest = ray.ray.closestPointToPoint(new THREE.Vector3(), new THREE.Vector3());
  return closest.setLength(radius);
}

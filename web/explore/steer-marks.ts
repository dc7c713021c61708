// What "land here" and "follow a path" draw in the preview: the target on the ground (a ring
// and a short post, so it reads from any side) with the closest landing found where the
// target was not reached, and the target path (a polyline, in place) beside the fall: the
// followed path, or the stroke of "Draw path" as it is drawn.
import * as THREE from 'three';
import { PolylineBuffer } from '../render/line-buffers.js';
import type { View } from '../render/view.js';

const TARGET = 0x1d8a4e;
const MISS = 0xb8860b;

export class SteerMarks {
  private readonly target = new THREE.Group();
  private readonly miss: THREE.Mesh;
  private readonly path: PolylineBuffer;

  constructor(private readonly view: View) {
    const material = new THREE.MeshBasicMaterial({
      color: TARGET,
      side: THREE.DoubleSide,
      depthWrite: false,
    });
    const ring = new THREE.Mesh(new THREE.RingGeometry(0.035, 0.05, 48), material);
    ring.rotation.x = -Math.PI / 2;
    ring.position.y = 0.006;
    const post = new THREE.Mesh(new THREE.CylinderGeometry(0.004, 0.004, 0.3, 8), material);
    post.position.y = 0.15;
    this.target.add(ring, post);
    this.target.visible = false;
    this.miss = new THREE.Mesh(
      new THREE.RingGeometry(0.012, 0.02, 32),
      new THREE.MeshBasicMaterial({ color: MISS, side: THREE.DoubleSide, depthWrite: false }),
    );
    this.miss.rotation.x = -Math.PI / 2;
    this.miss.visible = false;
    this.path = new PolylineBuffer(new THREE.LineBasicMaterial({ color: TARGET }));
    this.path.line.visible = false;
    view.scene.add(this.target, this.miss, this.path.line);
  }

  /** The land target at (x, z) on the ground y = ground; null hides it. */
  setTarget(point: { x: number; z: number } | null, ground = 0): void {
    this.target.visible = point !== null;
    if (point) this.target.position.set(point.x, ground, point.z);
    this.miss.visible = false;
    this.view.markDirty();
  }

  /** The closest landing of an unreachable target. */
  setMiss(point: { x: number; z: number } | null, ground = 0): void {
    this.miss.visible = point !== null;
    if (point) this.miss.position.set(point.x, ground + 0.005, point.z);
    this.view.markDirty();
  }

  /** The target path (3 world coordinates a row); null hides it. */
  setPath(position: Float64Array | null): void {
    this.path.line.visible = position !== null && position.length >= 6;
    if (position) {
      this.path.set(position.length / 3, (i, out, at) => {
        out[at] = position[3 * i];
        out[at + 1] = position[3 * i + 1];
        out[at + 2] = position[3 * i + 2];
      });
    }
    this.view.markDirty();
  }

  /** How many points of the target path are drawn (0 where it is hidden). */
  get pathPoints(): number {
    return this.path.line.visible ? this.path.count : 0;
  }
}

/** The ray from the camera through (x, y) (view CSS px). */
export function viewRay(view: View, x: number, y: number): THREE.Ray {
  const { width, height } = view.size();
  const ndc = new THREE.Vector2((x / width) * 2 - 1, 1 - (y / height) * 2);
  const ray = new THREE.Raycaster();
  ray.setFromCamera(ndc, view.camera);
  return ray.ray;
}

/** Where a ray from the camera through (x, y) (view CSS px) meets the plane y = ground. */
export function groundPoint(
  view: View,
  x: number,
  y: number,
  ground: number,
): { x: number; z: number } | null {
  const hit = viewRay(view, x, y).intersectPlane(
    new THREE.Plane(new THREE.Vector3(0, 1, 0), -ground),
    new THREE.Vector3(),
  );
  return hit ? { x: hit.x, z: hit.z } : null;
}

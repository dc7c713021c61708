// The body's triangle mesh (body frame, from the worker) as one three.js geometry shared by
// every view (one GPU copy), with its bounding radius so that a view can scale it to fit.
import * as THREE from 'three';
import type { BodyMesh } from '../design/view-model.js';

/** The body as the views draw it; `radius`: the largest distance of a vertex from the origin. */
export interface BodyShape {
  geometry: THREE.BufferGeometry;
  radius: number;
}

export function bodyGeometry(mesh: BodyMesh): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(mesh.vertices), 3));
  geometry.setIndex(new THREE.BufferAttribute(mesh.triangles, 1));
  geometry.computeVertexNormals();
  geometry.computeBoundingSphere();
  return geometry;
}

/** The largest distance of a vertex from the body's origin (its centre of mass). */
export function bodyRadius(mesh: BodyMesh): number {
  let r = 0;
  const v = mesh.vertices;
  for (let i = 0; i < v.length; i += 3) r = Math.max(r, Math.hypot(v[i], v[i + 1], v[i + 2]));
  return r || 1;
}

/**
 * The current design's body: one geometry for the hedgehogs and the preview, replaced (and the
 * old one's GPU buffers freed) when a design with another mesh opens.
 */
export class SharedBody {
  private mesh: BodyMesh | null = null;
  private shape: BodyShape | null = null;

  of(mesh: BodyMesh | null): BodyShape | null {
    if (mesh === this.mesh) return this.shape;
    this.shape?.geometry.dispose();
    this.mesh = mesh;
    this.shape = mesh ? { geometry: bodyGeometry(mesh), radius: bodyRadius(mesh) } : null;
    return this.shape;
  }
}

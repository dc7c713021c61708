// The body's triangle mesh (body frame, from the worker) as a three.js geometry, with its
// bounding radius so that a view can scale it to fit.
import * as THREE from 'three';
import type { BodyMesh } from '../worker/protocol.js';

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

// A scene's set (formats.md "Contact, sets …": `set: {"mesh", "scale", "up"}`): the static
// triangle mesh its bodies land on when they settle, read with the mesh import's readers,
// limits and checks (engine/mesh-import.ts: OBJ, STL, glTF/GLB, at most 300 MB and 200 000
// triangles, finite, not degenerate), turned into scene coordinates (the file's up axis to +y,
// then scaled, its triangles wound to face out) and checked against the scene: it must reach
// above the ground (else nothing lands on it) and stay below the emitter's bottom (bodies
// start above it).
import type { TriangleMesh } from '../core/core.js';
import { fail } from '../design/readers.js';
import { MeshError, readMeshFile } from '../engine/mesh-import.js';
import { emitterBottom } from './emitter.js';
import type { Scene, SceneSet } from './scene.js';

/** The highest and lowest y of a mesh's vertices. */
function heightRange(vertices: ArrayLike<number>): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 1; i < vertices.length; i += 3) {
    lo = Math.min(lo, vertices[i]);
    hi = Math.max(hi, vertices[i]);
  }
  return [lo, hi];
}

/**
 * The set's mesh in scene coordinates from its file's bytes. InputError at `set.mesh` (the
 * file refused, with the import's reason) or `set` (where it stands against the scene).
 */
export function sceneSetMesh(scene: Scene, set: SceneSet, bytes: Uint8Array): TriangleMesh {
  let read;
  try {
    read = readMeshFile(set.mesh, bytes);
  } catch (error) {
    if (!(error instanceof MeshError)) throw error;
    fail('set.mesh', error.message);
  }
  const source = read.mesh.vertices;
  const vertices = new Float64Array(source.length);
  const zUp = set.up === 'z';
  for (let i = 0; i < source.length; i += 3) {
    const [x, y, z] = [source[i], source[i + 1], source[i + 2]];
    // Z up → y up: a rotation of −90° about x, (x, y, z) → (x, z, −y), as the mesh import.
    vertices[i] = x * set.scale;
    vertices[i + 1] = (zUp ? z : y) * set.scale;
    vertices[i + 2] = (zUp ? -y : z) * set.scale;
  }
  const triangles = outwardWinding(vertices, read.mesh.triangles, read.closed);
  const [low, high] = heightRange(vertices);
  const bottom = emitterBottom(scene.emitter);
  if (high >= bottom) {
    fail(
      'set',
      `${set.mesh} reaches up to y = ${high} m, at or above the emitter's bottom (y = ${bottom} m): ` +
        'the bodies would start inside or under it; lower the set or raise the emitter',
    );
  }
  if (high <= scene.ground) {
    fail(
      'set',
      `${set.mesh} lies at or under the ground (y = ${low} … ${high} m, ground ${scene.ground} m): ` +
        'nothing can land on it; check its scale and up axis',
    );
  }
  return { vertices, triangles };
}

/**
 * The triangles wound so that their fronts face out: a closed mesh's enclosed volume positive
 * (Σ a · (b × c) / 6 > 0), an open one's area facing up more than down (Σ of the area
 * vectors' y ≥ 0: a floor, a roof, terrain). The contact solver takes a triangle's front
 * for a point on its plane (sim/contact.h), so that an inside-out export still holds bodies.
 */
function outwardWinding(v: Float64Array, t: Int32Array, closed: boolean): Int32Array {
  let sum = 0;
  for (let f = 0; f < t.length; f += 3) {
    const [a, b, c] = [3 * t[f], 3 * t[f + 1], 3 * t[f + 2]];
    const e1 = [v[b] - v[a], v[b + 1] - v[a + 1], v[b + 2] - v[a + 2]];
    const e2 = [v[c] - v[a], v[c + 1] - v[a + 1], v[c + 2] - v[a + 2]];
    const n = [
      e1[1] * e2[2] - e1[2] * e2[1],
      e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0],
    ];
    sum += closed ? v[a] * n[0] + v[a + 1] * n[1] + v[a + 2] * n[2] : n[1];
  }
  if (sum >= 0) return t;
  const flipped = t.slice();
  for (let f = 0; f < t.length; f += 3) [flipped[f + 1], flipped[f + 2]] = [t[f + 2], t[f + 1]];
  return flipped;
}

// Wavefront OBJ text to a triangle mesh (v and f records; polygons fanned into triangles,
// negative and slash-separated indices accepted). Everything else in the file is ignored.
import type { TriangleMesh } from '../core/core.js';

export class MeshError extends Error {
  override name = 'MeshError';
}

/** `maxTriangles`: more (after fanning) is refused as soon as it is reached. */
export function parseObj(text: string, maxTriangles = Infinity): TriangleMesh {
  const vertices: number[] = [];
  const triangles: number[] = [];
  const lines = text.split(/\r?\n/);
  for (let n = 0; n < lines.length; n++) {
    const parts = lines[n].trim().split(/\s+/);
    if (parts[0] === 'v') {
      const xyz = parts.slice(1, 4).map(Number);
      if (xyz.length < 3 || !xyz.every(Number.isFinite)) {
        throw new MeshError(`OBJ line ${n + 1}: a vertex needs three finite coordinates`);
      }
      vertices.push(xyz[0], xyz[1], xyz[2]);
    } else if (parts[0] === 'f') {
      const count = vertices.length / 3;
      const ids = parts.slice(1).map((p) => {
        const i = parseInt(p.split('/')[0], 10);
        const index = i < 0 ? count + i : i - 1;
        if (!Number.isInteger(i) || i === 0 || index < 0 || index >= count) {
          throw new MeshError(`OBJ line ${n + 1}: face refers to a missing vertex "${p}"`);
        }
        return index;
      });
      if (ids.length < 3) throw new MeshError(`OBJ line ${n + 1}: a face needs three vertices`);
      for (let k = 1; k + 1 < ids.length; k++) triangles.push(ids[0], ids[k], ids[k + 1]);
      if (triangles.length > 3 * maxTriangles) {
        throw new MeshError(
          `OBJ: more than ${maxTriangles.toLocaleString('en')} triangles: simplify the mesh`,
        );
      }
    }
  }
  if (triangles.length === 0) throw new MeshError('OBJ: the file has no faces');
  return { vertices: Float64Array.from(vertices), triangles: Int32Array.from(triangles) };
}

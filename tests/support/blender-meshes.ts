// The mesh files Blender made (scripts/make-foreign-meshes.py, committed in
// tests/fixtures/blender/) and what Blender says of each: its triangles, its bounding box in
// the file's own axes and units, the area and volume of its mesh, whether it is closed.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const BLENDER_FIXTURES = fileURLToPath(new URL('../fixtures/blender/', import.meta.url));

export interface BlenderFile {
  file: string;
  /** obj | stl-ascii | stl-binary | glb | gltf (Blender's exporter that wrote it). */
  format: string;
  shape: 'plane' | 'cube' | 'uv-sphere' | 'twisted-plate';
  /** The file's up axis: y (OBJ and glTF, turned by the exporter), z (STL, Blender's own). */
  up_axis: 'y' | 'z';
  /** File units a metre: 1, or 1000 for the millimetre files. */
  units_per_metre: number;
  triangles: number;
  closed: boolean;
  min: [number, number, number];
  max: [number, number, number];
  area_m2: number;
  volume_m3: number;
}

export const blenderFiles: BlenderFile[] = (
  JSON.parse(readFileSync(join(BLENDER_FIXTURES, 'manifest.json'), 'utf8')) as {
    files: BlenderFile[];
  }
).files;

export const blenderBytes = (file: string): Uint8Array =>
  new Uint8Array(readFileSync(join(BLENDER_FIXTURES, file)));

/** Axis-aligned bounding box of flat xyz coordinates. */
export function boundsOf(vertices: ArrayLike<number>): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertices.length; i++) {
    min[i % 3] = Math.min(min[i % 3], vertices[i]);
    max[i % 3] = Math.max(max[i % 3], vertices[i]);
  }
  return { min, max };
}

/** Surface area and enclosed volume (divergence theorem) of an indexed triangle mesh. */
export function areaAndVolume(mesh: {
  vertices: ArrayLike<number>;
  triangles: ArrayLike<number>;
}): {
  area: number;
  volume: number;
} {
  const v = mesh.vertices;
  const t = mesh.triangles;
  let area = 0;
  let volume = 0;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [3 * t[i], 3 * t[i + 1], 3 * t[i + 2]];
    const u = [v[b] - v[a], v[b + 1] - v[a + 1], v[b + 2] - v[a + 2]];
    const w = [v[c] - v[a], v[c + 1] - v[a + 1], v[c + 2] - v[a + 2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    area += 0.5 * Math.hypot(n[0], n[1], n[2]);
    // (a · (b × c)) / 6 for the tetrahedron to the origin.
    volume +=
      (v[a] * (v[b + 1] * v[c + 2] - v[b + 2] * v[c + 1]) -
        v[a + 1] * (v[b] * v[c + 2] - v[b + 2] * v[c]) +
        v[a + 2] * (v[b] * v[c + 1] - v[b + 1] * v[c])) /
      6;
  }
  return { area, volume };
}

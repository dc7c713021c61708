// The mesh readers on files another tool wrote: Blender's plane, cube, UV sphere and twisted
// subdivided plate as Blender's OBJ, STL (ASCII, binary) and glTF (.glb, .gltf) exporters
// write them (tests/fixtures/blender/, made by scripts/make-foreign-meshes.py; Blender is not
// needed here). Each file reads to Blender's triangle count, its bounding box in the file's
// own axes and units, Blender's area and volume, and a closed mesh is closed; turned to body
// axes (the STL's z up, the millimetre files scaled), every format of a shape is the same box.
import { describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../web/core/core.js';
import { readMeshFile } from '../../web/engine/mesh-import.js';
import { parseGlb, parseGltf, parseStl } from '../../web/engine/mesh-parsers.js';
import { parseObj } from '../../web/engine/obj-mesh.js';
import type { BlenderFile } from '../support/blender-meshes.js';
import { areaAndVolume, blenderBytes, blenderFiles, boundsOf } from '../support/blender-meshes.js';

/** What each exporter's numbers carry: OBJ and ASCII STL 6 decimals, the rest float32. */
const tolerance = (f: BlenderFile, x: number) => 2e-6 * f.units_per_metre + 2e-7 * Math.abs(x);

/** The file's own parser, before welding and checks. */
function parsed(f: BlenderFile): TriangleMesh {
  const bytes = blenderBytes(f.file);
  if (f.format === 'obj') return parseObj(new TextDecoder().decode(bytes));
  if (f.format.startsWith('stl')) return parseStl(bytes);
  if (f.format === 'glb') return parseGlb(bytes);
  return parseGltf(new TextDecoder().decode(bytes));
}

/** Body axes (y up) in metres, as the import turns a file (mesh-import.ts importDesign). */
function bodyBox(f: BlenderFile, box: { min: number[]; max: number[] }) {
  const s = 1 / f.units_per_metre;
  const turn = (p: number[]) => (f.up_axis === 'z' ? [p[0], p[2], -p[1]] : p).map((x) => x * s);
  const [a, b] = [turn(box.min), turn(box.max)];
  return { min: a.map((x, i) => Math.min(x, b[i])), max: a.map((x, i) => Math.max(x, b[i])) };
}

describe('meshes Blender exported', () => {
  it('are every format of every primitive, small files', () => {
    const formats = new Set(blenderFiles.map((f) => f.format));
    expect([...formats].sort()).toEqual(['glb', 'gltf', 'obj', 'stl-ascii', 'stl-binary']);
    const shapes = new Set(blenderFiles.map((f) => f.shape));
    expect([...shapes].sort()).toEqual(['cube', 'plane', 'twisted-plate', 'uv-sphere']);
    for (const f of blenderFiles) expect(blenderBytes(f.file).length, f.file).toBeLessThan(40_000);
  });

  describe.each(blenderFiles.map((f) => [f.file, f] as const))('%s', (_, f) => {
    it('reads to Blender’s triangles, box, area and volume', () => {
      const raw = parsed(f);
      expect(raw.triangles.length / 3).toBe(f.triangles);
      const box = boundsOf(raw.vertices);
      for (let i = 0; i < 3; i++) {
        expect(Math.abs(box.min[i] - f.min[i]), `min[${i}]`).toBeLessThanOrEqual(
          tolerance(f, f.min[i]),
        );
        expect(Math.abs(box.max[i] - f.max[i]), `max[${i}]`).toBeLessThanOrEqual(
          tolerance(f, f.max[i]),
        );
      }
      const { area, volume } = areaAndVolume(raw);
      const units2 = f.units_per_metre ** 2;
      expect(Math.abs(area / units2 - f.area_m2) / f.area_m2).toBeLessThan(1e-4);
      if (f.closed) expect(Math.abs(volume - f.volume_m3) / f.volume_m3).toBeLessThan(1e-4);
    });

    it('passes the import’s checks: welded, closed where Blender’s mesh is', () => {
      const read = readMeshFile(f.file, blenderBytes(f.file));
      expect(read.format).toBe(f.format.replace(/-.*/, ''));
      expect(read.mesh.triangles.length / 3).toBe(f.triangles);
      expect(read.closed).toBe(f.closed);
      expect(read.nonManifoldEdges).toBe(0);
      if (!f.closed) expect(read.openEdges).toBeGreaterThan(0);
      // Welded: an exporter's split vertices (per face normal, per UV seam) are one again.
      if (f.shape === 'cube') expect(read.mesh.vertices.length / 3).toBe(8);
      if (f.shape === 'plane') expect(read.mesh.vertices.length / 3).toBe(4);
      expect(read.notes).toEqual([]);
    });
  });

  it('turned to body axes in metres, every file of a shape is the same box', () => {
    for (const shape of ['plane', 'cube', 'uv-sphere', 'twisted-plate']) {
      const files = blenderFiles.filter((f) => f.shape === shape);
      const boxes = files.map((f) => bodyBox(f, boundsOf(parsed(f).vertices)));
      for (const box of boxes.slice(1)) {
        for (let i = 0; i < 3; i++) {
          expect(Math.abs(box.min[i] - boxes[0].min[i])).toBeLessThan(3e-6);
          expect(Math.abs(box.max[i] - boxes[0].max[i])).toBeLessThan(3e-6);
        }
      }
      // Blender's world is z up: its flat plane lies level (y extent 0) in body axes.
      if (shape === 'plane') expect(boxes[0].max[1] - boxes[0].min[1]).toBeLessThan(1e-6);
    }
  });
});

// Designs made of files another tool wrote (Blender's exports, tests/fixtures/blender/): each
// imports with its up axis and units to a valid design whose mass is Blender's area × the
// areal density (open meshes) or Blender's volume × the density (closed ones), whose body
// mesh is Blender's box turned to y up; every format of a shape gives the same body; and
// `hedgehog import` makes a design that falls from each format, refusing a millimetre file
// read as metres with the scale it needs.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { designToJson } from '../../web/design/serialize.js';
import type { Design } from '../../web/design/types.js';
import { parseDesignText } from '../../web/design/validate.js';
import {
  DEFAULT_AREAL_DENSITY,
  DEFAULT_DENSITY,
  importMeshFile,
  meshFromData,
} from '../../web/engine/mesh-import.js';
import type { BlenderFile } from '../support/blender-meshes.js';
import { blenderBytes, blenderFiles, boundsOf } from '../support/blender-meshes.js';
import { cliSandbox } from './cli-runner.js';

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

const optionsOf = (f: BlenderFile) => ({ upAxis: f.up_axis, scale: 1 / f.units_per_metre });

/** Blender's box (file axes and units) as body axes in metres: its size along x, y, z. */
function bodySize(f: BlenderFile): number[] {
  const size = [0, 1, 2].map((i) => (f.max[i] - f.min[i]) / f.units_per_metre);
  return f.up_axis === 'z' ? [size[0], size[2], size[1]] : size;
}

const relative = (a: number, b: number) => Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);

describe('designs of meshes Blender exported', () => {
  const designs = new Map<string, Design>();

  it.each(blenderFiles.map((f) => [f.file, f] as const))(
    '%s: a valid design of Blender’s mass and box',
    (_, f) => {
      const { design, mesh, notes } = importMeshFile(
        core,
        f.file,
        blenderBytes(f.file),
        optionsOf(f),
      );
      // What a design file holds reads back as a valid design.
      const back = parseDesignText(designToJson(design));
      expect(back.body.mesh).toBe(f.file);
      expect(back.body.meshData).toEqual(design.body.meshData);
      const mass = f.closed ? DEFAULT_DENSITY * f.volume_m3 : DEFAULT_AREAL_DENSITY * f.area_m2;
      expect(relative(design.body.mass, mass)).toBeLessThan(1e-4);
      expect(notes.join(' ')).toMatch(f.closed ? /closed solid/ : /thin shell.*open/);
      const box = boundsOf(mesh.vertices);
      bodySize(f).forEach((size, i) =>
        expect(Math.abs(box.max[i] - box.min[i] - size), `size[${i}]`).toBeLessThan(3e-6),
      );
      expect(mesh.triangles.length / 3).toBe(f.triangles);
      designs.set(f.file, design);
    },
  );

  it('every format of a shape gives the same mass and inertia', () => {
    for (const shape of ['plane', 'cube', 'uv-sphere', 'twisted-plate']) {
      const same = blenderFiles.filter((f) => f.shape === shape).map((f) => designs.get(f.file)!);
      expect(same.length).toBeGreaterThanOrEqual(5);
      const [first, ...rest] = same;
      const scale = Math.max(...first.body.inertia.flat().map(Math.abs));
      for (const d of rest) {
        // OBJ and ASCII STL carry 6 decimals: ~1e-5 of a 6 cm plane's size.
        expect(relative(d.body.mass, first.body.mass)).toBeLessThan(1e-4);
        d.body.inertia
          .flat()
          .forEach((x, k) =>
            expect(Math.abs(x - first.body.inertia.flat()[k]) / scale).toBeLessThan(1e-4),
          );
      }
    }
    // Blender's plane lies level: its body has no thickness along y, the most inertia about y.
    const plane = designs.get('plane.glb')!.body.inertia;
    expect(plane[1][1]).toBeCloseTo(plane[0][0] + plane[2][2], 12);
  });
});

describe('hedgehog import of Blender’s files', () => {
  const { file, hedgehog } = cliSandbox('hedgehog-cli-foreign-');
  const copy = (name: string) => {
    writeFileSync(file(name), blenderBytes(name));
    return file(name);
  };

  it.each([
    ['cube.obj', ''],
    ['uv-sphere.glb', ''],
    ['plane.gltf', ''],
    ['twisted-plate-ascii.stl', '--up z'],
    ['cube-binary.stl', '--up z'],
    ['twisted-plate-mm.stl', '--up z --scale 0.001'],
  ])('%s %s: a design that falls', (name, options) => {
    const f = blenderFiles.find((x) => x.file === name)!;
    const out = file(`${name}.json`);
    const run = hedgehog('import', copy(name), ...options.split(' ').filter(Boolean), '-o', out);
    expect(run.status, run.stderr).toBe(0);
    const design = parseDesignText(readFileSync(out, 'utf8'));
    const mass = f.closed ? DEFAULT_DENSITY * f.volume_m3 : DEFAULT_AREAL_DENSITY * f.area_m2;
    expect(relative(design.body.mass, mass)).toBeLessThan(1e-4);
    const box = boundsOf(meshFromData(design.body.meshData).vertices);
    bodySize(f).forEach((size, i) =>
      expect(Math.abs(box.max[i] - box.min[i] - size)).toBeLessThan(3e-6),
    );
    const fall = hedgehog('simulate', out);
    expect(fall.status, fall.stderr).toBe(0);
    expect(JSON.parse(fall.stdout).end).toBe('ground');
  });

  it('a millimetre file read as metres: exit 2, the scale it needs, nothing written', () => {
    const out = file('mm.json');
    const run = hedgehog('import', copy('twisted-plate-mm.obj'), '-o', out);
    expect(run.status).toBe(2);
    expect(run.stderr).toMatch(
      /twisted-plate-mm\.obj: the object is 120 m across.*×0\.001 if the file is in millimetres/,
    );
    expect(existsSync(out)).toBe(false);
  });
});

// Mesh import with the WebAssembly core: an imported cube and plate get the mass and inertia of
// their geometry and fall; a refused file (empty, non-manifold as a solid, degenerate, garbage,
// wrong extension, 1 M triangles) gives a message and leaves the session's design and history
// exactly as they were; the mesh travels in design files and .glb exports. (How fast a refusal
// comes is a figure of `hedgehog bench`, web/cli/mesh-bench.ts.)
import { deflateSync } from 'fflate';
import { validateBytes } from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { designToJson } from '../../web/design/serialize.js';
import { parseDesignText } from '../../web/design/validate.js';
import { bodyMesh } from '../../web/engine/body-mesh.js';
import {
  importMeshFile,
  inertiaBox,
  MeshError,
  symmetricEigen,
} from '../../web/engine/mesh-import.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { simulateDesign } from '../../web/engine/simulation.js';
import { toBase64Url } from '../../web/share/base64url.js';
import { motionToGlb } from '../../web/share/gltf-export.js';
import { decodeLink, encodeLink } from '../../web/share/link.js';
import { DesignSession } from '../../web/worker/design-session.js';
import { cube, hugeBinaryStl, plate, toBinaryStl, toObj } from '../support/mesh-files.js';

const text = (s: string) => new TextEncoder().encode(s);

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

describe('an imported mesh', () => {
  it('a closed cube is a solid with the mass and inertia of a box', () => {
    const side = 0.1;
    const { design, mesh, notes } = importMeshFile(
      core,
      'box.stl',
      toBinaryStl(cube(side, [1, 2, 3])),
      { density: 30 },
    );
    // STL stores float32: the corners at (1, 2, 3) ± 5 cm are off by ~1e−7 relative.
    const mass = 30 * side ** 3;
    expect(Math.abs(design.body.mass - mass) / mass).toBeLessThan(1e-5);
    const moment = (mass * 2 * side * side) / 12;
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const error = Math.abs(design.body.inertia[i][j] - (i === j ? moment : 0)) / moment;
        expect(error).toBeLessThan(1e-4);
      }
    }
    // Centred on its centre of mass.
    const centre = [0, 1, 2].map(
      (k) => mesh.vertices.filter((_, i) => i % 3 === k).reduce((a, b) => a + b) / 8,
    );
    for (const c of centre) expect(Math.abs(c)).toBeLessThan(1e-12);
    expect(design.body.mesh).toBe('box.stl');
    expect(design.history).toEqual([]);
    expect(notes.join(' ')).toMatch(/solid of 30 kg\/m³/);
    const fall = simulateDesign(core, design, { contactVertices: mesh.vertices });
    expect(fall.end).toBe('ground');
    expect(fall.frames[fall.frames.length - 1].position[1]).toBeLessThan(
      design.initial.position[1],
    );
  });

  it('an open plate is a thin shell of 0.15 kg/m², scaled on request, and falls', () => {
    const { design, mesh } = importMeshFile(core, 'plate.obj', text(toObj(plate(60, 6))), {
      scale: 0.001,
    });
    const area = 0.06 * 0.06;
    expect(design.body.mass).toBeCloseTo(0.15 * area, 12);
    const [[ixx], [, iyy], [, , izz]] = design.body.inertia;
    expect(iyy).toBeCloseTo(ixx + izz, 14); // a flat plate in the xz plane
    expect(ixx).toBeCloseTo((design.body.mass * 0.06 ** 2) / 12, 12);
    const fall = simulateDesign(core, design, { contactVertices: mesh.vertices });
    expect(fall.end).not.toBe('diverged');
    const last = fall.frames[fall.frames.length - 1];
    expect(last.position[1]).toBeLessThan(design.initial.position[1] - 1);
    // Slower than free fall: the plate's drag works.
    expect(Math.abs(last.velocity[1])).toBeLessThan(5);
  });

  it('travels in the design file: meshData reads back; contact and .glb use it', async () => {
    const { design, mesh } = importMeshFile(core, 'box.stl', toBinaryStl(cube(0.2)));
    const back = parseDesignText(designToJson(design));
    expect(back.body.meshData).toEqual(design.body.meshData);
    const drawn = await bodyMesh(core, publicAssets, back);
    expect(Array.from(drawn!.vertices)).toEqual(Array.from(mesh.vertices));
    expect(Array.from((await contactVertices(core, publicAssets, back))!)).toEqual(
      Array.from(mesh.vertices),
    );
    const trajectory = simulateDesign(core, { ...back, sim: { ...back.sim, duration: 0.5 } });
    const glb = motionToGlb(drawn, trajectory, { name: back.name });
    expect((await validateBytes(glb)).issues.numErrors).toBe(0);
  });

  it('a link leaves the mesh out; opened without it, a box of the same inertia stands in', async () => {
    const { design } = importMeshFile(core, 'plate.obj', text(toObj(plate())));
    const link = encodeLink(design);
    const result = decodeLink(link);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.content.design.body.meshData).toBeUndefined();
    expect(result.content.design.body.mesh).toBe('plate.obj');
    // A hand-made link with a mesh in it is refused.
    const payload = JSON.stringify({
      design: { body: { mesh: 'x.obj', meshData: {} } },
      history: [],
    });
    const hostile = 'h1.' + toBase64Url(deflateSync(new TextEncoder().encode(payload)));
    const refused = decodeLink(hostile);
    expect(refused.ok).toBe(false);
    if (!refused.ok) expect(refused.message).toMatch(/meshData/);
    const session = new DesignSession(core, publicAssets);
    const loaded = await session.openDesign(result.content.design);
    expect(loaded.notes?.join(' ')).toMatch(/box of the same mass and inertia/);
    expect(loaded.mesh?.triangles.length).toBe(36);
    // The box's inertia (uniform density) equals the body's.
    const box = inertiaBox(design.body.mass, design.body.inertia);
    const props = core.massProperties(box, 'solid', 1);
    const k = design.body.mass / props.mass;
    const { values } = symmetricEigen(design.body.inertia);
    const boxValues = symmetricEigen(props.inertia.map((r) => r.map((x) => x * k))).values;
    const sorted = (v: number[]) => [...v].sort((a, b) => a - b);
    sorted(boxValues).forEach((v, i) => {
      // The thin side is widened to 2% of the longest, so allow for that.
      expect(Math.abs(v - sorted(values)[i]) / Math.max(...values)).toBeLessThan(2e-3);
    });
  });
});

describe('refused meshes leave the design untouched', () => {
  const garbage = new Uint8Array(20_000).map((_, i) => (i * 7919 + 13) % 256);
  const nonManifold = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n';
  const cases: [string, string, Uint8Array, object, RegExp][] = [
    ['empty', 'empty.obj', text(''), {}, /empty/],
    ['no faces', 'points.obj', text('v 0 0 0\nv 1 0 0\n'), {}, /no faces/],
    ['degenerate', 'flat.obj', text('v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n'), {}, /degenerate/],
    [
      'non-manifold as a solid',
      'fin.obj',
      text(nonManifold),
      { material: 'solid' },
      /non-manifold/,
    ],
    ['garbage', 'garbage.stl', garbage, {}, /garbage\.stl: /],
    ['garbage as OBJ', 'garbage.obj', garbage, {}, /binary data/],
    ['wrong extension', 'box.ply', toBinaryStl(cube()), {}, /\.ply files are not read/],
    ['mislabelled', 'box.obj', toBinaryStl(cube()), {}, /rename it to \.stl/],
    ['too large', 'big.stl', toBinaryStl(cube(500)), {}, /scale option.*×0\.001/],
    ['too small', 'dust.stl', toBinaryStl(cube(1e-5)), {}, /scale option/],
    ['1 M triangles', 'huge.stl', hugeBinaryStl(1_000_000), {}, /simplify the mesh/],
  ];

  let session: DesignSession;
  beforeAll(async () => {
    session = new DesignSession(core, publicAssets);
    await session.loadPreset('leaf');
    session.applyEdit({ field: 'force', op: 'scale', indices: [1, 2, 3], factor: 1.5 }, false);
  });

  it.each(cases)('%s: a message, and nothing else changes', (_, name, bytes, options, message) => {
    const before = session.getDesign(true);
    let error: unknown;
    try {
      session.inspectMesh(name, bytes);
      session.importMesh(name, bytes, options);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(MeshError);
    expect((error as Error).message).toMatch(message);
    expect(session.getDesign(true)).toEqual(before);
  });

  it('the 1 M-triangle binary STL is refused from its header, its triangles unread', () => {
    // Its triangles are all zeros: read, they would be refused as degenerate instead.
    const huge = hugeBinaryStl(1_000_000);
    expect(() => session.inspectMesh('huge.stl', huge)).toThrow(/1,000,000 triangles.*simplify/);
    const read = hugeBinaryStl(1_000);
    expect(() => session.inspectMesh('zeros.stl', read)).toThrow(/degenerate/);
  });

  it('a good import replaces the design, history empty', () => {
    const loaded = session.importMesh('box.stl', toBinaryStl(cube()), {});
    expect(loaded.snapshot.history.entries).toEqual([]);
    expect(loaded.snapshot.name).toBe('box');
    expect(loaded.mesh?.triangles.length).toBe(36);
    expect(loaded.snapshot.trajectory.end).toBe('ground');
  });
});

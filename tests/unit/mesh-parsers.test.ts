// The mesh file parsers: every format gives the same triangles, STL's unshared vertices are
// welded, glTF node transforms are applied, and bad bytes give a MeshError, never anything else.
import { describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../web/core/core.js';
import { MAX_IMPORT_TRIANGLES, readMeshFile } from '../../web/engine/mesh-import.js';
import {
  isBinaryStl,
  parseGlb,
  parseGltf,
  parseStl,
  weldVertices,
} from '../../web/engine/mesh-parsers.js';
import { MeshError, parseObj } from '../../web/engine/obj-mesh.js';
import {
  cube,
  hugeBinaryStl,
  plate,
  toAsciiStl,
  toBinaryStl,
  toGlb,
  toGltf,
  toObj,
} from '../support/mesh-files.js';

const text = (s: string) => new TextEncoder().encode(s);

/** The triangles as sorted lists of corner coordinates (independent of vertex numbering). */
function corners(mesh: TriangleMesh): string[] {
  const out: string[] = [];
  for (let t = 0; t < mesh.triangles.length; t += 3) {
    const c = [0, 1, 2].map((k) => {
      const v = mesh.triangles[t + k];
      return Array.from(mesh.vertices.subarray(3 * v, 3 * v + 3), (x) => x.toFixed(6)).join(',');
    });
    out.push(c.join(' | '));
  }
  return out.sort();
}

describe('mesh parsers', () => {
  const box = cube(0.1);
  const reference = corners(parseObj(toObj(box)));

  it('reads OBJ, ASCII and binary STL, .gltf and .glb to the same triangles', () => {
    expect(reference).toHaveLength(12);
    expect(corners(parseStl(text(toAsciiStl(box))))).toEqual(reference);
    expect(corners(parseStl(toBinaryStl(box)))).toEqual(reference);
    expect(corners(parseGltf(toGltf(box)))).toEqual(reference);
    expect(corners(parseGlb(toGlb(box)))).toEqual(reference);
  });

  it('detects a binary STL by its size even when its header starts with "solid"', () => {
    const bytes = toBinaryStl(box, 'solid but binary');
    expect(isBinaryStl(bytes)).toBe(true);
    expect(corners(parseStl(bytes))).toEqual(reference);
  });

  it('welds the unshared vertices of an STL by exact position', () => {
    const soup = parseStl(toBinaryStl(box));
    expect(soup.vertices.length / 3).toBe(36);
    const welded = weldVertices(soup);
    expect(welded.vertices.length / 3).toBe(8);
    expect(welded.triangles).toHaveLength(36);
    expect(corners(welded)).toEqual(reference);
    // −0 and 0 are the same position.
    const signed = weldVertices({
      vertices: Float64Array.from([0, 0, 0, -0, 0, 0, 1, 0, 0]),
      triangles: Int32Array.from([0, 1, 2]),
    });
    expect(signed.vertices.length / 3).toBe(2);
  });

  it('applies glTF node transforms (parent scale, child translation)', () => {
    const moved = parseGlb(toGlb(box, [1, 2, 3], 2));
    const min = [0, 1, 2].map((i) => Math.min(...moved.vertices.filter((_, k) => k % 3 === i)));
    expect(min.map((x) => +x.toFixed(6))).toEqual([1.9, 3.9, 5.9]);
  });

  it('refuses external glTF buffers, with a message', () => {
    const json = JSON.parse(toGltf(box));
    json.buffers[0].uri = 'mesh.bin';
    expect(() => parseGltf(JSON.stringify(json))).toThrow(/external file/);
  });

  it('gives MeshError for garbage in every format', () => {
    const garbage = new Uint8Array(1000).map((_, i) => (i * 7919) % 251);
    const cases: (() => unknown)[] = [
      () => parseObj('v 1 2\nf 1 2 3'),
      () => parseObj('hello world'),
      () => parseStl(garbage),
      () => parseStl(text('solid x\nfacet normal 0 0 0\nouter loop\nvertex 1 2 3\n')),
      () => parseStl(text('solid x\n  vertex nan 0 0\n')),
      () => parseStl(toBinaryStl(box).subarray(0, 300)),
      () => parseGlb(garbage),
      () => parseGlb(toGlb(box).subarray(0, 100)),
      () => parseGltf('{"asset": {"version": "1.0"}}'),
      () => parseGltf('not json'),
      () => parseGltf('{"asset": {"version": "2.0"}, "meshes": []}'),
    ];
    for (const run of cases) expect(run).toThrow(MeshError);
  });

  it('refuses more triangles than the limit from the STL header, before reading them', () => {
    // Every triangle's bytes are 0xFF (NaN coordinates): a parser that read them before
    // checking the count would refuse the mesh for its NaNs, not for its size.
    const huge = hugeBinaryStl(1_000_000);
    huge.fill(0xff, 84);
    expect(() => parseStl(huge, MAX_IMPORT_TRIANGLES)).toThrow(/simplify the mesh/);
  });
});

describe('readMeshFile: the checks before anything is computed', () => {
  it('accepts a closed cube as closed and an open plate as open', () => {
    const closed = readMeshFile('box.stl', toBinaryStl(cube()));
    expect(closed.closed).toBe(true);
    expect(closed.mesh.vertices.length / 3).toBe(8);
    const open = readMeshFile('plate.obj', text(toObj(plate())));
    expect(open.closed).toBe(false);
    expect(open.openEdges).toBe(16);
  });

  it('drops zero-area triangles with a note; refuses an all-degenerate mesh', () => {
    const box = cube();
    box.triangles.push(0, 0, 1, 0, 1, 1);
    const read = readMeshFile('box.obj', text(toObj(box)));
    expect(read.mesh.triangles.length / 3).toBe(12);
    expect(read.notes.join()).toMatch(/2 zero-area triangles dropped/);
    const flat = 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 3 2\n';
    expect(() => readMeshFile('line.obj', text(flat))).toThrow(/degenerate/);
  });

  it('notes non-manifold edges (read as a thin shell)', () => {
    const fin = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n';
    const read = readMeshFile('fin.obj', text(fin));
    expect(read.closed).toBe(false);
    expect(read.nonManifoldEdges).toBe(1);
    expect(read.notes.join()).toMatch(/non-manifold/);
  });

  it('refuses wrong extensions, mislabelled and empty files with a message', () => {
    const stl = toBinaryStl(cube());
    expect(() => readMeshFile('box.ply', stl)).toThrow(/\.ply files are not read/);
    expect(() => readMeshFile('box', stl)).toThrow(/without an extension/);
    expect(() => readMeshFile('box.obj', stl)).toThrow(/binary STL|STL file.*rename it to \.stl/);
    expect(() => readMeshFile('box.glb', stl)).toThrow(/rename it to \.stl/);
    expect(() => readMeshFile('box.stl', toGlb(cube()))).toThrow(/rename it to \.glb/);
    expect(() => readMeshFile('box.stl', new Uint8Array(0))).toThrow(/empty/);
    expect(() => readMeshFile('empty.obj', text('# nothing\n'))).toThrow(/no faces/);
    expect(() => readMeshFile('nan.obj', text('v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'))).toThrow(
      MeshError,
    );
  });

  it('gives a MeshError naming the file for garbage bytes under every extension', () => {
    const garbage = new Uint8Array(5000).map((_, i) => (i * 7919 + 13) % 256);
    for (const name of ['g.obj', 'g.stl', 'g.glb', 'g.gltf']) {
      expect(() => readMeshFile(name, garbage)).toThrow(MeshError);
      expect(() => readMeshFile(name, garbage)).toThrow(new RegExp(`^${name}: `));
    }
  });

  it('gives link-safe file names', () => {
    const read = readMeshFile('C:\\models\\<my> teapot!.obj', text(toObj(cube())));
    expect(read.fileName).toBe('_my_ teapot_.obj');
    expect(readMeshFile('.obj', text(toObj(cube()))).fileName).toBe('mesh.obj');
  });
});

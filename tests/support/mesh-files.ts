// Small mesh files written in memory for the import tests: a cube (closed), a plate (open) and
// the same triangles as OBJ, ASCII and binary STL, .gltf (embedded base64) and .glb.

export interface Soup {
  vertices: number[];
  triangles: number[];
}

/** A cube of side `s` centred at `c`, outward wound, 8 shared vertices, 12 triangles. */
export function cube(s = 0.1, c: [number, number, number] = [0, 0, 0]): Soup {
  const h = s / 2;
  const vertices: number[] = [];
  for (let i = 0; i < 8; i++) {
    vertices.push(c[0] + (i & 1 ? h : -h), c[1] + (i & 2 ? h : -h), c[2] + (i & 4 ? h : -h));
  }
  const faces = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
  ];
  const triangles = faces.flatMap(([a, b, cc, d]) => [a, b, cc, a, cc, d]);
  return { vertices, triangles };
}

/** A flat n × n grid plate of side `s` in the xz plane (y = 0): open, 2 n² triangles. */
export function plate(s = 0.06, n = 4): Soup {
  const vertices: number[] = [];
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) vertices.push((i / n - 0.5) * s, 0, (j / n - 0.5) * s);
  }
  const triangles: number[] = [];
  const id = (i: number, j: number) => j * (n + 1) + i;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      triangles.push(
        id(i, j),
        id(i, j + 1),
        id(i + 1, j),
        id(i + 1, j),
        id(i, j + 1),
        id(i + 1, j + 1),
      );
    }
  }
  return { vertices, triangles };
}

export function toObj(mesh: Soup): string {
  const lines: string[] = ['# test mesh'];
  for (let i = 0; i < mesh.vertices.length; i += 3)
    lines.push(`v ${mesh.vertices.slice(i, i + 3).join(' ')}`);
  for (let i = 0; i < mesh.triangles.length; i += 3) {
    lines.push(
      `f ${mesh.triangles
        .slice(i, i + 3)
        .map((k) => k + 1)
        .join(' ')}`,
    );
  }
  return lines.join('\n') + '\n';
}

function corner(mesh: Soup, t: number, k: number): number[] {
  const v = mesh.triangles[3 * t + k];
  return mesh.vertices.slice(3 * v, 3 * v + 3);
}

export function toAsciiStl(mesh: Soup): string {
  const lines = ['solid test'];
  for (let t = 0; t < mesh.triangles.length / 3; t++) {
    lines.push('  facet normal 0 0 0', '    outer loop');
    for (let k = 0; k < 3; k++) lines.push(`      vertex ${corner(mesh, t, k).join(' ')}`);
    lines.push('    endloop', '  endfacet');
  }
  lines.push('endsolid test');
  return lines.join('\n') + '\n';
}

export function toBinaryStl(mesh: Soup, header = 'binary test'): Uint8Array {
  const count = mesh.triangles.length / 3;
  const bytes = new Uint8Array(84 + 50 * count);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < Math.min(80, header.length); i++) bytes[i] = header.charCodeAt(i);
  view.setUint32(80, count, true);
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) {
      corner(mesh, t, k).forEach((x, j) =>
        view.setFloat32(84 + 50 * t + 12 + 12 * k + 4 * j, x, true),
      );
    }
  }
  return bytes;
}

/** A binary STL header claiming `count` triangles with all of them present (zeros). */
export function hugeBinaryStl(count: number): Uint8Array {
  const bytes = new Uint8Array(84 + 50 * count);
  new DataView(bytes.buffer).setUint32(80, count, true);
  return bytes;
}

interface GltfParts {
  json: Record<string, unknown>;
  bin: Uint8Array;
}

/**
 * One mesh, one primitive (float positions, uint16 indices), on a node with `translation`
 * as a child of a node scaled by `scale`.
 */
function gltfParts(mesh: Soup, translation: number[], scale: number): GltfParts {
  const positions = Float32Array.from(mesh.vertices);
  const indices = Uint16Array.from(mesh.triangles);
  const indexBytes = indices.byteLength + ((4 - (indices.byteLength % 4)) % 4);
  const bin = new Uint8Array(positions.byteLength + indexBytes);
  bin.set(new Uint8Array(positions.buffer), 0);
  bin.set(new Uint8Array(indices.buffer), positions.byteLength);
  const json = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [
      { scale: [scale, scale, scale], children: [1] },
      { mesh: 0, translation },
    ],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, mode: 4 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: positions.length / 3, type: 'VEC3' },
      { bufferView: 1, componentType: 5123, count: indices.length, type: 'SCALAR' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: positions.byteLength },
      { buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength },
    ],
    buffers: [{ byteLength: bin.length }] as Record<string, unknown>[],
  };
  return { json, bin };
}

export function toGltf(mesh: Soup, translation = [0, 0, 0], scale = 1): string {
  const { json, bin } = gltfParts(mesh, translation, scale);
  const buffers = json.buffers as Record<string, unknown>[];
  buffers[0].uri = `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}`;
  return JSON.stringify(json);
}

export function toGlb(mesh: Soup, translation = [0, 0, 0], scale = 1): Uint8Array {
  const { json, bin } = gltfParts(mesh, translation, scale);
  let text = JSON.stringify(json);
  while (text.length % 4) text += ' ';
  const jsonBytes = new TextEncoder().encode(text);
  const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.length, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  const at = 20 + jsonBytes.length;
  view.setUint32(at, bin.length, true);
  view.setUint32(at + 4, 0x004e4942, true);
  out.set(bin, at + 8);
  return out;
}

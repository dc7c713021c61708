// Mesh files to triangle meshes (pure TypeScript, no DOM): STL (ASCII and binary) and glTF 2.0
// (.glb, and .gltf with embedded base64 buffers), plus the welding of duplicate vertices by
// exact position. Each parser refuses more than `maxTriangles` triangles as early as it can
// (a binary STL from its header, a glTF from its accessors' counts) and throws MeshError with
// a message for a person on anything it cannot read. OBJ is in obj-mesh.ts.
import type { TriangleMesh } from '../core/core.js';
import { MeshError } from './obj-mesh.js';

/** Refusal text for a mesh over the triangle limit. */
export function tooManyTriangles(count: number | string, limit: number): MeshError {
  return new MeshError(
    `the mesh has ${count} triangles, more than the ${limit.toLocaleString('en')} ` +
      'Hedgehog can sample: simplify the mesh (for example with Blender’s Decimate modifier)',
  );
}

// ---------------------------------------------------------------------------------- STL

/** True where the bytes are a binary STL by their size: 84 + 50 · (the header's count). */
export function isBinaryStl(bytes: Uint8Array): boolean {
  if (bytes.length < 84) return false;
  const count = new DataView(bytes.buffer, bytes.byteOffset, bytes.length).getUint32(80, true);
  return bytes.length === 84 + 50 * count;
}

/** The first non-blank characters of the bytes, lower case (for sniffing text formats). */
export function leadingText(bytes: Uint8Array, length = 64): string {
  let start = 0;
  while (start < bytes.length && start < 4096 && /\s/.test(String.fromCharCode(bytes[start]))) {
    start += 1;
  }
  let text = '';
  for (let i = start; i < Math.min(bytes.length, start + length); i++) {
    text += String.fromCharCode(bytes[i]);
  }
  return text.toLowerCase();
}

/** An STL file, ASCII or binary (binary where the size is 84 + 50 · count). */
export function parseStl(bytes: Uint8Array, maxTriangles = Infinity): TriangleMesh {
  if (isBinaryStl(bytes)) return parseBinaryStl(bytes, maxTriangles);
  if (leadingText(bytes, 5) === 'solid') {
    return parseAsciiStl(new TextDecoder().decode(bytes), maxTriangles);
  }
  if (bytes.length > 84) {
    const count = new DataView(bytes.buffer, bytes.byteOffset, bytes.length).getUint32(80, true);
    if (count > 0 && bytes.length < 84 + 50 * count) {
      throw new MeshError(
        `STL: a binary STL of ${count} triangles needs ${84 + 50 * count} bytes, ` +
          `the file has ${bytes.length} (cut short, or not an STL file)`,
      );
    }
  }
  throw new MeshError('STL: neither a binary STL (84 + 50 bytes a triangle) nor ASCII ("solid")');
}

function parseBinaryStl(bytes: Uint8Array, maxTriangles: number): TriangleMesh {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  const count = view.getUint32(80, true);
  if (count > maxTriangles) throw tooManyTriangles(count.toLocaleString('en'), maxTriangles);
  const vertices = new Float64Array(count * 9);
  const triangles = new Int32Array(count * 3);
  for (let t = 0; t < count; t++) {
    const base = 84 + 50 * t + 12; // after the facet normal
    for (let k = 0; k < 9; k++) vertices[9 * t + k] = view.getFloat32(base + 4 * k, true);
    triangles[3 * t] = 3 * t;
    triangles[3 * t + 1] = 3 * t + 1;
    triangles[3 * t + 2] = 3 * t + 2;
  }
  return { vertices, triangles };
}

function parseAsciiStl(text: string, maxTriangles: number): TriangleMesh {
  const vertices: number[] = [];
  const triangles: number[] = [];
  let loop: number[] = [];
  let inLoop = false;
  let line = 0;
  let start = 0;
  while (start <= text.length) {
    let end = text.indexOf('\n', start);
    if (end < 0) end = text.length;
    line += 1;
    const parts = text.slice(start, end).trim().split(/\s+/);
    start = end + 1;
    const word = parts[0].toLowerCase();
    if (word === 'outer') {
      inLoop = true;
      loop = [];
    } else if (word === 'vertex') {
      if (!inLoop) throw new MeshError(`STL line ${line}: a vertex outside "outer loop"`);
      const xyz = parts.slice(1, 4).map(Number);
      if (parts.length < 4 || !xyz.every(Number.isFinite)) {
        throw new MeshError(`STL line ${line}: a vertex needs three finite coordinates`);
      }
      loop.push(vertices.length / 3);
      vertices.push(xyz[0], xyz[1], xyz[2]);
    } else if (word === 'endloop') {
      if (loop.length < 3) throw new MeshError(`STL line ${line}: a facet needs three vertices`);
      for (let k = 1; k + 1 < loop.length; k++) triangles.push(loop[0], loop[k], loop[k + 1]);
      if (triangles.length / 3 > maxTriangles) {
        throw tooManyTriangles(`over ${maxTriangles.toLocaleString('en')}`, maxTriangles);
      }
      inLoop = false;
    } else if (
      word !== '' &&
      word !== 'solid' &&
      word !== 'endsolid' &&
      word !== 'facet' &&
      word !== 'endfacet'
    ) {
      throw new MeshError(`STL line ${line}: unexpected "${parts[0].slice(0, 20)}"`);
    }
  }
  if (inLoop) throw new MeshError('STL: the file ends inside a facet (cut short?)');
  return { vertices: Float64Array.from(vertices), triangles: Int32Array.from(triangles) };
}

// ---------------------------------------------------------------------------------- glTF

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;
const TRIANGLES = 4;
const COMPONENT_SIZES: Record<number, number> = { 5121: 1, 5123: 2, 5125: 4, 5126: 4 };

/** True where the bytes start with the binary glTF magic. */
export function isGlb(bytes: Uint8Array): boolean {
  return (
    bytes.length >= 12 &&
    new DataView(bytes.buffer, bytes.byteOffset, bytes.length).getUint32(0, true) === GLB_MAGIC
  );
}

/** A binary glTF 2.0 file: its JSON chunk and its BIN chunk (the buffer 0 of the JSON). */
export function parseGlb(bytes: Uint8Array, maxTriangles = Infinity): TriangleMesh {
  if (!isGlb(bytes)) throw new MeshError('glTF: not a binary glTF file (no "glTF" magic)');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  const version = view.getUint32(4, true);
  if (version !== 2) throw new MeshError(`glTF: version ${version}, only glTF 2.0 is read`);
  const length = Math.min(view.getUint32(8, true), bytes.length);
  let offset = 12;
  let json: unknown = undefined;
  let bin: Uint8Array | null = null;
  while (offset + 8 <= length) {
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + 8;
    if (start + chunkLength > length) throw new MeshError('glTF: a chunk runs past the file end');
    const chunk = bytes.subarray(start, start + chunkLength);
    if (type === CHUNK_JSON && json === undefined) json = readJson(chunk);
    else if (type === CHUNK_BIN && bin === null) bin = chunk;
    offset = start + chunkLength + ((4 - (chunkLength % 4)) % 4);
  }
  if (json === undefined) throw new MeshError('glTF: the file has no JSON chunk');
  return gltfMesh(
    json,
    (index, buffer) => {
      if (index === 0 && buffer.uri === undefined) {
        if (!bin) throw new MeshError('glTF: buffer 0 refers to a BIN chunk the file lacks');
        return bin;
      }
      return embeddedBuffer(buffer, index);
    },
    maxTriangles,
  );
}

/** A .gltf JSON file whose buffers are embedded as base64 data URIs. */
export function parseGltf(text: string, maxTriangles = Infinity): TriangleMesh {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    throw new MeshError('glTF: the file is not JSON');
  }
  return gltfMesh(json, (index, buffer) => embeddedBuffer(buffer, index), maxTriangles);
}

function readJson(bytes: Uint8Array): unknown {
  try {
    return JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch {
    throw new MeshError('glTF: the JSON chunk is not valid JSON');
  }
}

interface GltfBuffer {
  uri?: unknown;
  byteLength?: unknown;
}

function embeddedBuffer(buffer: GltfBuffer, index: number): Uint8Array {
  const uri = buffer.uri;
  if (typeof uri !== 'string') throw new MeshError(`glTF: buffer ${index} has no data`);
  const match = /^data:[\w/.+-]*;base64,/.exec(uri);
  if (!match) {
    throw new MeshError(
      `glTF: buffer ${index} is an external file ("${uri.slice(0, 60)}"); only embedded ` +
        'buffers are read: export a .glb, or a .gltf with embedded buffers',
    );
  }
  const base64 = uri.slice(match[0].length);
  if (!/^[A-Za-z0-9+/]*={0,2}$/.test(base64)) {
    throw new MeshError(`glTF: buffer ${index} is not valid base64`);
  }
  const binary = atob(base64);
  const out = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) out[i] = binary.charCodeAt(i);
  return out;
}

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json =>
  typeof v === 'object' && v !== null && !Array.isArray(v);
const list = (v: unknown): unknown[] => (Array.isArray(v) ? v : []);

function indexInto<T>(array: unknown[], index: unknown, what: string): T {
  if (typeof index !== 'number' || !Number.isInteger(index) || index < 0 || index >= array.length) {
    throw new MeshError(`glTF: ${what} ${String(index)} does not exist`);
  }
  const item = array[index];
  if (!isObject(item)) throw new MeshError(`glTF: ${what} ${index} is not an object`);
  return item as T;
}

/** The column-major 4×4 matrix of a node (its matrix, or T · R · S). */
function nodeMatrix(node: Json): number[] {
  if (Array.isArray(node.matrix)) {
    const m = node.matrix.map(Number);
    if (m.length !== 16 || !m.every(Number.isFinite)) {
      throw new MeshError('glTF: a node matrix needs 16 finite numbers');
    }
    return m;
  }
  const vec = (v: unknown, fallback: number[]) => {
    if (v === undefined) return fallback;
    const a = list(v).map(Number);
    if (a.length !== fallback.length || !a.every(Number.isFinite)) {
      throw new MeshError('glTF: a node transform has a bad translation, rotation or scale');
    }
    return a;
  };
  const [tx, ty, tz] = vec(node.translation, [0, 0, 0]);
  const [x, y, z, w] = vec(node.rotation, [0, 0, 0, 1]);
  const [sx, sy, sz] = vec(node.scale, [1, 1, 1]);
  const r = [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
  const s = [sx, sy, sz];
  const m = new Array<number>(16).fill(0);
  for (let c = 0; c < 3; c++) for (let row = 0; row < 3; row++) m[4 * c + row] = r[row][c] * s[c];
  m[12] = tx;
  m[13] = ty;
  m[14] = tz;
  m[15] = 1;
  return m;
}

function multiply(a: number[], b: number[]): number[] {
  const out = new Array<number>(16).fill(0);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
  }
  return out;
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** The triangles of every TRIANGLES primitive of the scene's meshes, node transforms applied. */
function gltfMesh(
  json: unknown,
  bufferData: (index: number, buffer: GltfBuffer) => Uint8Array,
  maxTriangles: number,
): TriangleMesh {
  if (!isObject(json)) throw new MeshError('glTF: the JSON is not an object');
  const asset = json.asset;
  if (!isObject(asset) || typeof asset.version !== 'string' || !asset.version.startsWith('2.')) {
    throw new MeshError('glTF: not a glTF 2.0 asset (asset.version)');
  }
  const required = list(json.extensionsRequired).map(String);
  if (required.length > 0) {
    throw new MeshError(
      `glTF: the file needs extensions Hedgehog does not read (${required.join(', ')}); ` +
        'export it without compression',
    );
  }
  const meshes = list(json.meshes);
  const nodes = list(json.nodes);
  const accessors = list(json.accessors);
  const views = list(json.bufferViews);
  const buffers = list(json.buffers);

  // The (mesh, world matrix) pairs: every node of the default scene, depth first; without
  // scenes or nodes, every mesh untransformed.
  const instances: { mesh: Json; matrix: number[] }[] = [];
  const visit = (index: unknown, parent: number[], depth: number) => {
    if (depth > 64) throw new MeshError('glTF: the node hierarchy is too deep (a cycle?)');
    const node = indexInto<Json>(nodes, index, 'node');
    const matrix = multiply(parent, nodeMatrix(node));
    if (node.mesh !== undefined) {
      instances.push({ mesh: indexInto<Json>(meshes, node.mesh, 'mesh'), matrix });
    }
    for (const child of list(node.children)) visit(child, matrix, depth + 1);
  };
  const scenes = list(json.scenes);
  if (scenes.length > 0) {
    const scene = indexInto<Json>(scenes, json.scene ?? 0, 'scene');
    for (const root of list(scene.nodes)) visit(root, IDENTITY, 0);
  } else if (nodes.length > 0) {
    const children = new Set(nodes.flatMap((n) => (isObject(n) ? list(n.children) : [])));
    nodes.forEach((_, i) => {
      if (!children.has(i)) visit(i, IDENTITY, 0);
    });
  } else {
    meshes.forEach((_, i) =>
      instances.push({ mesh: indexInto<Json>(meshes, i, 'mesh'), matrix: IDENTITY }),
    );
  }

  // Count first (from the accessors), so that a huge file is refused before reading data.
  const primitives: { primitive: Json; matrix: number[] }[] = [];
  let total = 0;
  let otherModes = 0;
  for (const { mesh, matrix } of instances) {
    for (const primitive of list(mesh.primitives)) {
      if (!isObject(primitive)) continue;
      const mode = primitive.mode ?? TRIANGLES;
      if (mode !== TRIANGLES) {
        otherModes += 1;
        continue;
      }
      if (isObject(primitive.extensions) && Object.keys(primitive.extensions).length > 0) {
        throw new MeshError(
          `glTF: a primitive uses ${Object.keys(primitive.extensions).join(', ')}; ` +
            'export it without compression',
        );
      }
      const attributes = isObject(primitive.attributes) ? primitive.attributes : {};
      if (attributes.POSITION === undefined) continue;
      const source = primitive.indices !== undefined ? primitive.indices : attributes.POSITION;
      const count = Number(indexInto<Json>(accessors, source, 'accessor').count);
      if (!Number.isInteger(count) || count < 0) throw new MeshError('glTF: a bad accessor count');
      total += Math.floor(count / 3);
      if (total > maxTriangles) {
        throw tooManyTriangles(`over ${maxTriangles.toLocaleString('en')}`, maxTriangles);
      }
      primitives.push({ primitive, matrix });
    }
  }
  if (primitives.length === 0) {
    throw new MeshError(
      otherModes > 0
        ? 'glTF: the file has points or lines only, no triangles'
        : 'glTF: the file has no triangle meshes',
    );
  }

  const cache = new Map<number, Uint8Array>();
  const buffer = (index: unknown): Uint8Array => {
    const b = indexInto<GltfBuffer>(buffers, index, 'buffer');
    const i = index as number;
    let data = cache.get(i);
    if (!data) {
      data = bufferData(i, b);
      cache.set(i, data);
    }
    return data;
  };
  /** An accessor's values as numbers (components per element `width`). */
  const read = (index: unknown, types: string[], components: number[]) => {
    const accessor = indexInto<Json>(accessors, index, 'accessor');
    if (accessor.sparse !== undefined) throw new MeshError('glTF: sparse accessors are not read');
    if (!types.includes(String(accessor.type))) {
      throw new MeshError(`glTF: accessor ${String(index)} has type ${String(accessor.type)}`);
    }
    const componentType = Number(accessor.componentType);
    if (!components.includes(componentType)) {
      throw new MeshError(
        `glTF: accessor ${String(index)} has component type ${componentType} ` +
          '(positions must be float; quantized meshes are not read)',
      );
    }
    const width = accessor.type === 'VEC3' ? 3 : 1;
    const size = COMPONENT_SIZES[componentType];
    const count = Number(accessor.count);
    const out = new Float64Array(count * width);
    if (accessor.bufferView === undefined) return out; // all zeros, as the spec says
    const bufferView = indexInto<Json>(views, accessor.bufferView, 'bufferView');
    const data = buffer(bufferView.buffer);
    const viewOffset = Number(bufferView.byteOffset ?? 0);
    const viewLength = Number(bufferView.byteLength);
    const stride = Number(bufferView.byteStride ?? width * size);
    const start = viewOffset + Number(accessor.byteOffset ?? 0);
    const last = start + (count - 1) * stride + width * size;
    if (
      ![viewOffset, viewLength, stride, start].every((x) => Number.isInteger(x) && x >= 0) ||
      viewOffset + viewLength > data.length ||
      (count > 0 && last > viewOffset + viewLength)
    ) {
      throw new MeshError(`glTF: accessor ${String(index)} runs past its buffer`);
    }
    const dv = new DataView(data.buffer, data.byteOffset, data.length);
    for (let e = 0; e < count; e++) {
      for (let k = 0; k < width; k++) {
        const at = start + e * stride + k * size;
        out[e * width + k] =
          componentType === 5126
            ? dv.getFloat32(at, true)
            : componentType === 5125
              ? dv.getUint32(at, true)
              : componentType === 5123
                ? dv.getUint16(at, true)
                : dv.getUint8(at);
      }
    }
    return out;
  };

  const vertices: number[] = [];
  const triangles: number[] = [];
  for (const { primitive, matrix: m } of primitives) {
    const attributes = primitive.attributes as Json;
    const positions = read(attributes.POSITION, ['VEC3'], [5126]);
    const count = positions.length / 3;
    const base = vertices.length / 3;
    for (let i = 0; i < count; i++) {
      const x = positions[3 * i];
      const y = positions[3 * i + 1];
      const z = positions[3 * i + 2];
      vertices.push(
        m[0] * x + m[4] * y + m[8] * z + m[12],
        m[1] * x + m[5] * y + m[9] * z + m[13],
        m[2] * x + m[6] * y + m[10] * z + m[14],
      );
    }
    const indices =
      primitive.indices !== undefined
        ? read(primitive.indices, ['SCALAR'], [5121, 5123, 5125])
        : Float64Array.from({ length: count }, (_, i) => i);
    for (let i = 0; i + 2 < indices.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        const v = indices[i + k];
        if (v >= count) throw new MeshError('glTF: an index refers to a missing vertex');
        triangles.push(base + v);
      }
    }
    // A mirroring transform (negative determinant) turns the winding inside out: undo it.
    const det =
      m[0] * (m[5] * m[10] - m[9] * m[6]) -
      m[4] * (m[1] * m[10] - m[9] * m[2]) +
      m[8] * (m[1] * m[6] - m[5] * m[2]);
    if (det < 0) {
      for (
        let t = triangles.length - (indices.length - (indices.length % 3));
        t < triangles.length;
        t += 3
      ) {
        const swap = triangles[t + 1];
        triangles[t + 1] = triangles[t + 2];
        triangles[t + 2] = swap;
      }
    }
  }
  return { vertices: Float64Array.from(vertices), triangles: Int32Array.from(triangles) };
}

// ---------------------------------------------------------------------------------- welding

/**
 * Merges vertices at exactly the same position (−0 equal to 0) and renumbers the triangles,
 * so that edges shared by neighbouring triangles are shared in the index data too (STL and
 * split glTF primitives share none). Unused vertices are dropped; order of first use kept.
 */
export function weldVertices(mesh: TriangleMesh): TriangleMesh {
  const source = mesh.vertices;
  const n = source.length / 3;
  let size = 1;
  while (size < 2 * n) size *= 2;
  const table = new Int32Array(size).fill(-1);
  const words = new Uint32Array(2);
  const asWords = new Float64Array(words.buffer);
  const hashOf = (x: number, y: number, z: number) => {
    let h = 0x811c9dc5;
    for (const value of [x, y, z]) {
      asWords[0] = value + 0; // −0 + 0 is +0
      h = Math.imul(h ^ words[0], 0x01000193);
      h = Math.imul(h ^ words[1], 0x01000193);
    }
    return (h ^ (h >>> 15)) >>> 0;
  };
  const remap = new Int32Array(n).fill(-1);
  const out: number[] = [];
  const triangles = new Int32Array(mesh.triangles.length);
  for (let t = 0; t < mesh.triangles.length; t++) {
    const v = mesh.triangles[t];
    if (remap[v] < 0) {
      const x = source[3 * v] + 0;
      const y = source[3 * v + 1] + 0;
      const z = source[3 * v + 2] + 0;
      let slot = hashOf(x, y, z) & (size - 1);
      for (;;) {
        const id = table[slot];
        if (id < 0) {
          table[slot] = out.length / 3;
          remap[v] = out.length / 3;
          out.push(x, y, z);
          break;
        }
        if (out[3 * id] === x && out[3 * id + 1] === y && out[3 * id + 2] === z) {
          remap[v] = id;
          break;
        }
        slot = (slot + 1) & (size - 1);
      }
    }
    triangles[t] = remap[v];
  }
  return { vertices: Float64Array.from(out), triangles };
}

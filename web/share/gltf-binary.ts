// The pieces of a binary glTF 2.0 file (.glb) that the single fall's export (gltf-export.ts)
// and the scene's (scene-gltf.ts) share: one binary buffer of accessors, a triangle mesh's
// accessors, the body material and the GLB container. Knows nothing of three.js.

/** A triangle mesh in the body frame (centred on the centre of mass), metres. */
export interface ExportMesh {
  vertices: ArrayLike<number>;
  triangles: ArrayLike<number>;
}

export const FLOAT = 5126;
export const UNSIGNED_INT = 5125;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;

/** A 1 cm octahedron, for a design without a mesh (its centre of mass is what falls). */
export function placeholderMesh(): ExportMesh {
  const r = 0.01;
  return {
    vertices: [r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r],
    triangles: [0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5],
  };
}

/** The file's one binary buffer: its views and accessors, each view 4-byte aligned. */
export class GltfBuffer {
  readonly bufferViews: Record<string, unknown>[] = [];
  readonly accessors: Record<string, unknown>[] = [];
  private readonly parts: Uint8Array[] = [];
  private length = 0;

  /** Adds `data` as a view and an accessor (`accessor` gives its type, count, bounds); its index. */
  add(
    data: Float32Array | Uint32Array,
    accessor: Record<string, unknown>,
    target?: number,
  ): number {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const view: Record<string, unknown> = {
      buffer: 0,
      byteOffset: this.length,
      byteLength: bytes.length,
    };
    if (target !== undefined) view.target = target;
    this.bufferViews.push(view);
    this.parts.push(bytes);
    this.length += bytes.length;
    const pad = (4 - (this.length % 4)) % 4;
    if (pad) {
      this.parts.push(new Uint8Array(pad));
      this.length += pad;
    }
    this.accessors.push({ bufferView: this.bufferViews.length - 1, ...accessor });
    return this.accessors.length - 1;
  }

  /** A SCALAR float accessor of key times, with the min and max glTF requires. */
  addTimes(times: Float32Array): number {
    return this.add(times, {
      componentType: FLOAT,
      count: times.length,
      type: 'SCALAR',
      min: [times[0]],
      max: [times[times.length - 1]],
    });
  }

  /** A VEC3 or VEC4 float accessor of `count` values. */
  addVectors(values: Float32Array, type: 'VEC3' | 'VEC4'): number {
    const count = values.length / (type === 'VEC3' ? 3 : 4);
    return this.add(values, { componentType: FLOAT, count, type });
  }

  /** A mesh's primitive: POSITION (with its bounds) and indices. Throws on a bad index. */
  addMesh(mesh: ExportMesh, material: number): Record<string, unknown> {
    const vertexCount = mesh.vertices.length / 3;
    const positions = Float32Array.from(mesh.vertices);
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < positions.length; i++) {
      min[i % 3] = Math.min(min[i % 3], positions[i]);
      max[i % 3] = Math.max(max[i % 3], positions[i]);
    }
    const indices = Uint32Array.from(mesh.triangles);
    for (const index of indices) {
      if (index >= vertexCount) throw new Error('glTF export: a triangle refers to no vertex');
    }
    const position = this.add(
      positions,
      { componentType: FLOAT, count: vertexCount, type: 'VEC3', min, max },
      ARRAY_BUFFER,
    );
    const index = this.add(
      indices,
      { componentType: UNSIGNED_INT, count: indices.length, type: 'SCALAR' },
      ELEMENT_ARRAY_BUFFER,
    );
    return { attributes: { POSITION: position }, indices: index, material };
  }

  /** The GLB bytes of the document `json` (its buffers, views and accessors filled in). */
  toGlb(json: Record<string, unknown>): Uint8Array {
    const document = {
      ...json,
      buffers: [{ byteLength: this.length }],
      bufferViews: this.bufferViews,
      accessors: this.accessors,
    };
    return glbContainer(document, this.parts, this.length);
  }
}

/** The body's material: double-sided (leaves and paper are seen from both sides), matte. */
export function bodyMaterial(name: string, colour: [number, number, number, number]) {
  return {
    name,
    doubleSided: true,
    pbrMetallicRoughness: { baseColorFactor: colour, metallicFactor: 0, roughnessFactor: 0.8 },
  };
}

/** The asset header every Hedgehog glTF file carries. */
export const GLTF_ASSET = { version: '2.0', generator: 'Hedgehog (HedgehogAD on OmniAD)' };

/** The GLB container: a 12-byte header, the JSON chunk (space-padded), the BIN chunk. */
function glbContainer(json: unknown, parts: Uint8Array[], binLength: number): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = Math.ceil(text.length / 4) * 4;
  const total = 12 + 8 + jsonLength + 8 + binLength;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // "glTF"
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true); // "JSON"
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + jsonLength);
  let at = 20 + jsonLength;
  view.setUint32(at, binLength, true);
  view.setUint32(at + 4, 0x004e4942, true); // "BIN\0"
  at += 8;
  for (const part of parts) {
    out.set(part, at);
    at += part.length;
  }
  return out;
}

// The falling motion as a binary glTF 2.0 file (.glb), built by hand: the body's mesh on one
// node whose translation and rotation are animated (LINEAR samplers), one key per trajectory
// frame (60 fps by default, the ground contact as the last key). Knows nothing of three.js.
import type { Frame, Trajectory } from '../design/trajectory.js';

/** A triangle mesh in the body frame (centred on the centre of mass), metres. */
export interface ExportMesh {
  vertices: ArrayLike<number>;
  triangles: ArrayLike<number>;
}

export interface GlbOptions {
  /** The node's, mesh's and animation's name. */
  name?: string;
  /** Base colour, linear RGBA. */
  colour?: [number, number, number, number];
}

const FLOAT = 5126;
const UNSIGNED_INT = 5125;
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

/**
 * The keys of a trajectory: its frames with finite positions and orientations, times
 * strictly increasing in float32 (a frame at the same float32 time as the one before it
 * replaces it, so that the ground contact stays the last key).
 */
export function animationKeys(trajectory: Trajectory): Frame[] {
  const keys: Frame[] = [];
  for (const frame of trajectory.frames) {
    const values = [frame.t, ...frame.position, ...frame.orientation];
    if (!values.every(Number.isFinite)) continue;
    if (Math.hypot(...frame.orientation) === 0) continue;
    const t = Math.fround(frame.t);
    const last = keys[keys.length - 1];
    if (last && t <= Math.fround(last.t)) keys.pop();
    keys.push(frame);
  }
  return keys;
}

/** The .glb bytes of the mesh falling along the trajectory. Throws if no frame is usable. */
export function motionToGlb(
  mesh: ExportMesh | null,
  trajectory: Trajectory,
  options: GlbOptions = {},
): Uint8Array {
  const body = mesh ?? placeholderMesh();
  const keys = animationKeys(trajectory);
  if (keys.length === 0) throw new Error('glTF export: the trajectory has no finite frame');
  const name = options.name ?? 'hedgehog body';
  const vertexCount = body.vertices.length / 3;

  const positions = Float32Array.from(body.vertices);
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  const indices = Uint32Array.from(body.triangles);
  for (const index of indices) {
    if (index >= vertexCount) throw new Error('glTF export: a triangle refers to no vertex');
  }
  const times = Float32Array.from(keys, (k) => k.t);
  const translations = new Float32Array(keys.length * 3);
  const rotations = new Float32Array(keys.length * 4);
  keys.forEach((k, i) => {
    translations.set(k.position, 3 * i);
    const n = Math.hypot(...k.orientation);
    rotations.set(
      k.orientation.map((q) => q / n),
      4 * i,
    );
  });

  const parts: Uint8Array[] = [];
  const bufferViews: Record<string, unknown>[] = [];
  const accessors: Record<string, unknown>[] = [];
  let offset = 0;
  const add = (
    data: Float32Array | Uint32Array,
    accessor: Record<string, unknown>,
    target?: number,
  ): number => {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const view: Record<string, unknown> = {
      buffer: 0,
      byteOffset: offset,
      byteLength: bytes.length,
    };
    if (target !== undefined) view.target = target;
    bufferViews.push(view);
    parts.push(bytes);
    offset += bytes.length;
    const pad = (4 - (offset % 4)) % 4;
    if (pad) {
      parts.push(new Uint8Array(pad));
      offset += pad;
    }
    accessors.push({ bufferView: bufferViews.length - 1, ...accessor });
    return accessors.length - 1;
  };
  const position = add(
    positions,
    { componentType: FLOAT, count: vertexCount, type: 'VEC3', min, max },
    ARRAY_BUFFER,
  );
  const index = add(
    indices,
    { componentType: UNSIGNED_INT, count: indices.length, type: 'SCALAR' },
    ELEMENT_ARRAY_BUFFER,
  );
  const time = add(times, {
    componentType: FLOAT,
    count: keys.length,
    type: 'SCALAR',
    min: [times[0]],
    max: [times[times.length - 1]],
  });
  const translation = add(translations, { componentType: FLOAT, count: keys.length, type: 'VEC3' });
  const rotation = add(rotations, { componentType: FLOAT, count: keys.length, type: 'VEC4' });

  const first = keys[0];
  const json = {
    asset: { version: '2.0', generator: 'Hedgehog (HedgehogAD on OmniAD)' },
    scene: 0,
    scenes: [{ name, nodes: [0] }],
    nodes: [
      {
        name,
        mesh: 0,
        translation: [...first.position],
        rotation: Array.from(rotations.subarray(0, 4)),
      },
    ],
    meshes: [
      { name, primitives: [{ attributes: { POSITION: position }, indices: index, material: 0 }] },
    ],
    materials: [
      {
        name: 'body',
        doubleSided: true,
        pbrMetallicRoughness: {
          baseColorFactor: options.colour ?? [0.8, 0.45, 0.15, 1],
          metallicFactor: 0,
          roughnessFactor: 0.8,
        },
      },
    ],
    animations: [
      {
        name: `${name}: fall`,
        samplers: [
          { input: time, output: translation, interpolation: 'LINEAR' },
          { input: time, output: rotation, interpolation: 'LINEAR' },
        ],
        channels: [
          { sampler: 0, target: { node: 0, path: 'translation' } },
          { sampler: 1, target: { node: 0, path: 'rotation' } },
        ],
      },
    ],
    buffers: [{ byteLength: offset }],
    bufferViews,
    accessors,
  };
  return glb(json, parts, offset);
}

/** The GLB container: a 12-byte header, the JSON chunk (space-padded), the BIN chunk. */
function glb(json: unknown, parts: Uint8Array[], binLength: number): Uint8Array {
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

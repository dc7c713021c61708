// The falling motion as a binary glTF 2.0 file (.glb), built by hand: the body's mesh on one
// node whose translation and rotation are animated (LINEAR samplers), one key per trajectory
// frame (60 fps by default, the ground contact as the last key). Knows nothing of three.js.
import type { Frame, Trajectory } from '../design/trajectory.js';
import type { ExportMesh } from './gltf-binary.js';
import { bodyMaterial, GLTF_ASSET, GltfBuffer, placeholderMesh } from './gltf-binary.js';

export type { ExportMesh } from './gltf-binary.js';
export { placeholderMesh } from './gltf-binary.js';

export interface GlbOptions {
  /** The node's, mesh's and animation's name. */
  name?: string;
  /** Base colour, linear RGBA. */
  colour?: [number, number, number, number];
}

/** A usable key: finite time, position and orientation, and a non-zero quaternion. */
export function isKeyFrame(frame: Frame): boolean {
  const values = [frame.t, ...frame.position, ...frame.orientation];
  return values.every(Number.isFinite) && Math.hypot(...frame.orientation) !== 0;
}

/**
 * The keys of a trajectory: its frames with finite positions and orientations, times
 * strictly increasing in float32 (a frame at the same float32 time as the one before it
 * replaces it, so that the ground contact stays the last key).
 */
export function animationKeys(trajectory: Trajectory): Frame[] {
  const keys: Frame[] = [];
  for (const frame of trajectory.frames) {
    if (!isKeyFrame(frame)) continue;
    const t = Math.fround(frame.t);
    const last = keys[keys.length - 1];
    if (last && t <= Math.fround(last.t)) keys.pop();
    keys.push(frame);
  }
  return keys;
}

/** Float32 translations and unit rotations of the keys, 3 and 4 values per key. */
export function keyValues(keys: readonly Frame[]): {
  translations: Float32Array;
  rotations: Float32Array;
} {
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
  return { translations, rotations };
}

/** The .glb bytes of the mesh falling along the trajectory. Throws if no frame is usable. */
export function motionToGlb(
  mesh: ExportMesh | null,
  trajectory: Trajectory,
  options: GlbOptions = {},
): Uint8Array {
  const keys = animationKeys(trajectory);
  if (keys.length === 0) throw new Error('glTF export: the trajectory has no finite frame');
  const name = options.name ?? 'hedgehog body';
  const buffer = new GltfBuffer();
  const primitive = buffer.addMesh(mesh ?? placeholderMesh(), 0);
  const { translations, rotations } = keyValues(keys);
  const time = buffer.addTimes(Float32Array.from(keys, (k) => k.t));
  const translation = buffer.addVectors(translations, 'VEC3');
  const rotation = buffer.addVectors(rotations, 'VEC4');

  const first = keys[0];
  return buffer.toGlb({
    asset: GLTF_ASSET,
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
    meshes: [{ name, primitives: [primitive] }],
    materials: [bodyMaterial('body', options.colour ?? [0.8, 0.45, 0.15, 1])],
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
  });
}

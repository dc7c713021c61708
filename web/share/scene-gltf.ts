// A scene as one binary glTF 2.0 file (formats.md "Scene file"): one mesh per design, shared by
// the nodes of its objects; one node per object with its translation and rotation animated
// (LINEAR, one key per frame at the scene's fps, in scene time) and its scale (STEP): the
// object is held at its release pose with scale 0 until it is released, then has its size
// (body.meshScale) and falls; after its last frame it stays where it landed (glTF holds a
// sampler's last value). One animation holds every object. A scene's set is one more mesh and
// node, static, after the objects.
import type { Frame, Trajectory } from '../design/trajectory.js';
import type { ExportMesh } from './gltf-binary.js';
import { bodyMaterial, GLTF_ASSET, GltfBuffer, placeholderMesh } from './gltf-binary.js';
import { isKeyFrame, keyValues } from './gltf-export.js';

export interface SceneGlbDesign {
  name: string;
  /** The design's mesh before body.meshScale; null: a placeholder. */
  mesh: ExportMesh | null;
}

export interface SceneGlbObject {
  name: string;
  /** Index into the designs. */
  design: number;
  /** The node's scale once released: the object's body.meshScale. */
  scale: number;
  /** Scene time of the first frame, s. */
  release: number;
  /** Frames in the object's own time (0 at release). */
  trajectory: Trajectory;
}

/** Colours of the designs' materials, in turn (linear RGBA; the .usda's display colours too). */
export const DESIGN_COLOURS: [number, number, number, number][] = [
  [0.8, 0.45, 0.15, 1],
  [0.85, 0.75, 0.2, 1],
  [0.55, 0.25, 0.1, 1],
  [0.35, 0.55, 0.2, 1],
  [0.7, 0.2, 0.15, 1],
  [0.9, 0.9, 0.85, 1],
];

interface ObjectKeys {
  /** Scene times of the motion keys, float32, strictly increasing. */
  times: Float32Array;
  frames: Frame[];
  /** Whether a key at 0 holds the release pose before the release. */
  held: boolean;
}

/**
 * An object's keys in scene time (release + t), usable frames only, strictly increasing in
 * float32 (a frame at the same float32 time as the one before replaces it, so the landing
 * stays last), with a key at 0 holding the first pose where the release is later than 0.
 */
export function objectKeys(release: number, trajectory: Trajectory): ObjectKeys {
  const frames: Frame[] = [];
  const times: number[] = [];
  for (const frame of trajectory.frames) {
    if (!isKeyFrame(frame)) continue;
    const t = Math.fround(release + frame.t);
    if (times.length > 0 && t <= times[times.length - 1]) {
      frames.pop();
      times.pop();
    }
    frames.push(frame);
    times.push(t);
  }
  if (frames.length === 0) throw new Error('glTF export: an object has no finite frame');
  const held = times[0] > 0;
  if (held) {
    frames.unshift(frames[0]);
    times.unshift(0);
  }
  return { times: Float32Array.from(times), frames, held };
}

/** The .glb bytes of the scene; `extras` (a shard's record) goes in the asset's extras. */
export function sceneToGlb(
  name: string,
  designs: readonly SceneGlbDesign[],
  objects: readonly SceneGlbObject[],
  set: ExportMesh | null = null,
  extras?: Record<string, unknown>,
): Uint8Array {
  const buffer = new GltfBuffer();
  const meshes = designs.map((d, j) => ({
    name: d.name,
    primitives: [buffer.addMesh(d.mesh ?? placeholderMesh(), j)],
  }));
  const materials = designs.map((d, j) =>
    bodyMaterial(d.name, DESIGN_COLOURS[j % DESIGN_COLOURS.length]),
  );
  // The set's mesh before the objects' keys and its node after theirs (objects are nodes 0 …
  // n − 1), so that hedgehog merge, copying the meshes first, gives the same bytes.
  if (set) {
    materials.push(bodyMaterial('set', [0.6, 0.6, 0.58, 1]));
    meshes.push({ name: 'set', primitives: [buffer.addMesh(set, materials.length - 1)] });
  }
  const nodes: Record<string, unknown>[] = [];
  const samplers: Record<string, unknown>[] = [];
  const channels: Record<string, unknown>[] = [];
  objects.forEach((object, node) => {
    const keys = objectKeys(object.release, object.trajectory);
    const { translations, rotations } = keyValues(keys.frames);
    const time = buffer.addTimes(keys.times);
    const s = object.scale;
    const scaleTimes = keys.held ? [0, keys.times[1]] : [keys.times[0]];
    const scales = keys.held ? [0, 0, 0, s, s, s] : [s, s, s];
    const scaleTime = buffer.addTimes(Float32Array.from(scaleTimes));
    const outputs = [
      ['translation', buffer.addVectors(translations, 'VEC3'), time, 'LINEAR'],
      ['rotation', buffer.addVectors(rotations, 'VEC4'), time, 'LINEAR'],
      ['scale', buffer.addVectors(Float32Array.from(scales), 'VEC3'), scaleTime, 'STEP'],
    ] as const;
    for (const [path, output, input, interpolation] of outputs) {
      channels.push({ sampler: samplers.length, target: { node, path } });
      samplers.push({ input, output, interpolation });
    }
    nodes.push({
      name: object.name,
      mesh: object.design,
      translation: Array.from(translations.subarray(0, 3)),
      rotation: Array.from(rotations.subarray(0, 4)),
      scale: scales.slice(0, 3),
    });
  });
  if (set) nodes.push({ name: 'set', mesh: meshes.length - 1, extras: { hedgehogSet: true } });
  return buffer.toGlb({
    asset: extras ? { ...GLTF_ASSET, extras } : GLTF_ASSET,
    scene: 0,
    scenes: [{ name, nodes: nodes.map((_, i) => i) }],
    nodes,
    meshes,
    materials,
    animations: [{ name: `${name}: fall`, samplers, channels }],
  });
}

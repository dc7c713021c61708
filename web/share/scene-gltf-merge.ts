// The shards of a scene's .glb (scene-gltf.ts, each holding every design's mesh and the nodes
// and animation channels of its own objects) joined into the one .glb of the whole scene: the
// meshes of the first, then object by object (object g is node ⌊g/n⌋ of shard g mod n) its
// node and its samplers, each accessor's bytes copied in the order sceneToGlb made them. The
// result is the same bytes as the whole scene's .glb. Knows nothing of three.js.
import { FLOAT, GltfBuffer, UNSIGNED_INT } from './gltf-binary.js';

/* eslint-disable @typescript-eslint/no-explicit-any -- glTF JSON as read from a file */
export type Json = Record<string, any>;

export interface GlbFile {
  json: Json;
  bin: Uint8Array;
}

/** A .glb's JSON and binary chunk; throws an Error saying what is wrong. */
export function readGlb(bytes: Uint8Array): GlbFile {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67) throw new Error('not a .glb');
  if (view.getUint32(4, true) !== 2) throw new Error('not glTF 2.0');
  if (view.getUint32(8, true) !== bytes.length) throw new Error('truncated (its length differs)');
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== 0x4e4f534a || 20 + jsonLength > bytes.length) {
    throw new Error('no JSON chunk');
  }
  let json: Json;
  try {
    json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  } catch {
    throw new Error('its JSON chunk is not JSON');
  }
  const at = 20 + jsonLength;
  let bin: Uint8Array = new Uint8Array(0);
  if (at + 8 <= bytes.length && view.getUint32(at + 4, true) === 0x004e4942) {
    const length = view.getUint32(at, true);
    if (at + 8 + length > bytes.length) throw new Error('truncated binary chunk');
    bin = bytes.subarray(at + 8, at + 8 + length);
  }
  return { json, bin };
}

/** Copies accessors of one file into the merged buffer, each once, in their order there. */
class AccessorCopier {
  private readonly done = new Map<number, number>();

  constructor(
    private readonly file: GlbFile,
    private readonly out: GltfBuffer,
  ) {}

  /** The merged indices of `indices` (copied ascending, as they were made). */
  copy(indices: readonly number[]): Map<number, number> {
    for (const index of [...new Set(indices)].sort((a, b) => a - b)) {
      if (this.done.has(index)) continue;
      const { bufferView, ...accessor } = this.file.json.accessors[index];
      const view = this.file.json.bufferViews[bufferView];
      const start = view.byteOffset ?? 0;
      // A copy of its own (a Node Buffer's slice would be a view of the whole file).
      const bytes = new Uint8Array(view.byteLength);
      bytes.set(this.file.bin.subarray(start, start + view.byteLength));
      const data =
        accessor.componentType === FLOAT
          ? new Float32Array(bytes.buffer)
          : accessor.componentType === UNSIGNED_INT
            ? new Uint32Array(bytes.buffer)
            : null;
      if (!data) throw new Error(`accessor ${index}: not a float or uint32 accessor`);
      this.done.set(index, this.out.add(data, accessor, view.target));
    }
    return this.done;
  }
}

/** The nodes of a scene .glb that are its set (sceneToGlb marks them), not objects. */
export function setNodes(json: Json): Json[] {
  return (json.nodes ?? []).filter((node: Json) => node.extras?.hedgehogSet === true);
}

/**
 * The whole scene's .glb from its shards in shard order (shard i + 1 at `shards[i]`): `count`
 * objects, object g being the ⌊g/n⌋-th node of shard g mod n, then the first shard's set
 * node where the scene has a set. The shards' asset extras (their records) are left out.
 */
export function mergeSceneGlbs(shards: readonly GlbFile[], count: number): Uint8Array {
  const n = shards.length;
  const out = new GltfBuffer();
  const copiers = shards.map((file) => new AccessorCopier(file, out));
  const first = shards[0].json;
  const meshAccessors = first.meshes.flatMap((mesh: Json) =>
    mesh.primitives.flatMap((p: Json) => [...Object.values(p.attributes), p.indices]),
  );
  const meshMap = copiers[0].copy(meshAccessors);
  const meshes = first.meshes.map((mesh: Json) => ({
    ...mesh,
    primitives: mesh.primitives.map((p: Json) => ({
      ...p,
      attributes: Object.fromEntries(
        Object.entries(p.attributes).map(([k, v]) => [k, meshMap.get(v as number)]),
      ),
      indices: meshMap.get(p.indices),
    })),
  }));
  const nodes: Json[] = [];
  const samplers: Json[] = [];
  const channels: Json[] = [];
  for (let g = 0; g < count; g++) {
    const s = g % n;
    const k = Math.floor(g / n);
    const file = shards[s].json;
    const node = file.nodes?.[k];
    if (!node) throw new Error(`shard ${s + 1}: no node ${k} (object ${g})`);
    const animation = file.animations[0];
    const own = animation.channels.filter((c: Json) => c.target.node === k);
    const used = own.flatMap((c: Json) => {
      const sampler = animation.samplers[c.sampler];
      return [sampler.input, sampler.output];
    });
    const map = copiers[s].copy(used);
    for (const channel of own) {
      const sampler = animation.samplers[channel.sampler];
      channels.push({
        ...channel,
        sampler: samplers.length,
        target: { ...channel.target, node: g },
      });
      samplers.push({ ...sampler, input: map.get(sampler.input), output: map.get(sampler.output) });
    }
    nodes.push(node);
  }
  nodes.push(...setNodes(first));
  const asset = { ...first.asset };
  delete asset.extras;
  return out.toGlb({
    asset,
    scene: 0,
    scenes: [{ ...first.scenes[0], nodes: nodes.map((_, i) => i) }],
    nodes,
    meshes,
    materials: first.materials,
    animations: [{ ...first.animations[0], samplers, channels }],
  });
}

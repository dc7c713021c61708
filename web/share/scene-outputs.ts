// A scene run's outputs (formats.md "Scene file"): the `hedgehog-scene-result` JSON (per object
// the keys that, with its design's fields scaled, make the design whose fall it is, and its
// frames), the CSV (the trajectory columns with `object` and the scene time first), the
// .glb (share/scene-gltf.ts) and the .usda (share/scene-usd.ts). The JSON and the .usda come
// as chunks (an object each), so that the CLI streams them to disk. A shard's outputs carry
// its record (`shard`: which shard of which scene, for `hedgehog merge`).
import { jsonNumber, writeJson } from '../design/json-writer.js';
import { trajectoryToCsv, TRAJECTORY_CSV_HEADER } from '../design/trajectory.js';
import { sceneToGlb } from './scene-gltf.js';
import type { ExportMesh } from './gltf-binary.js';
import type { LayerData } from './scene-usd.js';
import { sceneUsdaChunks } from './scene-usd.js';
import type { SceneObject, SceneRun } from '../scene/run.js';

/** One object's entry of the result JSON. */
function objectEntry({ draw, keys, trajectory }: SceneObject) {
  const { body, air, sim } = keys;
  return {
    design: draw.design,
    size: draw.size,
    body: {
      mass: body.mass,
      inertia: body.inertia,
      addedMass: {
        translational: body.addedMass.translational,
        rotational: body.addedMass.rotational,
      },
      meshScale: body.meshScale,
    },
    air: {
      density: air.density,
      wind: air.wind,
      gust: air.gust,
      rotationalDrag: air.rotationalDrag,
      rotationalLift: air.rotationalLift,
    },
    initial: keys.initial,
    sim: {
      start: sim.start,
      duration: sim.duration,
      dt: sim.dt,
      fps: sim.fps,
      ground: sim.ground,
      contact: sim.contact,
      friction: sim.friction,
      restitution: sim.restitution,
    },
    end: trajectory.end,
    frames: trajectory.frames,
  };
}

/**
 * A shard's record (docs/scenes.md "Shards"): shard `index` of `of` (1-based) of the scene
 * whose fingerprint is `scene`, with `seed` and `count` objects in all.
 */
export interface ShardRecord {
  index: number;
  of: number;
  scene: string;
  seed: number;
  count: number;
}

/** The indentation of an object's entry in the result JSON (the `objects` array's items). */
const ENTRY_INDENT = '    ';

/**
 * The result JSON in chunks: `{"format": "hedgehog-scene-result", "version": 1, …,
 * "objects": [`, then one object's entry each, then the close. Joined they are the text
 * writeJson gives the whole value (width Infinity: a flat object is on one line whatever its
 * indentation, and no string holds a newline, so an entry indents line by line).
 */
export function* sceneResultJsonChunks(run: SceneRun, shard?: ShardRecord): Generator<string> {
  const { scene, kinds } = run.prepared;
  const header = {
    format: 'hedgehog-scene-result',
    version: 1,
    name: scene.name,
    seed: scene.seed,
    duration: scene.duration,
    fps: scene.fps,
    contact: scene.contact,
    set: scene.set,
    designs: scene.designs.map((d, j) => ({
      name: d.design.name,
      source: d.source,
      material: kinds[j],
    })),
    ...(shard ? { shard } : {}),
  };
  const head = writeJson(header, { width: Infinity });
  // The header always lists its designs over several lines: it ends in "\n}".
  yield `${head.slice(0, -2)},\n  "objects": [`;
  if (run.objects.length === 0) {
    yield ']\n}\n';
    return;
  }
  for (const [i, object] of run.objects.entries()) {
    const entry = writeJson(objectEntry(object), { width: Infinity });
    yield `${i === 0 ? '' : ','}\n${ENTRY_INDENT}${entry.replaceAll('\n', `\n${ENTRY_INDENT}`)}`;
  }
  yield '\n  ]\n}\n';
}

/** The result JSON: `{"format": "hedgehog-scene-result", "version": 1, …, "objects": […]}`. */
export function sceneResultJson(run: SceneRun, shard?: ShardRecord): string {
  return [...sceneResultJsonChunks(run, shard)].join('');
}

/** The CSV header: `object,scene_t,` then the trajectory's columns. */
export const SCENE_CSV_HEADER = `object,scene_t,${TRAJECTORY_CSV_HEADER}`;

/** The CSV in chunks: the header, then one object's rows each. */
export function* sceneResultCsvChunks(run: SceneRun): Generator<string> {
  yield `${SCENE_CSV_HEADER}\n`;
  for (const { draw, trajectory } of run.objects) {
    const rows = trajectoryToCsv(trajectory)
      .split('\n')
      .slice(1, 1 + trajectory.frames.length);
    const lines = trajectory.frames.map(
      (frame, i) => `${draw.index},${jsonNumber(draw.release + frame.t)},${rows[i]}\n`,
    );
    yield lines.join('');
  }
}

/** The CSV: one row per frame, objects in order, each with its number and the scene time. */
export function sceneResultCsv(run: SceneRun): string {
  return [...sceneResultCsvChunks(run)].join('');
}

/** The .glb: one node per object sharing its design's mesh (share/scene-gltf.ts). */
export function sceneResultGlb(run: SceneRun, shard?: ShardRecord): Uint8Array {
  const { scene, meshes } = run.prepared;
  return sceneToGlb(
    scene.name,
    scene.designs.map((d, j) => ({ name: d.design.name, mesh: meshes[j] })),
    run.objects.map(({ draw, keys, trajectory }) => ({
      name: keys.name,
      design: draw.design,
      scale: keys.body.meshScale,
      release: draw.release,
      trajectory,
    })),
    run.prepared.set,
    shard ? { hedgehogShard: shard } : undefined,
  );
}

/** A shard's record as the .usda's customLayerData. */
export function shardLayerData(shard: ShardRecord): LayerData {
  return {
    hedgehogScene: shard.scene,
    hedgehogSeed: shard.seed,
    hedgehogCount: shard.count,
    hedgehogShard: shard.index,
    hedgehogShards: shard.of,
  };
}

export interface UsdOutputOptions {
  shard?: ShardRecord;
  /** The static set's triangles in scene coordinates; absent: the stage has no /Scene/Set. */
  set?: ExportMesh | null;
}

/** The .usda in chunks (share/scene-usd.ts): a prototype per design, an Xform per object. */
export function sceneResultUsdaChunks(
  run: SceneRun,
  options: UsdOutputOptions = {},
): Generator<string> {
  const { scene, meshes } = run.prepared;
  return sceneUsdaChunks({
    name: scene.name,
    fps: scene.fps,
    duration: scene.duration,
    layerData: options.shard ? shardLayerData(options.shard) : undefined,
    designs: scene.designs.map((d, j) => ({ name: d.design.name, mesh: meshes[j] })),
    objects: run.objects.map(({ draw, keys, trajectory }) => ({
      index: draw.index,
      design: draw.design,
      scale: keys.body.meshScale,
      release: draw.release,
      trajectory,
    })),
    set: options.set,
  });
}

// A scene run's outputs (formats.md "Scene file"): the `hedgehog-scene-result` JSON (per object
// the keys that, with its design's fields scaled, make the design whose fall it is, and its
// frames), the CSV (the trajectory columns with `object` and the scene time first) and the
// .glb (share/scene-gltf.ts).
import { jsonNumber, writeJson } from '../design/json-writer.js';
import { trajectoryToCsv, TRAJECTORY_CSV_HEADER } from '../design/trajectory.js';
import { sceneToGlb } from '../share/scene-gltf.js';
import type { SceneObject, SceneRun } from './run.js';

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

/** The result JSON: `{"format": "hedgehog-scene-result", "version": 1, …, "objects": […]}`. */
export function sceneResultJson(run: SceneRun): string {
  const { scene, kinds } = run.prepared;
  const result = {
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
    objects: run.objects.map(objectEntry),
  };
  return writeJson(result, { width: Infinity }) + '\n';
}

/** The CSV header: `object,scene_t,` then the trajectory's columns. */
export const SCENE_CSV_HEADER = `object,scene_t,${TRAJECTORY_CSV_HEADER}`;

/** The CSV: one row per frame, objects in order, each with its number and the scene time. */
export function sceneResultCsv(run: SceneRun): string {
  const lines = [SCENE_CSV_HEADER];
  for (const { draw, trajectory } of run.objects) {
    const rows = trajectoryToCsv(trajectory)
      .split('\n')
      .slice(1, 1 + trajectory.frames.length);
    trajectory.frames.forEach((frame, i) => {
      lines.push(`${draw.index},${jsonNumber(draw.release + frame.t)},${rows[i]}`);
    });
  }
  return lines.join('\n') + '\n';
}

/** The .glb: one node per object sharing its design's mesh (share/scene-gltf.ts). */
export function sceneResultGlb(run: SceneRun): Uint8Array {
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
  );
}

// Running a scene: its objects drawn (objects.ts), each one's design fall simulated (here, or by
// a pool of workers through the same simulateObject), and the results in object order. Every
// object depends on the scene and its own draws only, so the result is the same for a seed
// whatever runs the objects and in whichever order they finish.
import type { ContactSet, HedgehogCore, SimulationResult, TriangleMesh } from '../core/core.js';
import type { Trajectory } from '../design/trajectory.js';
import { FRAME_STRIDE } from '../design/trajectory.js';
import type { Design } from '../design/types.js';
import { bodyMesh, scaledMesh } from '../engine/body-mesh.js';
import { DesignDocument } from '../engine/design-document.js';
import { localBodyMesh } from '../engine/mesh-import.js';
import type { AssetSource } from '../engine/preset-library.js';
import { simulateRaw, toTrajectory } from '../engine/simulation.js';
import { designBodyKind } from './body-kind.js';
import type { ObjectDraw, ObjectKeys } from './objects.js';
import { drawObjects, objectDesign, objectKeys } from './objects.js';
import { scaledFields } from './scaling.js';
import type { BodyKind, Scene, SceneDesign } from './scene.js';
import { checkSceneObjects } from './validate.js';

/** A scene ready to run: what every object needs, plain data (it crosses to workers). */
export interface PreparedScene {
  scene: Scene;
  /** Per design: how its body scales (body-kind.ts). */
  kinds: BodyKind[];
  /**
   * Per design: its mesh before body.meshScale (null: none, the centre of mass touches).
   * A stand-in box (a mesh file not at hand) is made from each object's own mass and inertia.
   */
  meshes: (TriangleMesh | null)[];
  /** Per design: whether its mesh is the stand-in box of its body (mesh-import.ts). */
  standIn: boolean[];
  draws: ObjectDraw[];
  /** What opening the designs noted (a stand-in mesh), for the user. */
  notes: string[];
  /** The set in scene coordinates (set-mesh.ts), or null: the objects meet the ground only. */
  set: TriangleMesh | null;
}

/** The scene's designs opened as `hedgehog simulate` opens a design file (engine/design-document.ts). */
async function openedDesigns(
  core: HedgehogCore,
  source: AssetSource,
  scene: Scene,
  notes: string[],
): Promise<Scene> {
  const designs: SceneDesign[] = [];
  for (const [j, entry] of scene.designs.entries()) {
    if (entry.input === undefined) {
      designs.push(entry);
      continue;
    }
    const opened = await DesignDocument.read(core, source, entry.input);
    for (const note of opened.notes) notes.push(`designs[${j}]: ${note}`);
    designs.push({ ...entry, design: opened.document.designAt(), input: undefined });
  }
  return { ...scene, designs };
}

/** The scene's designs' materials and meshes, its objects checked at the extreme sizes, drawn. */
export async function prepareScene(
  core: HedgehogCore,
  source: AssetSource,
  given: Scene,
  set: TriangleMesh | null = null,
): Promise<PreparedScene> {
  const notes: string[] = [];
  const scene = await openedDesigns(core, source, given, notes);
  const kinds: BodyKind[] = [];
  const meshes: (TriangleMesh | null)[] = [];
  const standIn: boolean[] = [];
  for (const entry of scene.designs) {
    kinds.push(await designBodyKind(core, source, entry));
    const unit = { ...entry.design, body: { ...entry.design.body, meshScale: 1 } };
    meshes.push(await bodyMesh(core, source, unit));
    standIn.push(localBodyMesh(entry.design)?.placeholder === true);
  }
  checkSceneObjects(scene, kinds);
  if (set) setOf(core, set); // the core's own checks of the mesh, before any object runs
  return { scene, kinds, meshes, standIn, draws: drawObjects(scene), notes, set };
}

/** Object i's design (formats.md: an ordinary design whose simulate gives its frames). */
export function preparedObjectDesign(prepared: PreparedScene, index: number): Design {
  const draw = prepared.draws[index];
  return objectDesign(prepared.scene, draw, prepared.kinds[draw.design]);
}

/** Object i's own keys (objects.ts), without building its scaled fields. */
export function preparedObjectKeys(prepared: PreparedScene, index: number): ObjectKeys {
  const draw = prepared.draws[index];
  return objectKeys(prepared.scene, draw, prepared.kinds[draw.design]);
}

/** The core's copy of a set (with its hierarchy), made once per core and mesh. */
const coreSets = new WeakMap<TriangleMesh, WeakMap<HedgehogCore, ContactSet>>();
function setOf(core: HedgehogCore, mesh: TriangleMesh): ContactSet {
  let byCore = coreSets.get(mesh);
  if (!byCore) coreSets.set(mesh, (byCore = new WeakMap()));
  let set = byCore.get(core);
  if (!set) byCore.set(core, (set = core.createSet(mesh)));
  return set;
}

/**
 * Object i's fall: its design simulated with the contact vertices `hedgehog simulate` uses
 * for that design (its design's mesh scaled by its body.meshScale, engine/body-mesh.ts), on
 * the scene's set where it has one.
 */
export function simulateObject(
  core: HedgehogCore,
  prepared: PreparedScene,
  index: number,
): SimulationResult {
  // The object's design as preparedObjectDesign makes it, but for the scaled fields' origin
  // and the history, which the simulation does not read.
  const draw = prepared.draws[index];
  const j = draw.design;
  const base = prepared.scene.designs[j].design;
  const design = {
    ...base,
    ...preparedObjectKeys(prepared, index),
    ...scaledFields(base, draw.size),
  };
  const mesh = prepared.standIn[j] ? localBodyMesh(design)!.mesh : prepared.meshes[j];
  return simulateRaw(core, design, {
    contactVertices: mesh ? scaledMesh(mesh, design.body.meshScale).vertices : undefined,
    set: prepared.set ? setOf(core, prepared.set) : undefined,
  });
}

/** Object i's fall as a worker sends it back: its frames cut to their length (to transfer). */
export interface ObjectFall {
  index: number;
  frames: Float64Array<ArrayBuffer>;
  frameCount: number;
  end: SimulationResult['end'];
}

/** simulateObject in a worker: the fall with its frames in a buffer of their own. */
export function simulateObjectFall(
  core: HedgehogCore,
  prepared: PreparedScene,
  index: number,
): ObjectFall {
  const { frames, frameCount, end } = simulateObject(core, prepared, index);
  return { index, frames: frames.slice(0, frameCount * FRAME_STRIDE), frameCount, end };
}

export interface SceneObject {
  draw: ObjectDraw;
  /** Its own keys: with its design's fields scaled they make its design (objectDesign). */
  keys: ObjectKeys;
  trajectory: Trajectory;
}

export interface SceneRun {
  prepared: PreparedScene;
  objects: SceneObject[];
}

/** Runs objects: resolves with each one's simulation result, in the order of `indices`. */
export type ObjectRunner = (
  indices: readonly number[],
  onDone: (index: number) => void,
) => Promise<SimulationResult[]>;

/** The runner of this thread: one object after the other on `core`. */
export function inThreadRunner(core: HedgehogCore, prepared: PreparedScene): ObjectRunner {
  return async (indices, onDone) =>
    indices.map((i) => {
      const result = simulateObject(core, prepared, i);
      onDone(i);
      return result;
    });
}

/** Objects sent to a worker ahead of its replies: one running, one waiting in its queue. */
const IN_FLIGHT = 2;

/**
 * The runner of a pool of `workers` workers (the CLI's threads, the editor's Web Workers):
 * `run(w, index)` has worker w simulate object `index`. Each worker is kept IN_FLIGHT objects
 * ahead, so that it never waits for its next one; the next goes to whichever replies first.
 * The first failure rejects the run and nothing more is sent, the replies still on their way
 * dropped; so does `stopped()` (checked before each object is sent) giving an error.
 */
export function poolRunner(
  workers: number,
  run: (worker: number, index: number) => Promise<SimulationResult>,
  stopped: () => Error | null = () => null,
): ObjectRunner {
  return (indices, onDone) =>
    new Promise<SimulationResult[]>((resolve, reject) => {
      const results = new Array<SimulationResult>(indices.length);
      if (indices.length === 0) {
        resolve(results);
        return;
      }
      let next = 0;
      let finished = 0;
      let failed = false;
      const fail = (error: unknown) => {
        if (failed) return;
        failed = true;
        reject(error);
      };
      const feed = (worker: number) => {
        if (failed || next >= indices.length) return;
        const stop = stopped();
        if (stop) {
          fail(stop);
          return;
        }
        const slot = next++;
        run(worker, indices[slot]).then((result) => {
          if (failed) return;
          results[slot] = result;
          onDone(indices[slot]);
          if (++finished === indices.length) resolve(results);
          else feed(worker);
        }, fail);
      };
      for (let w = 0; w < workers; w++) for (let k = 0; k < IN_FLIGHT; k++) feed(w);
    });
}

export interface RunOptions {
  /** Called as objects finish: how many are done, of how many. */
  onProgress?: (done: number, total: number) => void;
  /** The objects to run, ascending (a shard's); absent: every object. */
  indices?: readonly number[];
}

/** The objects of the prepared scene (every one, or `options.indices`) run by `runner`, in order. */
export async function runScene(
  prepared: PreparedScene,
  runner: ObjectRunner,
  options: RunOptions = {},
): Promise<SceneRun> {
  const indices = options.indices ?? prepared.draws.map((d) => d.index);
  const total = indices.length;
  let done = 0;
  const results = await runner(indices, () => options.onProgress?.(++done, total));
  const objects = indices.map((index, i) => {
    const draw = prepared.draws[index];
    const keys = preparedObjectKeys(prepared, index);
    const design = { ...prepared.scene.designs[draw.design].design, ...keys };
    return { draw, keys, trajectory: toTrajectory(design, results[i]) };
  });
  return { prepared, objects };
}

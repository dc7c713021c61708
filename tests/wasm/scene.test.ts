// Scenes on the WebAssembly core (formats.md "Scene file"): every object is an ordinary design
// fall (re-simulated alone from the result JSON it gives the same frames to 1e−9), the size
// law's physics, determinism for a seed, gusts that move the landings, and the .glb (Khronos
// validator, three.js GLTFLoader: one animated node per object, one mesh per design, hidden
// before its release, resting where it landed).
import { validateBytes } from 'gltf-validator';
import { AnimationMixer, LoopOnce } from 'three';
import type { AnimationClip, Mesh, Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { framesToFlat } from '../../web/design/trajectory.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';
import { sceneResultGlb, sceneResultJson } from '../../web/share/scene-outputs.js';
import type { SceneRun } from '../../web/scene/run.js';
import {
  inThreadRunner,
  prepareScene,
  preparedObjectDesign,
  runScene,
} from '../../web/scene/run.js';
import { scaledDesign } from '../../web/scene/scaling.js';
import type { BodyKind } from '../../web/scene/scene.js';
import { parseScene } from '../../web/scene/validate.js';

import { exampleScene } from '../support/example-scene.js';

let core: HedgehogCore;
let leaf: Design;
let sphere: Design;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
  sphere = await buildPreset(core, publicAssets, 'sphere');
});

/** The example scene of docs/scenes.md, smaller: 9 leaves and spheres over 5 s. */
function sceneInput(overrides: Record<string, unknown> = {}) {
  const designs = [
    { design: leaf, weight: 2 },
    { design: sphere, weight: 1 },
  ];
  return exampleScene(designs, {
    name: 'yard',
    emitter: { shape: 'box', center: [0, 3, 0], size: [2, 0.5, 2] },
    count: 9,
    release: [0, 1.5],
    seed: 11,
    variation: { tilt: 30, yaw: 180, spin: 1, throw: 0.3, size: 0.2 },
    duration: 5,
    ...overrides,
  });
}

async function run(overrides: Record<string, unknown> = {}): Promise<SceneRun> {
  const { scene } = parseScene(sceneInput(overrides));
  const prepared = await prepareScene(core, publicAssets, scene);
  return runScene(prepared, inThreadRunner(core, prepared));
}

/** Largest difference between two runs' frames, relative to max(1, |value|). */
function frameDifference(a: Trajectory['frames'], b: Trajectory['frames']): number {
  expect(a.length).toBe(b.length);
  const va = framesToFlat(a);
  const vb = framesToFlat(b);
  let worst = 0;
  va.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - vb[k]) / Math.max(1, Math.abs(x)))));
  return worst;
}

let base: SceneRun;
beforeAll(async () => {
  base = await run();
});

describe('a scene run', () => {
  it('draws both designs, releases over the window, sizes over the range', () => {
    const designs = new Set(base.objects.map((o) => o.draw.design));
    expect(designs).toEqual(new Set([0, 1]));
    expect(base.prepared.kinds).toEqual(['thin', 'solid']);
    for (const o of base.objects) {
      expect(o.trajectory.frames[0].t).toBe(0);
      expect(o.trajectory.frames[0].position).toEqual(o.draw.initial.position);
      expect(o.keys.sim.start).toBe(o.draw.release);
    }
  });

  it('every object re-simulated alone from the result JSON gives its frames (1e-9)', async () => {
    const result = JSON.parse(sceneResultJson(base));
    expect(result.format).toBe('hedgehog-scene-result');
    expect(result.objects).toHaveLength(9);
    const designs = [leaf, sphere];
    for (const [i, o] of result.objects.entries()) {
      const d = designs[o.design];
      const s2 = o.size * o.size;
      const own = parseDesign({
        ...structuredClone(d),
        body: { ...d.body, ...o.body },
        air: o.air,
        initial: o.initial,
        sim: o.sim,
        force: { coefficients: d.force.coefficients.map((r) => r.map((x) => x * s2)) },
        // c_T × s³ with s³ = s² · s as the scene forms it (scaling.ts): a settling fall (the
        // scene's default) is sensitive to the last bit of its fields, (x s²) s would not do.
        torque: { coefficients: d.torque.coefficients.map((r) => r.map((x) => x * (s2 * o.size))) },
        origin: undefined,
        history: [],
      });
      const alone = simulateDesign(core, own, {
        contactVertices: await contactVertices(core, publicAssets, own),
      });
      expect(alone.end).toBe(o.end);
      expect(frameDifference(alone.frames, base.objects[i].trajectory.frames)).toBeLessThanOrEqual(
        1e-9,
      );
    }
  });

  it('is the same for the same seed and another for another seed', async () => {
    const again = await run();
    expect(sceneResultJson(again)).toBe(sceneResultJson(base));
    const other = await run({ seed: 12 });
    expect(other.objects[0].trajectory.frames.at(-1)!.position).not.toEqual(
      base.objects[0].trajectory.frames.at(-1)!.position,
    );
  });

  it('gusts change the landings', async () => {
    const calm = await run({ air: { wind: [1.5, 0, 0] } });
    let moved = 0;
    calm.objects.forEach((o, i) => {
      const a = o.trajectory.frames.at(-1)!.position;
      const b = base.objects[i].trajectory.frames.at(-1)!.position;
      if (Math.hypot(a[0] - b[0], a[2] - b[2]) > 0.01) moved++;
    });
    expect(moved).toBeGreaterThanOrEqual(7);
  });

  it("the gusts' clock is the scene's: an object released later meets them at its release time", async () => {
    const o = base.objects.find((x) => x.draw.release > 0.5)!;
    const own = preparedObjectDesign(base.prepared, o.draw.index);
    expect(own.sim.start).toBe(o.draw.release);
    const vertices = await contactVertices(core, publicAssets, own);
    const atZero = simulateDesign(
      core,
      { ...own, sim: { ...own.sim, start: 0 } },
      { contactVertices: vertices },
    );
    expect(
      frameDifference(
        simulateDesign(core, own, { contactVertices: vertices }).frames,
        o.trajectory.frames,
      ),
    ).toBe(0);
    const a = atZero.frames.at(-1)!.position;
    const b = o.trajectory.frames.at(-1)!.position;
    expect(Math.hypot(a[0] - b[0], a[2] - b[2])).toBeGreaterThan(0.01);
  });
});

describe('the size law', () => {
  /** Descent speed at the end of a long fall of the design at size s. */
  function terminalSpeed(design: Design, s: number, kind: BodyKind): number {
    const d = scaledDesign(design, s, kind);
    d.initial = { ...d.initial, position: [0, 3000, 0], angularVelocity: [0, 0, 0] };
    d.sim = { ...d.sim, duration: 60, fps: 10 };
    const frames = simulateDesign(core, d).frames;
    return -frames.at(-1)!.velocity[1];
  }

  it('a solid twice the size falls √2 as fast (mass × s³, drag area × s²)', () => {
    const ratio = terminalSpeed(sphere, 2, 'solid') / terminalSpeed(sphere, 1, 'solid');
    expect(ratio).toBeCloseTo(Math.SQRT2, 3);
  });

  it('a thin body twice the size falls as fast (mass and drag area × s²)', () => {
    const ratio = terminalSpeed(sphere, 2, 'thin') / terminalSpeed(sphere, 1, 'thin');
    expect(ratio).toBeCloseTo(1, 3);
  });
});

function parseGlb(data: Uint8Array): Promise<{ scene: Object3D; animations: AnimationClip[] }> {
  const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer as ArrayBuffer, '', resolve, reject);
  });
}

describe('the scene .glb', () => {
  let bytes: Uint8Array;
  beforeAll(() => {
    bytes = sceneResultGlb(base);
  });

  it('passes the Khronos glTF validator with no error', async () => {
    const report = await validateBytes(bytes);
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
  });

  it('has one animated node per object, one mesh per design shared by its objects', async () => {
    const gltf = await parseGlb(bytes);
    const nodes = gltf.scene.children as Mesh[];
    expect(nodes).toHaveLength(9);
    const geometries = new Map<number, Set<string>>();
    base.objects.forEach((o, i) => {
      expect(nodes[i].name).toBe(o.keys.name.replace(/\s/g, '_').replace(/[[\].:/]/g, ''));
      const set = geometries.get(o.draw.design) ?? new Set();
      set.add(nodes[i].geometry.uuid);
      geometries.set(o.draw.design, set);
    });
    expect([...geometries.values()].map((s) => s.size)).toEqual([1, 1]);
    expect(new Set([...geometries.values()].flatMap((s) => [...s])).size).toBe(2);
    expect(gltf.animations).toHaveLength(1);
    expect(gltf.animations[0].tracks).toHaveLength(27);
  });

  it('hides each object (scale 0) until its release, then it falls at its size and rests where it landed', async () => {
    const gltf = await parseGlb(bytes);
    const nodes = gltf.scene.children;
    const mixer = new AnimationMixer(gltf.scene);
    const action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true; // as a shot holds its last frame
    action.play();
    const late = base.objects.filter((o) => o.draw.release > 0.1);
    expect(late.length).toBeGreaterThan(3);
    for (const o of late) {
      const node = nodes[o.draw.index];
      mixer.setTime(o.draw.release / 2);
      expect(node.scale.toArray()).toEqual([0, 0, 0]);
      const p0 = o.trajectory.frames[0].position;
      node.position.toArray().forEach((x, c) => expect(x).toBeCloseTo(p0[c], 5));
      mixer.setTime(o.draw.release + 0.2);
      node.scale.toArray().forEach((x) => expect(x).toBeCloseTo(o.keys.body.meshScale, 6));
    }
    mixer.setTime(30);
    for (const o of base.objects) {
      const last = o.trajectory.frames.at(-1)!.position;
      nodes[o.draw.index].position.toArray().forEach((x, c) => expect(x).toBeCloseTo(last[c], 5));
    }
  });
});

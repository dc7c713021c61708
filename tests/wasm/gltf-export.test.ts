// The .glb export of a fall, as Blender or a game engine would take it: valid for the Khronos
// glTF validator, read back by three.js' GLTFLoader, one animation key per trajectory frame.
import { validateBytes } from 'gltf-validator';
import type { AnimationClip, Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Design } from '../../web/design/types.js';
import { bodyMesh, contactVertices } from '../../web/engine/body-mesh.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';
import { animationKeys, motionToGlb } from '../../web/share/gltf-export.js';

let core: HedgehogCore;
let leaf: Design;
let fall: Trajectory;
let bytes: Uint8Array;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
  fall = simulateDesign(core, leaf, {
    contactVertices: await contactVertices(core, publicAssets, leaf),
  });
  bytes = motionToGlb(await bodyMesh(core, publicAssets, leaf), fall, { name: leaf.name });
});

function parseGlb(data: Uint8Array): Promise<{ scene: Object3D; animations: AnimationClip[] }> {
  const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer as ArrayBuffer, '', resolve, reject);
  });
}

describe('the .glb of a fall', () => {
  it('passes the Khronos glTF validator with no error', async () => {
    const report = await validateBytes(bytes);
    const errors = report.issues.messages.filter((m) => m.severity === 0);
    expect(errors).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
    // The validator does find errors: an accessor's count made larger than its data.
    const text = new TextDecoder().decode(bytes);
    const at = text.indexOf('"count":') + '"count":'.length;
    const broken = bytes.slice();
    broken[at] = '9'.charCodeAt(0);
    broken[at + 1] = '9'.charCodeAt(0);
    expect((await validateBytes(broken)).issues.numErrors).toBeGreaterThan(0);
  });

  it('loads back with three.js GLTFLoader: the mesh and one animation', async () => {
    const gltf = await parseGlb(bytes);
    let triangles = 0;
    gltf.scene.traverse((o) => {
      const g = (o as { geometry?: { index: { count: number } | null } }).geometry;
      if (g?.index) triangles += g.index.count / 3;
    });
    const mesh = await bodyMesh(core, publicAssets, leaf);
    expect(triangles).toBe(mesh!.triangles.length / 3);
    expect(gltf.animations).toHaveLength(1);
  });

  it('has one key per trajectory frame at 60 fps, the ground contact last', async () => {
    const gltf = await parseGlb(bytes);
    const clip = gltf.animations[0];
    const byPath = (p: string) => clip.tracks.find((t) => t.name.endsWith(`.${p}`))!;
    const position = byPath('position');
    const rotation = byPath('quaternion');
    expect(fall.end).toBe('ground');
    const frames = fall.frames;
    expect(position.times.length).toBe(frames.length);
    expect(rotation.times.length).toBe(frames.length);
    frames.forEach((f, i) => {
      expect(position.times[i]).toBeCloseTo(f.t, 5);
      for (let c = 0; c < 3; c++) expect(position.values[3 * i + c]).toBeCloseTo(f.position[c], 5);
      for (let c = 0; c < 4; c++) {
        expect(rotation.values[4 * i + c]).toBeCloseTo(f.orientation[c], 5);
      }
    });
    // 60 fps keys, the contact as the last one.
    expect(position.times[1] - position.times[0]).toBeCloseTo(1 / 60, 5);
    const last = frames[frames.length - 1];
    expect(position.times[position.times.length - 1]).toBeCloseTo(last.t, 5);
    expect(clip.duration).toBeCloseTo(last.t, 5);
  });

  it('a design without a mesh gets a placeholder; non-finite frames are left out', async () => {
    const diverged: Trajectory = {
      ...fall,
      end: 'diverged',
      frames: [...fall.frames.slice(0, 5), { ...fall.frames[5], position: [NaN, 0, 0] }],
    };
    expect(animationKeys(diverged)).toHaveLength(5);
    const report = await validateBytes(motionToGlb(null, diverged));
    expect(report.issues.numErrors).toBe(0);
  });
});

// `hedgehog scene` with a set and settling (formats.md "Contact, sets …") as a user runs it:
// leaves dropped over a table (an OBJ beside the scene file) come to rest on its top, the
// others on the ground, all lying flat, none ever below the surface under it by more than
// 1 mm; an object that ended "rest" stays where it rests; `contact: "stop"` is today's first
// contact; a missing, broken or too large set mesh and a set that reaches the emitter are bad
// input (exit 2, the key path, nothing written).
import { existsSync, readFileSync, truncateSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';

import { packageRoot } from '../../web/core/load-node.js';
import type { Frame } from '../../web/design/trajectory.js';
import type { Vec3 } from '../../web/design/types.js';
import { rotate } from '../support/quaternion.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-scene-set-');

const TOP = 0.75;
/**
 * A table top: a 1.2 × 0.03 × 0.8 m slab whose top is at y = 0.75, as an OBJ; inside-out (every
 * face wound inward, as some exporters write), which the scene reader turns outward.
 */
function tableObj(): string {
  const [x0, x1, y0, y1, z0, z1] = [-0.6, 0.6, TOP - 0.03, TOP, -0.4, 0.4];
  const v = [];
  for (let k = 0; k < 8; k++) v.push([k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0]);
  const quads = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
  ];
  return (
    v.map((p) => `v ${p.join(' ')}`).join('\n') +
    '\n' +
    quads
      .map(
        (q) =>
          `f ${[...q]
            .reverse()
            .map((i) => i + 1)
            .join(' ')}`,
      )
      .join('\n') +
    '\n'
  );
}

const overTable = ([x, , z]: Vec3) => Math.abs(x) < 0.6 && Math.abs(z) < 0.4;

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- scene files as raw JSON
function sceneFile(overrides: Record<string, unknown> = {}): any {
  return {
    format: 'hedgehog-scene',
    version: 1,
    name: 'table',
    designs: [{ design: 'leaf.json' }],
    // Half over the table, half beside it.
    emitter: { shape: 'box', center: [0.6, 1.6, 0], size: [1.6, 0.2, 0.6] },
    count: 10,
    release: [0, 1],
    seed: 3,
    variation: { tilt: 40, yaw: 180, spin: 1, size: 0.1 },
    duration: 8,
    fps: 30,
    set: { mesh: 'table.obj' },
    ...overrides,
  };
}

/** The leaf mesh's vertices about their mean (within a mm of the preset's centre of mass). */
function leafVertices(): Vec3[] {
  const text = readFileSync(join(packageRoot(), 'public', 'meshes', 'leaf.obj'), 'utf8');
  const v = text
    .split('\n')
    .filter((l) => l.startsWith('v '))
    .map((l) => l.trim().split(/\s+/).slice(1, 4).map(Number) as Vec3);
  const mean = [0, 1, 2].map((k) => v.reduce((s, p) => s + p[k], 0) / v.length);
  return v.map((p) => p.map((x, k) => x - mean[k]) as Vec3);
}

function lowestPoint(vertices: Vec3[], scale: number, f: Frame): Vec3 {
  let best: Vec3 = [0, Infinity, 0];
  for (const p of vertices) {
    const r = rotate(f.orientation, p.map((x) => x * scale) as Vec3);
    const w: Vec3 = [f.position[0] + r[0], f.position[1] + r[1], f.position[2] + r[2]];
    if (w[1] < best[1]) best = w;
  }
  return best;
}

/** How deep the frame's deepest vertex is under the ground or inside the table top (m). */
function depthInside(vertices: Vec3[], scale: number, f: Frame): number {
  let depth = 0;
  for (const p of vertices) {
    const r = rotate(f.orientation, p.map((x) => x * scale) as Vec3);
    const [x, y, z] = [f.position[0] + r[0], f.position[1] + r[1], f.position[2] + r[2]];
    depth = Math.max(depth, -y);
    // Inside the slab: the distance to its nearest face.
    const inside = Math.min(0.6 - Math.abs(x), 0.4 - Math.abs(z), TOP - y, y - (TOP - 0.03));
    depth = Math.max(depth, inside);
  }
  return depth;
}

beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  writeFileSync(file('table.obj'), tableObj());
  writeFileSync(file('scene.json'), JSON.stringify(sceneFile()));
  writeFileSync(file('stop.json'), JSON.stringify(sceneFile({ contact: 'stop' })));
  const small = sceneFile({ contact: 'stop', count: 4, duration: 2 });
  writeFileSync(file('small.json'), JSON.stringify(small));
});

describe('hedgehog scene with a set', () => {
  it('leaves over the table rest on its top, the others on the ground, lying flat', () => {
    const run = hedgehog('scene', file('scene.json'), '-o', file('out.json'), '--threads', '2');
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const result = JSON.parse(readFileSync(file('out.json'), 'utf8'));
    expect(result.contact).toBe('settle');
    expect(result.set).toEqual({ mesh: 'table.obj', scale: 1, up: 'y' });
    const vertices = leafVertices();
    let onTable = 0;
    for (const o of result.objects) {
      expect(o.sim.contact).toBe('settle');
      expect(o.end).toBe('rest');
      const frames: Frame[] = o.frames;
      const last = frames[frames.length - 1];
      const rest = lowestPoint(vertices, o.body.meshScale, last);
      const surface = overTable(rest) ? TOP : 0;
      if (surface === TOP) onTable++;
      expect(Math.abs(rest[1] - surface)).toBeLessThan(2e-3);
      const normal = rotate(last.orientation, [0, 1, 0]);
      expect(Math.abs(normal[1])).toBeGreaterThan(Math.cos((10 * Math.PI) / 180));
      // No vertex of any frame is inside the table top or under the ground by more than 1 mm
      // (and the 1 mm the mesh's vertex mean may be off its centre of mass).
      let deepest = 0;
      for (const f of frames)
        deepest = Math.max(deepest, depthInside(vertices, o.body.meshScale, f));
      expect(deepest).toBeLessThan(2e-3);
    }
    expect(onTable).toBeGreaterThan(0);
    expect(onTable).toBeLessThan(result.objects.length);
  });

  it('the .glb draws the set as a static node after the objects, and is valid', async () => {
    const run = hedgehog('scene', file('scene.json'), '-o', file('out.glb'));
    expect(run.status).toBe(0);
    const bytes = new Uint8Array(readFileSync(file('out.glb')));
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    // The JSON chunk: after the 12-byte header, its length, its type, the text.
    const length = new DataView(bytes.buffer).getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
    expect(json.nodes).toHaveLength(11);
    const set = json.nodes[10];
    expect(set.name).toBe('set');
    expect(set.translation).toBeUndefined();
    const position = json.accessors[json.meshes[set.mesh].primitives[0].attributes.POSITION];
    expect(position.count).toBe(8);
    expect(position.max[1]).toBeCloseTo(TOP, 6);
    expect(json.scenes[0].nodes).toContain(10);
    for (const c of json.animations[0].channels) expect(c.target.node).toBeLessThan(10);
  });

  it('the .glb shards of a scene with a set merge to its whole .glb, the set node once', () => {
    const whole = hedgehog('scene', file('small.json'), '-o', file('small.glb'), '--threads', '1');
    expect(whole.status).toBe(0);
    const parts = [1, 2].map((i) => {
      const part = file(`small-${i}.glb`);
      const run = hedgehog('scene', file('small.json'), '--shard', `${i}/2`, '-o', part);
      expect(run.status).toBe(0);
      return part;
    });
    const merged = hedgehog('merge', ...parts, '-o', file('small-merged.glb'));
    expect(merged.stderr).toBe('');
    expect(merged.status).toBe(0);
    expect(readFileSync(file('small-merged.glb')).equals(readFileSync(file('small.glb')))).toBe(
      true,
    );
  });

  it('contact "stop" ends every object at its first contact, with the ground', () => {
    const run = hedgehog('scene', file('stop.json'), '-o', file('stop-out.json'));
    expect(run.status).toBe(0);
    const result = JSON.parse(readFileSync(file('stop-out.json'), 'utf8'));
    for (const o of result.objects) expect(o.end).toBe('ground');
  });
});

/** [what, change to the scene file (and files beside it), the message must contain]. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases poke at raw JSON
const bad: [string, (s: any) => void, string][] = [
  ['set mesh missing', (s) => (s.set = { mesh: 'gone.obj' }), 'set.mesh: gone.obj: no such file'],
  ['set mesh broken', (s) => (s.set = { mesh: 'broken.obj' }), 'set.mesh: broken.obj'],
  ['set mesh of 301 MB', (s) => (s.set = { mesh: 'huge.stl' }), 'larger than 300 MB'],
  ['set mesh not a mesh', (s) => (s.set = { mesh: 'leaf.json' }), 'set.mesh: leaf.json'],
  [
    'set reaching the emitter',
    (s) => (s.set = { mesh: 'table.obj', scale: 2 }),
    "set: table.obj reaches up to y = 1.5 m, at or above the emitter's bottom",
  ],
  ['set under the ground', (s) => (s.ground = 1), 'set: table.obj lies at or under the ground'],
  ['set up axis unknown', (s) => (s.set = { mesh: 'table.obj', up: 'x' }), 'set.up'],
  ['contact unknown', (s) => (s.contact = 'glue'), 'contact: expected "stop" or "settle"'],
];

describe('bad input', () => {
  beforeAll(() => {
    writeFileSync(file('broken.obj'), 'v 0 0 0\nv 1 0 0\nf 1 2 3\n');
    writeFileSync(file('huge.stl'), '');
    truncateSync(file('huge.stl'), 301 * 2 ** 20); // sparse: nothing is written to disk
  });

  it.each(bad)('%s: exit 2, the key path, nothing written', (_what, change, message) => {
    const scene = sceneFile();
    change(scene);
    writeFileSync(file('bad-scene.json'), JSON.stringify(scene));
    const out = file(`bad-${Math.random().toString(36).slice(2)}.json`);
    const run = hedgehog('scene', file('bad-scene.json'), '-o', out);
    expect(run.stderr).toContain(message);
    expect(run.status).toBe(2);
    expect(existsSync(out)).toBe(false);
  });
});

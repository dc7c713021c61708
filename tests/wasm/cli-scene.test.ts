// `hedgehog scene` as a user runs it: the three outputs, the same bytes on one thread and on
// two, an object's keys making a design whose `hedgehog simulate` gives its frames, and bad
// input refused with exit 2, the key path in the message and nothing written.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-scene-');

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- scene files as raw JSON
let sphere: any;
// eslint-disable-next-line @typescript-eslint/no-explicit-any
function sceneFile(overrides: Record<string, unknown> = {}): any {
  return {
    format: 'hedgehog-scene',
    version: 1,
    name: 'cli',
    designs: [{ design: 'leaf.json', weight: 2 }, { design: structuredClone(sphere) }],
    emitter: { shape: 'disk', center: [0, 3, 0], radius: 1.5 },
    count: 8,
    release: [0, 1],
    seed: 5,
    variation: { tilt: 20, yaw: 180, spin: 1, throw: 0.2, size: 0.15 },
    air: { wind: [1, 0, 0.5], gust: { seed: 9, intensity: [0.6, 0.2] } },
    duration: 4,
    fps: 30,
    ...overrides,
  };
}

beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  expect(hedgehog('preset', 'sphere', '-o', file('sphere.json')).status).toBe(0);
  sphere = JSON.parse(readFileSync(file('sphere.json'), 'utf8'));
  writeFileSync(file('scene.json'), JSON.stringify(sceneFile()));
});

describe('hedgehog scene', () => {
  it('writes the result JSON, the same on one thread and on two', () => {
    const one = hedgehog('scene', file('scene.json'), '-o', file('one.json'), '--threads', '1');
    expect(one.stderr).toBe('');
    expect(one.status).toBe(0);
    const two = hedgehog('scene', file('scene.json'), '-o', file('two.json'), '--threads', '2');
    expect(two.status).toBe(0);
    const text = readFileSync(file('one.json'), 'utf8');
    expect(readFileSync(file('two.json'), 'utf8')).toBe(text);
    const result = JSON.parse(text);
    expect(result.format).toBe('hedgehog-scene-result');
    expect(result.version).toBe(1);
    expect(result.objects).toHaveLength(8);
    expect(Object.keys(result.objects[0])).toEqual(
      expect.arrayContaining(['design', 'size', 'body', 'air', 'initial', 'sim', 'end', 'frames']),
    );
  });

  it('the .glb and the CSV are the same on one thread and on two', () => {
    for (const ext of ['glb', 'csv']) {
      const one = hedgehog('scene', file('scene.json'), '-o', file(`one.${ext}`), '--threads', '1');
      expect(one.stderr).toBe('');
      expect(one.status).toBe(0);
      expect(
        hedgehog('scene', file('scene.json'), '-o', file(`two.${ext}`), '--threads', '2').status,
      ).toBe(0);
      expect(readFileSync(file(`two.${ext}`)).equals(readFileSync(file(`one.${ext}`)))).toBe(true);
    }
    const glb = readFileSync(file('one.glb'));
    expect(glb.readUInt32LE(0)).toBe(0x46546c67);
  });

  it('writes the CSV with the object and the scene time first', () => {
    const rows = readFileSync(file('one.csv'), 'utf8').trim().split('\n');
    expect(rows[0]).toBe(
      'object,scene_t,t,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz',
    );
    const result = JSON.parse(readFileSync(file('one.json'), 'utf8'));
    const frames = result.objects.reduce(
      (n: number, o: { frames: unknown[] }) => n + o.frames.length,
      0,
    );
    expect(rows).toHaveLength(1 + frames);
    const [object, sceneT, t] = rows[1 + result.objects[0].frames.length].split(',').map(Number);
    expect(object).toBe(1);
    expect(t).toBe(0);
    expect(sceneT).toBe(result.objects[1].sim.start);
  });

  it("an object's keys with its design's fields scaled: hedgehog simulate gives its frames", () => {
    const result = JSON.parse(readFileSync(file('one.json'), 'utf8'));
    const designs = [JSON.parse(readFileSync(file('leaf.json'), 'utf8')), sphere];
    for (const i of [0, 3, 7]) {
      const o = result.objects[i];
      const d = structuredClone(designs[o.design]);
      const scale = (rows: number[][], k: number) => rows.map((r) => r.map((x) => x * k));
      // The size law's factors as scaling.ts forms them: s² = s·s, s³ = s²·s.
      d.force.coefficients = scale(d.force.coefficients, o.size * o.size);
      d.torque.coefficients = scale(d.torque.coefficients, o.size * o.size * o.size);
      d.origin = { force: d.force.coefficients, torque: d.torque.coefficients };
      d.history = [];
      Object.assign(d.body, o.body);
      Object.assign(d, { air: o.air, initial: o.initial, sim: o.sim });
      writeFileSync(file(`object-${i}.json`), JSON.stringify(d));
      const run = hedgehog('simulate', file(`object-${i}.json`));
      expect(run.status).toBe(0);
      const alone = JSON.parse(run.stdout);
      expect(alone.end).toBe(o.end);
      expect(alone.frames).toHaveLength(o.frames.length);
      alone.frames.forEach((f: Record<string, number[] | number>, k: number) => {
        const g = o.frames[k];
        for (const key of Object.keys(g)) {
          const a = [f[key]].flat();
          const b = [g[key]].flat() as number[];
          a.forEach((x, c) =>
            expect(Math.abs(x - b[c])).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b[c]))),
          );
        }
      });
    }
  });
});

/** [what, change to the scene file, the message must contain]. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases poke at raw JSON
const bad: [string, (s: any) => void, string][] = [
  ['count over 5000', (s) => (s.count = 5001), 'count: 5001 objects, more than 5000'],
  [
    'design file missing',
    (s) => (s.designs[0].design = 'gone.json'),
    'designs[0].design: gone.json: no such file',
  ],
  [
    'design file invalid',
    (s) => (s.designs[0].design = 'broken.json'),
    'designs[0].design: broken.json: body.inertia: not positive definite',
  ],
  [
    'inline design invalid',
    (s) => (s.designs[1].design.body.mass = -1),
    'designs[1].design.body.mass',
  ],
  [
    'emitter under the ground',
    (s) => (s.emitter.center = [0, -1, 0]),
    'emitter: reaches down to y = -1 m',
  ],
  ['release after the end', (s) => (s.release = [0, 4]), 'release[1]'],
  ['variation out of range', (s) => (s.variation.tilt = 200), 'variation.tilt'],
  ['gust band bad', (s) => (s.air.gust.band = [0, 1]), 'air.gust.band'],
  ['emitter shape unknown', (s) => (s.emitter.shape = 'cloud'), 'emitter.shape'],
];

describe('bad input', () => {
  beforeAll(() => {
    const broken = JSON.parse(readFileSync(file('leaf.json'), 'utf8'));
    broken.body.inertia = [
      [1, 0, 0],
      [0, -1, 0],
      [0, 0, 1],
    ];
    writeFileSync(file('broken.json'), JSON.stringify(broken));
  });

  it.each(bad)('%s: exit 2, the key path, nothing written', (_what, change, message) => {
    const scene = sceneFile();
    change(scene);
    writeFileSync(file('bad-scene.json'), JSON.stringify(scene));
    for (const ext of ['json', 'glb']) {
      const out = file(`bad-${Math.random().toString(36).slice(2)}.${ext}`);
      const run = hedgehog('scene', file('bad-scene.json'), '-o', out);
      expect(run.status).toBe(2);
      expect(run.stderr).toContain(message);
      expect(existsSync(out)).toBe(false);
    }
  });

  it('a scene file that is missing, not JSON, or not given', () => {
    const gone = hedgehog('scene', file('nowhere.json'), '-o', file('x.json'));
    expect(gone.status).toBe(2);
    expect(gone.stderr).toContain('nowhere.json: no such file');
    writeFileSync(file('garbage.json'), '{"count": ');
    expect(hedgehog('scene', file('garbage.json')).status).toBe(2);
    expect(hedgehog('scene').status).toBe(2);
    expect(existsSync(file('x.json'))).toBe(false);
  });

  it('bad options', () => {
    for (const threads of ['0', '-1', '1.5', 'many', '1000']) {
      const run = hedgehog('scene', file('scene.json'), '-o', file('t.json'), '--threads', threads);
      expect(run.status).toBe(2);
      expect(run.stderr).toContain('--threads');
    }
    const ext = hedgehog('scene', file('scene.json'), '-o', file('t.txt'));
    expect(ext.status).toBe(2);
    expect(ext.stderr).toContain('.json, .csv, .glb, .usda or .usdz');
    expect(existsSync(file('t.json')) || existsSync(file('t.txt'))).toBe(false);
  });

  it('unknown keys are reported and ignored', () => {
    writeFileSync(file('extra.json'), JSON.stringify({ ...sceneFile({ count: 2 }), wobble: 1 }));
    const run = hedgehog(
      'scene',
      file('extra.json'),
      '-o',
      file('extra-out.json'),
      '--threads',
      '1',
    );
    expect(run.status).toBe(0);
    expect(run.stderr).toContain('wobble: unknown key, ignored');
  });
});

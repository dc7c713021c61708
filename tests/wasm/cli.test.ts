// The hedgehog command as a user runs it: outputs, exit status 2 with a message naming the
// key path on bad input, and no file written in that case.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-cli-');

let leaf: Record<string, unknown>;
beforeAll(() => {
  const made = hedgehog('preset', 'leaf', '-o', file('leaf.json'));
  expect(made.status).toBe(0);
  leaf = JSON.parse(readFileSync(file('leaf.json'), 'utf8'));
});

describe('hedgehog preset / eval / edit / simulate', () => {
  it('lists the presets', () => {
    const run = hedgehog('preset', '--list');
    expect(run.status).toBe(0);
    expect(run.stdout.split('\n')).toEqual(
      expect.arrayContaining(['leaf', 'sphere', 'maple-seed']),
    );
  });

  it('evaluates c_F and c_T at directions, normalising them', () => {
    writeFileSync(
      file('dirs.json'),
      JSON.stringify([
        [0, 2, 0],
        [1, 0, 0],
      ]),
    );
    const run = hedgehog('eval', file('leaf.json'), '--dirs', file('dirs.json'));
    expect(run.status).toBe(0);
    const out = JSON.parse(run.stdout);
    expect(out.force).toHaveLength(2);
    expect(out.torque[0]).toHaveLength(3);
    // A leaf falling flat feels a drag along +y: the arrow at d = (0, 1, 0) points up.
    expect(out.force[0][1]).toBeGreaterThan(0);
  });

  it('edits: the history grows by the entry and the field changes', () => {
    writeFileSync(
      file('edit.json'),
      JSON.stringify({ field: 'force', op: 'scale', indices: [10, 11, 12], factor: 2 }),
    );
    const run = hedgehog(
      'edit',
      file('leaf.json'),
      '--op',
      file('edit.json'),
      '-o',
      file('edited.json'),
    );
    expect(run.status).toBe(0);
    const edited = JSON.parse(readFileSync(file('edited.json'), 'utf8'));
    expect(edited.history).toHaveLength(1);
    expect(edited.force.coefficients).not.toEqual(leaf.force);
  });

  it('simulates to JSON and to CSV with the header of formats.md', () => {
    expect(hedgehog('simulate', file('leaf.json'), '-o', file('fall.csv')).status).toBe(0);
    const csv = readFileSync(file('fall.csv'), 'utf8').trim().split('\n');
    expect(csv[0]).toBe('t,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz');
    expect(csv.length).toBeGreaterThan(10);
    const json = hedgehog('simulate', file('leaf.json'));
    const trajectory = JSON.parse(json.stdout);
    expect(trajectory.format).toBe('hedgehog-trajectory');
    expect(['duration', 'ground']).toContain(trajectory.end);
    expect(trajectory.frames.length).toBe(csv.length - 1);
  });
});

/** Invalid designs of formats.md: [what, change to the leaf design, expected message]. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases poke at raw JSON
const invalid: [string, (d: any) => void, string][] = [
  ['wrong type', (d) => (d.body.mass = '0.002'), 'body.mass'],
  ['non-positive mass', (d) => (d.body.mass = 0), 'body.mass'],
  ['negative mass', (d) => (d.body.mass = -1), 'body.mass'],
  [
    'inertia not positive definite',
    (d) =>
      (d.body.inertia = [
        [1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    'body.inertia: not positive definite',
  ],
  [
    'inertia wrong length',
    (d) =>
      (d.body.inertia = [
        [1, 0, 0],
        [0, 1, 0],
      ]),
    'body.inertia',
  ],
  ['coefficient rows missing', (d) => d.force.coefficients.pop(), 'force.coefficients'],
  [
    'coefficient not a number',
    (d) => (d.torque.coefficients[5][1] = null),
    'torque.coefficients[5][1]',
  ],
  ['vector of wrong length', (d) => (d.initial.position = [0, 1]), 'initial.position'],
  ['wrong format', (d) => (d.format = 'something-else'), 'format'],
  ['unknown version', (d) => (d.version = 99), 'version'],
  [
    'history index out of range',
    (d) => (d.history = [{ field: 'force', op: 'scale', indices: [900], factor: 2 }]),
    'history[0].indices[0]',
  ],
  [
    'history unknown op',
    (d) => (d.history = [{ field: 'force', op: 'explode', indices: [1] }]),
    'history[0].op',
  ],
];

describe('bad input', () => {
  it.each(invalid)(
    '%s: exit 2, message names the key, nothing written',
    (_what, change, message) => {
      const design = structuredClone(leaf);
      change(design);
      writeFileSync(file('bad.json'), JSON.stringify(design));
      const out = file(`out-${Math.random().toString(36).slice(2)}.json`);
      const run = hedgehog('simulate', file('bad.json'), '-o', out);
      expect(run.status).toBe(2);
      expect(run.stderr).toContain(message);
      expect(existsSync(out)).toBe(false);
    },
  );

  it('a non-finite number (1e999 reads as Infinity) is refused', () => {
    const text = JSON.stringify(leaf).replace('"density":1.225', '"density":1e999');
    writeFileSync(file('inf.json'), text);
    const run = hedgehog('simulate', file('inf.json'), '-o', file('inf-out.json'));
    expect(run.status).toBe(2);
    expect(run.stderr).toContain('air.density');
    expect(existsSync(file('inf-out.json'))).toBe(false);
  });

  it('a file that is not JSON, and a missing file, are refused', () => {
    writeFileSync(file('garbage.json'), '{"format": "hedgehog-design", ');
    expect(hedgehog('simulate', file('garbage.json')).status).toBe(2);
    const missing = hedgehog('simulate', file('missing.json'));
    expect(missing.status).toBe(2);
    expect(missing.stderr).toContain('no such file');
  });

  it.each([
    ['factor 0', { field: 'force', op: 'scale', indices: [1], factor: 0 }, 'factor'],
    ['factor 1e12', { field: 'force', op: 'scale', indices: [1], factor: 1e12 }, 'factor'],
    ['empty selection', { field: 'force', op: 'scale', indices: [], factor: 2 }, 'indices'],
    [
      'index out of range',
      { field: 'force', op: 'scale', indices: [500], factor: 2 },
      'indices[0]',
    ],
    ['unknown field', { field: 'lift', op: 'scale', indices: [1], factor: 2 }, 'field'],
  ])('edit with %s is refused and writes nothing', (_what, edit, message) => {
    writeFileSync(file('bad-edit.json'), JSON.stringify(edit));
    const out = file('never.json');
    const run = hedgehog('edit', file('leaf.json'), '--op', file('bad-edit.json'), '-o', out);
    expect(run.status).toBe(2);
    expect(run.stderr).toContain(message);
    expect(existsSync(out)).toBe(false);
  });

  it('an unknown preset and an unknown command are bad input', () => {
    expect(hedgehog('preset', 'teapot').status).toBe(2);
    expect(hedgehog('fly').status).toBe(2);
  });
});

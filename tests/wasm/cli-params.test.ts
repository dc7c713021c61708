// `hedgehog edit --op params.json` as a user runs it: the params entry is kept (with the values
// before it), replayed, simulated and shared; a bad one is bad input (exit 2, the key path,
// nothing written); a diverged run says why on stderr and still gives its trajectory.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-cli-params-');

interface DesignFile {
  initial: { position: number[] };
  history: Record<string, unknown>[];
  [key: string]: unknown;
}
const read = (name: string) => JSON.parse(readFileSync(file(name), 'utf8')) as DesignFile;
const write = (name: string, value: unknown) => writeFileSync(file(name), JSON.stringify(value));

beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  write('height.json', { op: 'params', set: { 'initial.position': [0, 5, 0] } });
  const run = hedgehog(
    'edit',
    file('leaf.json'),
    '--op',
    file('height.json'),
    '-o',
    file('tall.json'),
  );
  expect(run.stderr).toBe('');
  expect(run.status).toBe(0);
});

describe('hedgehog edit --op params.json', () => {
  it('keeps the entry with the values before it, and the design’s own value', () => {
    const tall = read('tall.json');
    expect(tall.initial.position).toEqual([0, 5, 0]);
    expect(tall.history).toEqual([
      {
        op: 'params',
        set: { 'initial.position': [0, 5, 0] },
        from: { 'initial.position': read('leaf.json').initial.position },
      },
    ]);
  });

  it('simulates from the new value, and a field edit after it replays', () => {
    const run = hedgehog('simulate', file('tall.json'));
    expect(run.status).toBe(0);
    expect(JSON.parse(run.stdout).frames[0].position).toEqual([0, 5, 0]);
    write('scale.json', { field: 'force', op: 'scale', indices: [1, 2, 3], factor: 1.5 });
    const edited = hedgehog(
      'edit',
      file('tall.json'),
      '--op',
      file('scale.json'),
      '-o',
      file('both.json'),
    );
    expect(edited.status).toBe(0);
    expect(read('both.json').history).toHaveLength(2);
  });

  it('shares it: the link decodes to the same design and history', () => {
    const link = hedgehog('link', file('both.json'));
    expect(link.status).toBe(0);
    const decoded = hedgehog('link', '--decode', link.stdout.trim(), '-o', file('back.json'));
    expect(decoded.status).toBe(0);
    const back = read('back.json');
    const both = read('both.json');
    expect(back.history).toEqual(both.history);
    expect(back.initial).toEqual(both.initial);
  });

  const bad: [string, string, string][] = [
    ['an unknown key', '{"op":"params","set":{"air.viscosity":1}}', 'edit.set["air.viscosity"]'],
    [
      'a coefficient key',
      '{"op":"params","set":{"force.coefficients":[]}}',
      'edit.set["force.coefficients"]',
    ],
    [
      'a non-finite number',
      '{"op":"params","set":{"air.density":1e999}}',
      'edit.set["air.density"]: not a finite number',
    ],
    [
      'a zero quaternion',
      '{"op":"params","set":{"initial.orientation":[0,0,0,0]}}',
      'edit.set["initial.orientation"]: [0, 0, 0, 0] is the zero quaternion, must be a unit quaternion',
    ],
    [
      'a negative mass',
      '{"op":"params","set":{"body.mass":-0.002}}',
      'edit.set["body.mass"]: -0.002 is out of range, must be in [1e-07, 1000] kg',
    ],
    [
      'an absurd density',
      '{"op":"params","set":{"air.density":1e6}}',
      'edit.set["air.density"]: 1000000 is out of range',
    ],
    ['NaN', '{"op":"params","set":{"air.density":NaN}}', 'edit is not valid JSON'],
  ];
  for (const [what, text, message] of bad) {
    it(`refuses ${what}: exit 2, the key path, nothing written`, () => {
      writeFileSync(file('bad.json'), text);
      const out = file(`out-${what.replace(/\W+/g, '-')}.json`);
      const run = hedgehog('edit', file('leaf.json'), '--op', file('bad.json'), '-o', out);
      expect(run.status).toBe(2);
      expect(run.stderr).toContain(message);
      expect(existsSync(out)).toBe(false);
    });
  }
});

describe('a diverged run', () => {
  it('exits 0 with its trajectory and says why on stderr', () => {
    const leaf = read('leaf.json') as Record<string, Record<string, unknown>>;
    leaf.gravity = [0, -100, 0] as unknown as Record<string, unknown>;
    leaf.air.density = 0;
    leaf.sim.duration = 30;
    leaf.sim.ground = -1e5;
    write('falls-fast.json', leaf);
    const run = hedgehog('simulate', file('falls-fast.json'));
    expect(run.status).toBe(0);
    expect(JSON.parse(run.stdout).end).toBe('diverged');
    expect(run.stderr).toMatch(/^hedgehog simulate: the run diverged at t = [\d.]+ s.+\n$/);
  });
});

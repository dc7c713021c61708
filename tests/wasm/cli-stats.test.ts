// hedgehog stats and hedgehog ensemble as a user runs them: the statistics agree with the
// trajectory `hedgehog simulate` gives, ensemble member 0 is the design's own fall and every
// member's statistics are those of a design started from its `initial`, a seed gives the
// same ensemble, the radii hold what they say, and bad input exits 2 writing nothing.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import { motionStats } from '../../web/design/stats.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Design } from '../../web/design/types.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-stats-');

function json(run: { status: number | null; stdout: string; stderr: string }) {
  expect(run.stderr).toBe('');
  expect(run.status).toBe(0);
  return JSON.parse(run.stdout);
}

let leaf: Record<string, unknown>;
beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  leaf = JSON.parse(readFileSync(file('leaf.json'), 'utf8'));
});

describe('hedgehog stats', () => {
  it('prints the keys of formats.md, in agreement with the trajectory of hedgehog simulate', () => {
    const stats = json(hedgehog('stats', file('leaf.json')));
    expect(Object.keys(stats)).toEqual([
      'end',
      'duration',
      'drop',
      'descent_speed',
      'lateral_max',
      'lateral_path',
      'swings',
      'tilt_max',
      'spin_rate',
      'turns',
      'landing',
      'regime',
      'reynolds',
      'inertia_ratio',
      'model_note',
    ]);
    const trajectory: Trajectory = json(hedgehog('simulate', file('leaf.json')));
    expect(stats).toEqual(motionStats(trajectory, leaf as unknown as Design));
    expect(stats.reynolds).toBeGreaterThan(0);
    // And directly from the frames, for the keys that are read off them.
    const first = trajectory.frames[0];
    const last = trajectory.frames[trajectory.frames.length - 1];
    expect(stats.end).toBe(trajectory.end);
    expect(stats.duration).toBe(last.t - first.t);
    expect(stats.drop).toBe(first.position[1] - last.position[1]);
    expect(stats.landing).toEqual({ x: last.position[0], z: last.position[2], t: last.t });
  });

  it('writes to -o', () => {
    expect(hedgehog('stats', file('leaf.json'), '-o', file('stats.json')).status).toBe(0);
    expect(JSON.parse(readFileSync(file('stats.json'), 'utf8'))).toEqual(
      json(hedgehog('stats', file('leaf.json'))),
    );
  });
});

describe('hedgehog ensemble', () => {
  let ensemble: {
    members: { initial: Record<string, unknown>; stats: Record<string, unknown> }[];
    radius_50: number;
    radius_90: number;
    landing_time: { min: number; median: number; max: number };
  };
  const ensembleArgs = [
    'ensemble',
    file('leaf.json'),
    '--count',
    '12',
    '--seed',
    '5',
    '--tilt',
    '15',
    '--spin',
    '2',
    '--throw',
    '0.3',
  ];
  beforeAll(() => {
    ensemble = json(hedgehog(...ensembleArgs));
  });

  it('member 0 is the design’s own fall', () => {
    expect(Object.keys(ensemble)).toEqual(['members', 'radius_50', 'radius_90', 'landing_time']);
    expect(ensemble.members).toHaveLength(12);
    expect(ensemble.members[0].initial).toEqual(leaf.initial);
    expect(ensemble.members[0].stats).toEqual(json(hedgehog('stats', file('leaf.json'))));
  });

  it('each member is the fall of the design started from its initial values', () => {
    for (const k of [1, 7]) {
      const member = ensemble.members[k];
      expect(member.initial).not.toEqual(leaf.initial);
      writeFileSync(file(`member-${k}.json`), JSON.stringify({ ...leaf, initial: member.initial }));
      expect(json(hedgehog('stats', file(`member-${k}.json`)))).toEqual(member.stats);
    }
  });

  it('is deterministic for a seed; another seed gives other starts', () => {
    const args = [...ensembleArgs];
    expect(json(hedgehog(...args))).toEqual(ensemble);
    args[5] = '6';
    const other = json(hedgehog(...args));
    expect(other.members[0]).toEqual(ensemble.members[0]);
    expect(other.members[1].initial).not.toEqual(ensemble.members[1].initial);
  });

  it('radius_50 ≤ radius_90, holding half and 90% of the landings about their mean', () => {
    const landings = ensemble.members.map(
      (m) => m.stats.landing as { x: number; z: number; t: number },
    );
    expect(landings.every((l) => l !== null)).toBe(true);
    const cx = landings.reduce((s, l) => s + l.x, 0) / landings.length;
    const cz = landings.reduce((s, l) => s + l.z, 0) / landings.length;
    const d = landings.map((l) => Math.hypot(l.x - cx, l.z - cz));
    expect(ensemble.radius_50).toBeLessThanOrEqual(ensemble.radius_90);
    expect(ensemble.radius_50).toBeGreaterThan(0);
    expect(d.filter((x) => x <= ensemble.radius_50).length).toBeGreaterThanOrEqual(6);
    expect(d.filter((x) => x < ensemble.radius_50).length).toBeLessThan(6);
    expect(d.filter((x) => x <= ensemble.radius_90).length).toBeGreaterThanOrEqual(
      Math.ceil(0.9 * 12),
    );
    const times = landings.map((l) => l.t);
    expect(ensemble.landing_time.min).toBe(Math.min(...times));
    expect(ensemble.landing_time.max).toBe(Math.max(...times));
    expect(ensemble.landing_time.median).toBeGreaterThanOrEqual(ensemble.landing_time.min);
    expect(ensemble.landing_time.median).toBeLessThanOrEqual(ensemble.landing_time.max);
  });

  it('defaults: 32 members', () => {
    expect(json(hedgehog('ensemble', file('leaf.json'))).members).toHaveLength(32);
  });
});

describe('bad input: exit 2 with a message, nothing written', () => {
  const cases: [string, string[], RegExp][] = [
    ['stats without a design', ['stats'], /usage: hedgehog stats/],
    ['stats of a missing file', ['stats', 'missing.json'], /missing\.json: no such file/],
    ['stats of an invalid design', ['stats', 'BAD'], /body\.mass/],
    ['ensemble of an invalid design', ['ensemble', 'BAD'], /body\.mass/],
    ['a count of 0', ['ensemble', 'LEAF', '--count', '0'], /--count 0: expected an integer/],
    ['a fractional count', ['ensemble', 'LEAF', '--count', '2.5'], /--count 2\.5/],
    ['a negative seed', ['ensemble', 'LEAF', '--seed', '-1'], /--seed -1/],
    ['a tilt that is not a number', ['ensemble', 'LEAF', '--tilt', 'ten'], /--tilt ten/],
    ['a negative spin', ['ensemble', 'LEAF', '--spin', '-2'], /--spin -2/],
    ['a negative throw', ['ensemble', 'LEAF', '--throw', '-0.1'], /--throw -0\.1/],
    ['an unknown option', ['ensemble', 'LEAF', '--yaw', '3'], /unknown option --yaw/],
  ];
  it.each(cases)('%s', (_what, args, message) => {
    const bad = structuredClone(leaf) as { body: { mass: number } };
    bad.body.mass = -1;
    writeFileSync(file('bad.json'), JSON.stringify(bad));
    const out = file(`out-${Math.random().toString(36).slice(2)}.json`);
    const argv = args.map((a) =>
      a === 'BAD' ? file('bad.json') : a === 'LEAF' ? file('leaf.json') : a,
    );
    const run = hedgehog(...argv, '-o', out);
    expect(run.status).toBe(2);
    expect(run.stderr).toMatch(message);
    expect(run.stdout).toBe('');
    expect(existsSync(out)).toBe(false);
  });
});

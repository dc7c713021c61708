// hedgehog land as a user runs it: five points reachable by construction (the landings of
// random perturbed starts) are hit within 2 cm, by one params entry that changes only the
// free quantities; a landing time is met within 0.1 s; an unreachable point exits 1 and
// writes nothing; bad options exit 2 and write nothing.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import { perturbedStarts, seededRandom } from '../../web/engine/perturb.js';
import type { Design } from '../../web/design/types.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-land-');

interface Landing {
  x: number;
  z: number;
  t: number;
}

let leaf: Design;
beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  leaf = JSON.parse(readFileSync(file('leaf.json'), 'utf8'));
});

function landingOf(path: string): Landing {
  const run = hedgehog('stats', path);
  expect(run.status, run.stderr).toBe(0);
  return JSON.parse(run.stdout).landing as Landing;
}

/** A design with everything but the free quantities and the history: what must not change. */
function fixedPart(design: Design): unknown {
  const copy = structuredClone(design) as unknown as Record<string, Record<string, unknown>>;
  delete copy.initial.orientation;
  delete copy.initial.angularVelocity;
  delete copy.initial.velocity;
  delete (copy.air.gust as Record<string, unknown>).seed;
  delete copy.history;
  return copy;
}

/** Targets reachable by construction: where random perturbed starts land. */
function reachableTargets(count: number, seed: number): Landing[] {
  const random = seededRandom(seed);
  const starts = perturbedStarts(leaf.initial, count + 1, 1000 + Math.floor(random() * 1e6), {
    tilt: 30,
    spin: 3,
    throw: 3,
  }).slice(1);
  return starts.map((initial, i) => {
    writeFileSync(file(`start-${seed}-${i}.json`), JSON.stringify({ ...leaf, initial }));
    return landingOf(file(`start-${seed}-${i}.json`));
  });
}

describe('hedgehog land', () => {
  let targets: Landing[];
  beforeAll(() => {
    targets = reachableTargets(5, 11);
  });

  it('hits five reachable points within 2 cm with one params entry of the free quantities', () => {
    const own = landingOf(file('leaf.json'));
    targets.forEach((target, i) => {
      // Far enough from the design's own landing that a change is needed.
      expect(Math.hypot(target.x - own.x, target.z - own.z)).toBeGreaterThan(0.02);
      const out = file(`landed-${i}.json`);
      const run = hedgehog('land', file('leaf.json'), '--at', `${target.x},${target.z}`, '-o', out);
      expect(run.status, run.stderr).toBe(0);
      const summary = JSON.parse(run.stdout);
      expect(summary.reached).toBe(true);
      expect(summary.evaluations).toBeGreaterThan(1);
      const landed: Design = JSON.parse(readFileSync(out, 'utf8'));
      expect(landed.history).toHaveLength(leaf.history.length + 1);
      const entry = landed.history[landed.history.length - 1] as {
        op: string;
        set: Record<string, unknown>;
      };
      expect(entry.op).toBe('params');
      for (const key of Object.keys(entry.set)) {
        expect(['initial.orientation', 'initial.angularVelocity', 'initial.velocity']).toContain(
          key,
        );
      }
      expect(fixedPart(landed)).toEqual(fixedPart(leaf));
      expect(landed.initial.position).toEqual(leaf.initial.position);
      // The fall the written design gives (not the solver's word for it).
      const hit = landingOf(out);
      expect(Math.hypot(hit.x - target.x, hit.z - target.z)).toBeLessThanOrEqual(0.02);
      expect(Math.hypot(hit.x - summary.landing.x, hit.z - summary.landing.z)).toBe(0);
    });
  });

  it('changes only the quantities named by --free (throw only: the velocity)', () => {
    const target = targets[0];
    const out = file('throw-only.json');
    const run = hedgehog(
      'land',
      file('leaf.json'),
      '--at',
      `${target.x},${target.z}`,
      '--free',
      'throw',
      '-o',
      out,
    );
    expect(run.status, run.stderr).toBe(0);
    const landed: Design = JSON.parse(readFileSync(out, 'utf8'));
    const entry = landed.history[landed.history.length - 1] as { set: Record<string, unknown> };
    expect(Object.keys(entry.set)).toEqual(['initial.velocity']);
    expect(landed.initial.orientation).toEqual(leaf.initial.orientation);
    expect(landed.initial.angularVelocity).toEqual(leaf.initial.angularVelocity);
    const hit = landingOf(out);
    expect(Math.hypot(hit.x - target.x, hit.z - target.z)).toBeLessThanOrEqual(0.02);
  });

  it('meets a landing time within 0.1 s where one is asked', () => {
    const target = targets[1];
    const time = target.t + 0.05;
    const out = file('timed.json');
    const run = hedgehog(
      'land',
      file('leaf.json'),
      '--at',
      `${target.x},${target.z}`,
      '--time',
      String(time),
      '-o',
      out,
    );
    expect(run.status, run.stderr).toBe(0);
    const hit = landingOf(out);
    expect(Math.hypot(hit.x - target.x, hit.z - target.z)).toBeLessThanOrEqual(0.02);
    expect(Math.abs(hit.t - time)).toBeLessThanOrEqual(0.1);
  });

  it('an unreachable point exits 1 with the closest landing and writes nothing', () => {
    const out = file('unreachable.json');
    const run = hedgehog('land', file('leaf.json'), '--at', '25,0', '-o', out);
    expect(run.status).toBe(1);
    expect(run.stderr).toMatch(/closest landing \(/);
    expect(run.stderr).toMatch(/evaluations; nothing written/);
    expect(existsSync(out)).toBe(false);
  });

  it.each([
    ['--at with one number', ['--at', '0.3'], '--at 0.3'],
    ['--at not a number', ['--at', 'a,0'], '--at X'],
    ['unknown free quantity', ['--at', '0.3,0', '--free', 'tilt,wobble'], 'wobble'],
    ['negative tolerance', ['--at', '0.3,0', '--tol', '-1'], '--tol'],
    ['negative time', ['--at', '0.3,0', '--time', '-2'], '--time'],
  ])('bad input (%s): exit 2, message names it, nothing written', (_what, args, message) => {
    const out = file(`bad-${Math.random().toString(36).slice(2)}.json`);
    const run = hedgehog('land', file('leaf.json'), ...args, '-o', out);
    expect(run.status).toBe(2);
    expect(run.stderr).toContain(message);
    expect(existsSync(out)).toBe(false);
  });
});

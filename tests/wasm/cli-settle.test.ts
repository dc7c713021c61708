// `hedgehog simulate` and `hedgehog stats` of a design with sim.contact "settle" as a user runs
// them: the leaf lands, slides, turns over and ends "rest" lying flat on the ground, whether
// dropped flat or on its edge; no vertex of its mesh ever goes below the ground by more than
// 1 mm; the same design with "stop" (and a design without the key) ends at the first contact;
// a bad contact key is bad input (exit 2, the key path, nothing written).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

import { packageRoot } from '../../web/core/load-node.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Quat, Vec3 } from '../../web/design/types.js';
import { rotate } from '../support/quaternion.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-cli-settle-');

type DesignFile = Record<string, Record<string, unknown>> & { sim: Record<string, unknown> };
const read = (name: string) => JSON.parse(readFileSync(file(name), 'utf8')) as DesignFile;
const write = (name: string, value: unknown) => writeFileSync(file(name), JSON.stringify(value));

/** The leaf mesh's vertices about its centre of mass (as the preset centres them). */
function leafVertices(): Vec3[] {
  const text = readFileSync(join(packageRoot(), 'public', 'meshes', 'leaf.obj'), 'utf8');
  const v = text
    .split('\n')
    .filter((l) => l.startsWith('v '))
    .map((l) => l.trim().split(/\s+/).slice(1, 4).map(Number) as Vec3);
  return v;
}

function simulate(name: string): Trajectory {
  const run = hedgehog('simulate', file(name));
  expect(run.stderr).toBe('');
  expect(run.status).toBe(0);
  return JSON.parse(run.stdout) as Trajectory;
}

/** Degrees between the leaf's normal (its body y, the thin axis) and the vertical. */
function tilt(q: Quat): number {
  return (Math.acos(Math.min(1, Math.abs(rotate(q, [0, 1, 0])[1]))) * 180) / Math.PI;
}

let leaf: DesignFile;
let centre: Vec3;
beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  leaf = read('leaf.json');
  // The mesh's vertex mean, to centre it where the preset's mass properties are not at hand:
  // the lowest-point check below allows the 1 mm the offset could make.
  const v = leafVertices();
  centre = [0, 1, 2].map((k) => v.reduce((s, p) => s + p[k], 0) / v.length) as Vec3;
});

describe('hedgehog simulate with sim.contact "settle"', () => {
  it('a design without the key stops at the first contact, and is written with "stop"', () => {
    expect(leaf.sim.contact).toBe('stop');
    expect(leaf.sim.friction).toBe(0.5);
    expect(leaf.sim.restitution).toBe(0);
    expect(simulate('leaf.json').end).toBe('ground');
  });

  for (const [name, orientation] of [
    ['the preset’s tilted start', null],
    ['dropped flat', [0, 0, 0, 1]],
    ['dropped on its edge', [Math.sin(Math.PI / 4), 0, 0, Math.cos(Math.PI / 4)]],
  ] as const) {
    it(`${name}: ends "rest" lying flat on the ground within 2 s of landing`, () => {
      const design = structuredClone(leaf);
      design.sim.contact = 'settle';
      design.sim.duration = 12;
      if (orientation) design.initial.orientation = [...orientation];
      write('settle.json', design);
      const trajectory = simulate('settle.json');
      expect(trajectory.end).toBe('rest');
      const vertices = leafVertices().map((p) => p.map((x, k) => x - centre[k]) as Vec3);
      const lowest = (f: Trajectory['frames'][number]) =>
        Math.min(...vertices.map((p) => f.position[1] + rotate(f.orientation, p)[1]));
      const heights = trajectory.frames.map(lowest);
      expect(Math.min(...heights)).toBeGreaterThan(-2e-3);
      const landed = trajectory.frames[heights.findIndex((h) => h < 2e-3)].t;
      const last = trajectory.frames[trajectory.frames.length - 1];
      expect(last.t - landed).toBeLessThanOrEqual(2);
      expect(tilt(last.orientation)).toBeLessThan(10);
      expect(last.position[1]).toBeLessThan(0.01);
      const stats = JSON.parse(hedgehog('stats', file('settle.json')).stdout);
      expect(stats.end).toBe('rest');
      expect(stats.landing).toEqual({ x: last.position[0], z: last.position[2], t: last.t });
    });
  }

  it('refuses a contact key that is not "stop" or "settle" (exit 2, nothing written)', () => {
    const design = structuredClone(leaf);
    design.sim.contact = 'bounce';
    write('bad.json', design);
    const run = hedgehog('simulate', file('bad.json'), '-o', file('bad-out.json'));
    expect(run.status).toBe(2);
    expect(run.stderr).toContain('sim.contact');
    expect(run.stderr).toContain('"stop" or "settle"');
    expect(existsSync(file('bad-out.json'))).toBe(false);
    design.sim.contact = 'settle';
    design.sim.friction = -1;
    write('bad.json', design);
    const friction = hedgehog('simulate', file('bad.json'));
    expect(friction.status).toBe(2);
    expect(friction.stderr).toContain('sim.friction');
  });
});

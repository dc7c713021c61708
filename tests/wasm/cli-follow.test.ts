// hedgehog follow as a user runs it: a target made from an edited design (a force edit and a
// throw) is recovered from the unedited design by ordinary history entries (RMS at most a
// quarter of before and at most 2 cm, checked on the written design's own fall), its link
// within 8 KB; every bad CSV exits 2 naming the row or column and writes nothing.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import type { Design } from '../../web/design/types.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-follow-');

function ok(run: { status: number | null; stdout: string; stderr: string }) {
  expect(run.status, run.stderr).toBe(0);
  return run;
}

/** t, px, py, pz of a trajectory CSV (formats.md's header). */
function positions(csv: string): number[][] {
  const [header, ...rows] = csv.trim().split('\n');
  const cols = header.split(',');
  const at = ['t', 'px', 'py', 'pz'].map((c) => cols.indexOf(c));
  return rows.map((r) => {
    const v = r.split(',').map(Number);
    return at.map((i) => v[i]);
  });
}

/** RMS distance between a fall and the target at the target's rows (the fall held after it ends). */
function rmsAgainst(fall: number[][], target: number[][]): number {
  let sum = 0;
  for (const [t, x, y, z] of target) {
    let k = fall.findIndex((f) => f[0] >= t - 1e-9);
    if (k < 0) k = fall.length - 1;
    const f = fall[k];
    expect(Math.abs(f[0] - t) < 1e-9 || k === fall.length - 1).toBe(true);
    sum += (f[1] - x) ** 2 + (f[2] - y) ** 2 + (f[3] - z) ** 2;
  }
  return Math.sqrt(sum / target.length);
}

/** The 40-odd samples within 0.6 rad of +y (the leaf's straight-fall wind), brush-weighted. */
function upwardBrush(samples: number) {
  const indices: number[] = [];
  const weights: number[] = [];
  for (let i = 0; i < samples; i++) {
    const z = 1 - (2 * i + 1) / samples;
    const y = Math.sqrt(1 - z * z) * Math.sin(i * Math.PI * (3 - Math.sqrt(5)));
    const theta = Math.acos(Math.min(1, y));
    if (theta < 0.6) {
      indices.push(i);
      weights.push(Math.max(0.001, Number((1 - (theta / 0.6) ** 2).toFixed(3))));
    }
  }
  return { indices, weights };
}

let leaf: Design;
let target: string;
beforeAll(() => {
  ok(hedgehog('preset', 'leaf', '-o', file('leaf.json')));
  leaf = JSON.parse(readFileSync(file('leaf.json'), 'utf8'));
  // The target: the leaf with 20% less force near its wind direction, thrown sideways.
  const edit = { field: 'force', op: 'scale', ...upwardBrush(leaf.samples), factor: 0.8 };
  writeFileSync(file('edit.json'), JSON.stringify(edit));
  ok(hedgehog('edit', file('leaf.json'), '--op', file('edit.json'), '-o', file('edited.json')));
  const edited = JSON.parse(readFileSync(file('edited.json'), 'utf8'));
  edited.initial.velocity = [0.3, 0, -0.1];
  writeFileSync(file('edited.json'), JSON.stringify(edited));
  ok(hedgehog('simulate', file('edited.json'), '-o', file('edited.csv')));
  // Its first 2 s, as a tracker would give it: t,px,py,pz only.
  const rows = positions(readFileSync(file('edited.csv'), 'utf8')).filter(([t]) => t <= 2 + 1e-9);
  target = ['t,px,py,pz', ...rows.map((r) => r.join(','))].join('\n') + '\n';
  writeFileSync(file('target.csv'), target);
});

describe('hedgehog follow', () => {
  it('recovers a target made from an edited design with ordinary entries', () => {
    const run = ok(
      hedgehog('follow', file('leaf.json'), '--path', file('target.csv'), '-o', file('out.json')),
    );
    const summary = JSON.parse(run.stdout);
    const targetRows = positions(target);
    // Before: the design's own fall against the target, computed here.
    ok(hedgehog('simulate', file('leaf.json'), '-o', file('leaf.csv')));
    const before = rmsAgainst(positions(readFileSync(file('leaf.csv'), 'utf8')), targetRows);
    expect(summary.rms_before).toBeCloseTo(before, 9);
    // After: the written design's own fall.
    ok(hedgehog('simulate', file('out.json'), '-o', file('out.csv')));
    const after = rmsAgainst(positions(readFileSync(file('out.csv'), 'utf8')), targetRows);
    expect(summary.rms_after).toBeCloseTo(after, 9);
    expect(after).toBeLessThanOrEqual(before / 4);
    expect(after).toBeLessThanOrEqual(0.02);

    const out: Design = JSON.parse(readFileSync(file('out.json'), 'utf8'));
    const added = out.history.slice(leaf.history.length);
    expect(added.length).toBeGreaterThan(0);
    expect(added.filter((e) => e.op === 'params').length).toBeLessThanOrEqual(1);
    for (const e of added) {
      expect(['scale', 'rotate', 'set', 'smooth', 'reset', 'params']).toContain(e.op);
    }
    // Shareable: the link of the design and its history.
    const link = ok(hedgehog('link', file('out.json'))).stdout.trim();
    expect(link.length).toBeLessThanOrEqual(8 * 1024);
  });

  it('is replayable: its link restores a design with the same fall', () => {
    const targetRows = positions(target);
    const after = rmsAgainst(positions(readFileSync(file('out.csv'), 'utf8')), targetRows);
    const link = ok(hedgehog('link', file('out.json'))).stdout.trim();
    ok(hedgehog('link', '--decode', link.replace(/^#d=/, ''), '-o', file('restored.json')));
    ok(hedgehog('simulate', file('restored.json'), '-o', file('restored.csv')));
    const restored = rmsAgainst(positions(readFileSync(file('restored.csv'), 'utf8')), targetRows);
    expect(restored).toBeCloseTo(after, 6);
  });

  const header = 't,px,py,pz';
  const good = ['0,0,3,0', '0.1,0,2.95,0', '0.2,0,2.9,0'];
  const cases: [string, string, RegExp][] = [
    ['empty', '', /empty/],
    ['missing columns', 't,px,pz\n0,0,0\n0.1,0,0\n', /missing column py/],
    [
      'partial orientation',
      `${header},qx,qy\n0,0,3,0,0,0\n0.1,0,2.9,0,0,0\n`,
      /qx, qy without qz, qw/,
    ],
    ['NaN', [header, good[0], '0.1,NaN,2.95,0', good[2]].join('\n'), /row 2: column px: "NaN"/],
    ['not a number', [header, good[0], good[1], '0.2,0,abc,0'].join('\n'), /row 3: column py/],
    [
      'unsorted times',
      [header, good[0], good[2], good[1]].join('\n'),
      /row 3: t = 0.1 comes before/,
    ],
    ['repeated times', [header, good[0], good[1], good[1]].join('\n'), /row 3: t = 0.1 repeats/],
    ['short row', [header, good[0], '0.1,0,2.9'].join('\n'), /row 2: 3 values, the header has 4/],
    [
      'over 100 000 rows',
      [header, ...Array.from({ length: 100_001 }, (_, i) => `${i / 60},0,3,0`)].join('\n'),
      /100001 rows, at most 100000/,
    ],
    [
      'starts under the ground',
      [header, '0,0,-0.5,0', '0.1,0,-0.6,0'].join('\n'),
      /row 1: the path starts at y = -0.5, under the ground/,
    ],
  ];
  it.each(cases)(
    'bad CSV (%s): exit 2, message names it, nothing written',
    (_what, csv, message) => {
      writeFileSync(file('bad.csv'), csv);
      const out = file(`bad-${Math.random().toString(36).slice(2)}.json`);
      const run = hedgehog('follow', file('leaf.json'), '--path', file('bad.csv'), '-o', out);
      expect(run.status).toBe(2);
      expect(run.stderr).toMatch(message);
      expect(existsSync(out)).toBe(false);
    },
  );

  it('a missing path file exits 2', () => {
    const run = hedgehog('follow', file('leaf.json'), '--path', file('nowhere.csv'));
    expect(run.status).toBe(2);
    expect(run.stderr).toContain('no such file');
  });
});

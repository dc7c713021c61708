// `hedgehog scene -o shot.usda|shot.usdz` opened with Pixar's USD (usd-core, in a venv that
// scripts/setup-usd.sh makes under build/): the stage's metadata, one instanceable Xform per
// object referencing its design's prototype, invisible before its release, and its translate,
// orient and scale at every frame equal to the JSON output's (1e−6); the .usdz stored and
// 64-byte aligned, every usd-core validator clean; the root layer `hedgehog merge` writes over
// the shards' .usda reads the same. Skips, saying why, only where usd-core cannot be installed.
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { TestContext } from 'vitest';

import { packageRoot } from '../../web/core/load-node.js';
import { sceneUsdaChunks } from '../../web/share/scene-usd.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-usd-');
const root = packageRoot();
const python = join(root, 'build', 'usd-venv', 'bin', 'python');
let unavailable: string | null = null;

/* eslint-disable @typescript-eslint/no-explicit-any -- the report and the result are raw JSON */
type Report = Record<string, any>;

/** What usd-core reads from `stage` against the result JSON `result` (tests/support/usd_report.py). */
function usdReport(stage: string, result: string, packaged = false): Report {
  const args = [join(root, 'tests', 'support', 'usd_report.py'), stage, result];
  const run = spawnSync(python, packaged ? [...args, '--package'] : args, { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`usd_report.py failed: ${run.stderr}`);
  return JSON.parse(run.stdout);
}

function needsUsd(ctx: TestContext): void {
  if (unavailable) ctx.skip(`usd-core is not available: ${unavailable}`);
}

beforeAll(() => {
  const setup = spawnSync('bash', [join(root, 'scripts', 'setup-usd.sh')], {
    encoding: 'utf8',
    timeout: 590_000,
  });
  if (setup.status !== 0) unavailable = setup.stderr.trim() || `setup-usd.sh: ${setup.status}`;
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  expect(hedgehog('preset', 'maple-seed', '-o', file('maple.json')).status).toBe(0);
  const scene = {
    format: 'hedgehog-scene',
    version: 1,
    name: 'yard',
    designs: [{ design: 'leaf.json', weight: 2 }, { design: 'maple.json' }],
    emitter: { shape: 'box', center: [0, 3, 0], size: [2, 0.4, 2] },
    count: 9,
    release: [0, 1.5],
    seed: 11,
    variation: { tilt: 25, yaw: 180, spin: 1, throw: 0.2, size: 0.2 },
    air: { wind: [1, 0, 0.3], gust: { seed: 2, intensity: [0.5, 0.2] } },
    duration: 5,
    fps: 24,
  };
  writeFileSync(file('scene.json'), JSON.stringify(scene));
  for (const out of ['shot.json', 'shot.usda', 'shot.usdz']) {
    const run = hedgehog('scene', file('scene.json'), '-o', file(out), '--threads', '1');
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
  }
}, 600_000);

/** The checks of one stage against the scene's JSON. */
function expectStage(report: Report): void {
  const result = JSON.parse(readFileSync(file('shot.json'), 'utf8'));
  expect(report.timeCodesPerSecond).toBe(24);
  expect(report.framesPerSecond).toBe(24);
  expect(report.startTimeCode).toBe(0);
  expect(report.endTimeCode).toBe(5 * 24);
  expect(report.metersPerUnit).toBe(1);
  expect(report.upAxis).toBe('Y');
  expect(report.defaultPrim).toBe('/Scene');
  expect(report.validationErrors).toEqual([]);
  expect(report.set).toBe(false);
  expect(report.prototypes).toEqual([
    '/Scene/Prototypes/design_1_Leaf',
    '/Scene/Prototypes/design_2_Maple_seed',
  ]);
  for (const mesh of report.prototypeMeshes) {
    expect(mesh.points).toBeGreaterThan(3);
    expect(mesh.faces).toBeGreaterThan(1);
  }
  expect(report.primCount).toBe(9);
  expect(report.objects).toHaveLength(9);
  let later = 0;
  report.objects.forEach((o: Report, i: number) => {
    const entry = result.objects[i];
    expect(o.path).toBe(`/Scene/Objects/obj_000${i + 1}`);
    expect(o.valid).toBe(true);
    expect(o.typeName).toBe('Xform');
    expect(o.instance).toBe(true);
    expect(o.references).toEqual([report.prototypes[entry.design]]);
    expect(o.opOrder).toEqual(['xformOp:translate', 'xformOp:orient', 'xformOp:scale']);
    expect(o.orientType).toBe('quatf');
    expect(o.scaleTimeSampled).toBe(true);
    expect(o.frames).toBe(entry.frames.length);
    expect(o.translateSamples).toBe(entry.frames.length);
    expect(o.positionError).toBeLessThanOrEqual(1e-6);
    expect(o.orientationError).toBeLessThanOrEqual(1e-6);
    expect(o.scaleError).toBeLessThanOrEqual(1e-6);
    expect(o.matrixError).toBeLessThanOrEqual(1e-5);
    expect(o.heldError).toBeLessThanOrEqual(1e-6);
    expect(o.visibleAtRelease).toBe('inherited');
    expect(o.visibleAtEnd).toBe('inherited');
    if (o.release > 0) {
      later++;
      expect(o.visibleAtStart).toBe('invisible');
      expect(o.visibleBefore).toBe('invisible');
    }
  });
  expect(later).toBeGreaterThan(5);
}

describe('the scene as USD, read by usd-core', () => {
  it('.usda: metadata, prototypes, instances, visibility, every frame', (ctx) => {
    needsUsd(ctx);
    expectStage(usdReport(file('shot.usda'), file('shot.json')));
  });

  it('.usdz: one .usda entry, stored and 64-byte aligned, the same stage', (ctx) => {
    needsUsd(ctx);
    const report = usdReport(file('shot.usdz'), file('shot.json'), true);
    expect(report.packageFiles).toHaveLength(1);
    const [entry] = report.packageFiles;
    expect(entry.name).toBe('shot.usda');
    expect(entry.dataOffset % 64).toBe(0);
    expect(entry.compressionMethod).toBe(0);
    expect(entry.encrypted).toBe(false);
    expect(entry.size).toBe(readFileSync(file('shot.usda')).length);
    expectStage(report);
  });

  it('the merge of three .usda shards: a root layer that sublayers them, the same stage', (ctx) => {
    needsUsd(ctx);
    const parts = [1, 2, 3].map((i) => file(`part-${i}.usda`));
    parts.forEach((part, i) => {
      const run = hedgehog('scene', file('scene.json'), '--shard', `${i + 1}/3`, '-o', part);
      expect(run.status).toBe(0);
    });
    const merged = hedgehog('merge', ...parts, '-o', file('all.usda'));
    expect(merged.stderr).toBe('');
    expect(merged.status).toBe(0);
    const report = usdReport(file('all.usda'), file('shot.json'));
    expect(report.subLayers).toEqual(['./part-1.usda', './part-2.usda', './part-3.usda']);
    expect(report.customLayerData.hedgehogShards).toBe(3);
    expect(report.customLayerData.hedgehogCount).toBe(9);
    expectStage(report);
  });

  it("a scene's set is written at /Scene/Set in scene coordinates", (ctx) => {
    needsUsd(ctx);
    // A 2 × 0.1 × 1 m slab in a z-up file, scaled by 2: in the scene 4 m wide, 0.2 m high.
    const v = [];
    for (let k = 0; k < 8; k++)
      v.push(`v ${k & 1 ? 1 : -1} ${k & 2 ? 0.5 : -0.5} ${k & 4 ? 0.1 : 0}`);
    const faces = ['1 3 4 2', '5 6 8 7', '1 2 6 5', '3 7 8 4', '1 5 7 3', '2 4 8 6'];
    writeFileSync(file('slab.obj'), [...v, ...faces.map((f) => `f ${f}`)].join('\n') + '\n');
    const scene = JSON.parse(readFileSync(file('scene.json'), 'utf8'));
    const withSet = {
      ...scene,
      count: 2,
      release: [0, 0.5],
      duration: 1,
      set: { mesh: 'slab.obj', scale: 2, up: 'z' },
    };
    writeFileSync(file('set-scene.json'), JSON.stringify(withSet));
    for (const out of ['set.json', 'set.usda']) {
      const run = hedgehog('scene', file('set-scene.json'), '-o', file(out), '--threads', '1');
      expect(run.stderr).toBe('');
      expect(run.status).toBe(0);
    }
    const report = usdReport(file('set.usda'), file('set.json'));
    expect(report.set).toBe(true);
    expect(report.setMesh).toEqual({
      points: 8,
      faces: 12,
      extent: [
        [-2, 0, -1],
        [2, 0.2, 1],
      ],
    });
    expect(report.validationErrors).toEqual([]);
  });

  it('a set mesh is written at /Scene/Set', (ctx) => {
    needsUsd(ctx);
    // A 4 m square table top at 0.8 m, as a scene result with a set would hand it over.
    const set = {
      vertices: [-2, 0.8, -2, 2, 0.8, -2, 2, 0.8, 2, -2, 0.8, 2],
      triangles: [0, 2, 1, 0, 3, 2],
    };
    const text = [
      ...sceneUsdaChunks({ name: 'table', fps: 24, duration: 1, designs: [], objects: [], set }),
    ].join('');
    writeFileSync(file('table.usda'), text);
    writeFileSync(file('table.json'), JSON.stringify({ fps: 24, objects: [] }));
    const report = usdReport(file('table.usda'), file('table.json'));
    expect(report.set).toBe(true);
    expect(report.setMesh).toEqual({
      points: 4,
      faces: 2,
      extent: [
        [-2, 0.8, -2],
        [2, 0.8, 2],
      ],
    });
    expect(report.validationErrors).toEqual([]);
  });
});

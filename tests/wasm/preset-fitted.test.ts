// The presets' designs precomputed by the build (scripts/build-presets.mjs,
// public/presets-fitted/): each equals a fresh computation from its preset file and mesh to
// 1e-12, is what loadPreset (the editor, the CLI) gives, and is ignored once its inputs change.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore, packageRoot } from '../../web/core/load-node.js';
import { publicAssets } from '../../web/cli/io.js';
import type { AssetSource } from '../../web/engine/preset-library.js';
import { loadPreset, loadPresetSources, PRESET_NAMES } from '../../web/engine/preset-library.js';
import { fittedPresetPath, readFittedPreset } from '../../web/engine/preset-fitted.js';
import { presetDesign } from '../../web/engine/preset.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';
import { cliSandbox } from './cli-runner.js';

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

/** Largest |a − b| over the largest |b| of two coefficient tables. */
function relativeDifference(a: number[][], b: number[][]): number {
  expect(a.length).toBe(b.length);
  let diff = 0;
  let scale = 0;
  b.forEach((row, k) =>
    row.forEach((x, c) => {
      diff = Math.max(diff, Math.abs(a[k][c] - x));
      scale = Math.max(scale, Math.abs(x));
    }),
  );
  return diff / scale;
}

/** The two designs agree: coefficients to 1e-12 relative, every other key exactly. */
function expectSameDesign(actual: Design, fresh: Design): void {
  for (const table of [
    [actual.force.coefficients, fresh.force.coefficients],
    [actual.torque.coefficients, fresh.torque.coefficients],
    [actual.origin.force, fresh.origin.force],
    [actual.origin.torque, fresh.origin.torque],
  ]) {
    expect(relativeDifference(table[0], table[1])).toBeLessThan(1e-12);
  }
  const rest = (d: Design) => ({ ...d, force: null, torque: null, origin: null });
  expect(rest(actual)).toEqual(rest(fresh));
}

describe.each(PRESET_NAMES)('precomputed preset %s', (name) => {
  it('was built, from the current preset file and mesh, and equals a fresh computation to 1e-12', async () => {
    const { spec, mesh, hash } = await loadPresetSources(publicAssets, name);
    const text = readFileSync(join(packageRoot(), 'public', fittedPresetPath(name)), 'utf8');
    const shipped = readFittedPreset(text, hash);
    expect(shipped, 'stale or missing: run node scripts/build-presets.mjs').not.toBeNull();
    expectSameDesign(shipped!, presetDesign(core, spec, mesh));
  });

  it('is what loadPreset gives', async () => {
    const loaded = await loadPreset(core, publicAssets, name);
    expect(loaded.precomputed).toBe(true);
    const { hash } = await loadPresetSources(publicAssets, name);
    const text = readFileSync(join(packageRoot(), 'public', fittedPresetPath(name)), 'utf8');
    expect(loaded.design).toEqual(readFittedPreset(text, hash));
  });
});

it('a precomputed design whose preset file changed is ignored, and the preset computed afresh', async () => {
  // The leaf's preset file with a different start height: the hash no longer matches.
  const assets: AssetSource = {
    async readText(path: string) {
      const text = await publicAssets.readText(path);
      return path === 'presets/leaf.json'
        ? text.replace('"position": [0, 3, 0]', '"position": [0, 4, 0]')
        : text;
    },
  };
  const loaded = await loadPreset(core, assets, 'leaf');
  expect(loaded.precomputed).toBe(false);
  expect(loaded.design.initial.position[1]).toBe(4);
  // Without any precomputed files (a fresh clone before the build) presets still load.
  const bare: AssetSource = {
    async readText(path: string) {
      if (path.startsWith('presets-fitted/')) throw new Error(`cannot read ${path}`);
      return publicAssets.readText(path);
    },
  };
  const computed = await loadPreset(core, bare, 'card');
  expect(computed.precomputed).toBe(false);
  expectSameDesign(computed.design, (await loadPreset(core, publicAssets, 'card')).design);
});

it('hedgehog preset NAME writes the same design', async () => {
  const { file, hedgehog } = cliSandbox('hh-preset-fitted-');
  const run = hedgehog('preset', 'paper', '-o', file('paper.json'));
  expect(run.status, run.stderr).toBe(0);
  const written = parseDesign(JSON.parse(readFileSync(file('paper.json'), 'utf8')));
  const { spec, mesh } = await loadPresetSources(publicAssets, 'paper');
  expectSameDesign(written, presetDesign(core, spec, mesh));
});

// `hedgehog link` and `hedgehog simulate -o out.glb` as a user runs them: a design file's link
// opens back to the same design, a bad link is bad input (exit 2, a message, nothing written).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';

import { cliSandbox } from './cli-runner.js';
import { flat, relativeError } from '../../web/engine/fields.js';

const { file, hedgehog } = cliSandbox('hedgehog-cli-share-');

interface DesignFile {
  force: { coefficients: number[][] };
  torque: { coefficients: number[][] };
  history: unknown[];
  [key: string]: unknown;
}
let edited: DesignFile;
beforeAll(() => {
  expect(hedgehog('preset', 'leaf', '-o', file('leaf.json')).status).toBe(0);
  writeFileSync(
    file('edit.json'),
    JSON.stringify({
      field: 'force',
      op: 'scale',
      indices: [3, 40, 41],
      weights: [1, 0.5, 0.25],
      factor: 1.5,
    }),
  );
  expect(
    hedgehog('edit', file('leaf.json'), '--op', file('edit.json'), '-o', file('edited.json'))
      .status,
  ).toBe(0);
  edited = JSON.parse(readFileSync(file('edited.json'), 'utf8'));
});

describe('hedgehog link', () => {
  it('prints a link that --decode turns back into the design', () => {
    const run = hedgehog('link', file('edited.json'), '--base', 'https://example.org/hedgehog/');
    expect(run.status).toBe(0);
    const url = run.stdout.trim();
    expect(url).toMatch(/^https:\/\/example\.org\/hedgehog\/#d=h1\.[A-Za-z0-9_-]+$/);
    expect(url.length).toBeLessThan(2000);
    const back = hedgehog('link', '--decode', url, '-o', file('back.json'));
    expect(back.status, back.stderr).toBe(0);
    const design = JSON.parse(readFileSync(file('back.json'), 'utf8')) as DesignFile;
    expect(design.history).toEqual(edited.history);
    for (const f of ['force', 'torque'] as const) {
      const err = relativeError(flat(design[f].coefficients), flat(edited[f].coefficients));
      expect(err).toBeLessThan(1e-9);
    }
    expect({ ...design, force: 0, torque: 0 }).toEqual({ ...edited, force: 0, torque: 0 });
  });

  it('without --base prints the fragment', () => {
    const run = hedgehog('link', file('leaf.json'));
    expect(run.status).toBe(0);
    expect(run.stdout).toMatch(/^#d=h1\./);
  });

  it('a bad link is bad input: exit 2, a message, nothing written', () => {
    const good = hedgehog('link', file('edited.json')).stdout.trim();
    for (const bad of [good.slice(0, 40), good.replace('h1.', 'h9.'), 'h1.!!!', 'hello']) {
      const out = file('never.json');
      const run = hedgehog('link', '--decode', bad, '-o', out);
      expect(run.status).toBe(2);
      expect(run.stderr).toMatch(/^hedgehog link: This link cannot be opened: /);
      expect(existsSync(out)).toBe(false);
    }
    expect(hedgehog('link').status).toBe(2);
    expect(hedgehog('link', file('missing.json')).status).toBe(2);
  });
});

describe('hedgehog simulate -o out.glb', () => {
  it('writes a valid binary glTF of the fall', async () => {
    const run = hedgehog('simulate', file('edited.json'), '-o', file('fall.glb'));
    expect(run.status, run.stderr).toBe(0);
    const bytes = new Uint8Array(readFileSync(file('fall.glb')));
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
  });
});

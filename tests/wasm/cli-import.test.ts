// hedgehog import: a mesh file becomes a design from the command line, with the editor's
// checks; a bad mesh is bad input (exit 2, a message, nothing written).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { hugeBinaryStl, plate, toBinaryStl, toObj } from '../support/mesh-files.js';
import { cliSandbox } from './cli-runner.js';

const { file, hedgehog } = cliSandbox('hedgehog-cli-import-');

describe('hedgehog import', () => {
  it('turns a plate drawn in millimetres into a design that falls', () => {
    writeFileSync(file('plate.obj'), toObj(plate(60)));
    const run = hedgehog('import', file('plate.obj'), '--scale', '0.001', '-o', file('plate.json'));
    expect(run.status, run.stderr).toBe(0);
    const design = JSON.parse(readFileSync(file('plate.json'), 'utf8'));
    expect(design.body.mesh).toBe('plate.obj');
    // A 6 x 6 cm thin shell of 0.15 kg/m²: 0.54 g.
    expect(design.body.mass).toBeCloseTo(0.15 * 0.06 * 0.06, 9);
    const fall = hedgehog('simulate', file('plate.json'));
    expect(fall.status, fall.stderr).toBe(0);
    expect(JSON.parse(fall.stdout).end).toBe('ground');
  });

  it('refuses garbage, a 1 M-triangle STL and a missing file, writing nothing', () => {
    writeFileSync(
      file('garbage.stl'),
      new Uint8Array(1000).map((_, i) => (i * 37) % 251),
    );
    writeFileSync(file('huge.stl'), hugeBinaryStl(1_000_000));
    writeFileSync(file('plate.stl'), toBinaryStl(plate()));
    for (const input of ['garbage.stl', 'huge.stl', 'missing.obj']) {
      const out = file(`${input}.json`);
      const run = hedgehog('import', file(input), '-o', out);
      expect(run.status, input).toBe(2);
      expect(run.stderr).toMatch(/hedgehog import: .+/);
      expect(existsSync(out)).toBe(false);
    }
    expect(hedgehog('import', file('plate.stl'), '--material', 'glass').status).toBe(2);
  });
});

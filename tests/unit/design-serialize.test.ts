// Writing design files: what is written reads back unchanged (unknown keys, −0 and 961-row
// fields included), one coefficient row per line, the same text whatever the key order.
import { describe, expect, it } from 'vitest';

import { defaultDesign, shCount } from '../../web/design/defaults.js';
import { designToJson } from '../../web/design/serialize.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';

/** A design with distinct, awkward numbers, two edits and unknown keys. */
function sampleDesign(degree: number): Design {
  const rows = (scale: number) =>
    Array.from({ length: shCount(degree) }, (_, k) => [
      scale * Math.sin(k + 1),
      -scale / (k + 1),
      1 / 3,
    ]);
  const design = defaultDesign(degree, 500);
  design.name = 'leaf "autumn" \u2014 <script>';
  design.force.coefficients = rows(1e-3);
  design.torque.coefficients = rows(1e-5);
  design.origin = { force: rows(2e-3), torque: rows(2e-5) };
  design.history = [
    { field: 'force', op: 'scale', indices: [12, 13, 40], weights: [1, 0.8, 0.5], factor: 1.6 },
    {
      field: 'torque',
      op: 'rotate',
      indices: [0],
      lambda: 0.01,
      axis: [0, 0.6, 0.8],
      angle: 0.7,
      note: 'x',
    },
  ];
  design.tags = ['autumn', { nested: [1, [2, null]] }];
  design.body.color = '#a33';
  return design;
}

/** The object with its own keys in the reverse order (a shallow copy). */
const reversed = <T extends object>(object: T): T =>
  Object.fromEntries(Object.entries(object).reverse()) as T;

const roundTrip = (design: Design): Design => parseDesign(JSON.parse(designToJson(design)));

describe('designToJson', () => {
  it('reads back unchanged at degree 2 and at degree 30', () => {
    for (const degree of [2, 30]) {
      const design = sampleDesign(degree);
      expect(roundTrip(design)).toEqual(design);
    }
  });

  it('reads back the default design unchanged', () => {
    expect(roundTrip(defaultDesign())).toEqual(defaultDesign());
  });

  it('writes the same value JSON.stringify would', () => {
    const design = sampleDesign(2);
    expect(JSON.parse(designToJson(design))).toEqual(JSON.parse(JSON.stringify(design)));
  });

  it('keeps unknown keys', () => {
    const back = roundTrip(sampleDesign(2));
    expect(back.tags).toEqual(['autumn', { nested: [1, [2, null]] }]);
    expect(back.body.color).toBe('#a33');
    expect(back.history[1].note).toBe('x');
  });

  it('keeps −0 and full precision', () => {
    const design = sampleDesign(2);
    design.force.coefficients[0] = [-0, 0.1 + 0.2, 5e-324];
    design.origin.force = design.force.coefficients.map((row) => [...row]);
    const back = roundTrip(design);
    expect(Object.is(back.force.coefficients[0][0], -0)).toBe(true);
    expect(back.force.coefficients[0][1]).toBe(0.30000000000000004);
    expect(back.force.coefficients[0][2]).toBe(5e-324);
  });

  it('puts each coefficient row on one line', () => {
    const text = designToJson(sampleDesign(30));
    const rowLines = text.split('\n').filter((line) => /^\s+\[[^[\]]+\],?$/.test(line));
    expect(rowLines.length).toBeGreaterThanOrEqual(4 * 961);
    // The rest: some 90 lines (the sim section, with the contact keys, no longer fits on one).
    expect(text.split('\n').length).toBeLessThan(4 * 961 + 90);
    expect(text).toContain(
      `\n      [${String(1e-3 * Math.sin(1))}, -0.001, 0.3333333333333333],\n`,
    );
    expect(text.endsWith('}\n')).toBe(true);
  });

  it('starts with what the file is, then the known keys, unknown keys last as they came', () => {
    const design = { author: 'me', ...reversed(sampleDesign(2)) };
    const keys = Object.keys(JSON.parse(designToJson(design)) as object);
    expect(keys.slice(0, 3)).toEqual(['format', 'version', 'name']);
    expect(keys.slice(-2)).toEqual(['author', 'tags']);
    expect(new Set(keys.slice(0, -2))).toEqual(new Set(Object.keys(defaultDesign())));
  });

  it('writes the same text whatever the order the keys were set in', () => {
    const design = sampleDesign(2);
    const text = designToJson(design);
    const reordered = reversed(design);
    for (const section of ['body', 'air', 'initial', 'sim', 'origin'] as const) {
      (reordered as Record<string, unknown>)[section] = reversed(design[section]);
    }
    reordered.body.addedMass = reversed(design.body.addedMass);
    reordered.air.gust = reversed(design.air.gust);
    reordered.history = design.history.map(reversed);
    expect(designToJson(reordered)).toBe(text);
    expect(text).toContain('{ "field": "force", "op": "scale", "indices": [12, 13, 40], ');
  });

  it('writes strings safely escaped', () => {
    const design = sampleDesign(2);
    expect(roundTrip(design).name).toBe('leaf "autumn" \u2014 <script>');
    expect(designToJson(design)).toContain('"name": "leaf \\"autumn\\" \u2014 <script>"');
  });
});

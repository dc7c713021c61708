// Round trips: a preset edited 20 times replays from its origin to the same coefficients,
// and a design written and read back is unchanged.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { designToJson } from '../../web/design/serialize.js';
import type { Design, FieldEdit } from '../../web/design/types.js';
import { parseDesignText } from '../../web/design/validate.js';
import { publicAssets } from '../../web/cli/io.js';
import { applyEdit, replayHistory } from '../../web/engine/design-document.js';
import { flat, relativeError } from '../../web/engine/fields.js';
import { buildPreset } from '../../web/engine/preset-library.js';

let core: HedgehogCore;
let leaf: Design;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
});

/** 20 edits of every kind on both fields, some with their own λ. */
function twentyEdits(): FieldEdit[] {
  const ops: FieldEdit[] = [
    { field: 'force', op: 'scale', indices: [], factor: 1.6 },
    { field: 'torque', op: 'rotate', indices: [], axis: [0, 0, 1], angle: 0.7 },
    { field: 'force', op: 'set', indices: [], vector: [0.001, 0.002, -0.0005] },
    { field: 'force', op: 'smooth', indices: [], strength: 0.8 },
    { field: 'torque', op: 'reset', indices: [] },
  ];
  return Array.from({ length: 20 }, (_, n) => {
    const base = ops[n % ops.length];
    const first = (37 * n) % 460;
    const indices = Array.from({ length: 12 + (n % 5) * 7 }, (_, i) => first + i);
    const entry: FieldEdit = {
      ...structuredClone(base),
      field: n % 2 ? 'torque' : base.field,
      indices,
      weights: indices.map((_, i) => 1 - i / (indices.length + 1)),
    };
    if (n % 4 === 3) entry.lambda = [0.01, 10, 0][n % 3];
    return entry;
  });
}

describe('history', () => {
  it('preset, 20 edits, then replaying history from origin gives the coefficients to 1e-9', () => {
    let design = leaf;
    for (const entry of twentyEdits()) design = applyEdit(core, design, entry);
    expect(design.history).toHaveLength(20);
    expect(
      relativeError(flat(design.force.coefficients), flat(leaf.force.coefficients)),
    ).toBeGreaterThan(1e-3);
    const replayed = replayHistory(core, design);
    expect(
      relativeError(replayed.force.coefficients, flat(design.force.coefficients)),
    ).toBeLessThan(1e-9);
    expect(
      relativeError(replayed.torque.coefficients, flat(design.torque.coefficients)),
    ).toBeLessThan(1e-9);
  });

  it('a design written and read back is unchanged, unknown keys included', () => {
    let design: Design = {
      ...leaf,
      tags: ['autumn'],
      body: { ...leaf.body, colour: '#a33' },
    } as Design;
    design = applyEdit(core, design, twentyEdits()[0]);
    const back = parseDesignText(designToJson(design));
    expect(back).toEqual(design);
    expect(designToJson(back)).toBe(designToJson(design));
  });

  it('an edit changes only its own field', () => {
    const edited = applyEdit(core, leaf, twentyEdits()[0]);
    expect(edited.torque.coefficients).toEqual(leaf.torque.coefficients);
    expect(edited.force.coefficients).not.toEqual(leaf.force.coefficients);
  });
});

// The one owner of a design and its history (engine/design-document.ts) with the core: params
// entries replayed in order (a λ change fits the edits after it), undo and redo of a typed
// parameter give back the value and the fall, files and links reopen to the same states, and a
// preset design without the new physics keys takes its preset's.
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Design, FieldEdit, ParamsEntry } from '../../web/design/types.js';
import { DesignDocument } from '../../web/engine/design-document.js';
import { flat, relativeError } from '../../web/engine/fields.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { decodeLink, encodeLink } from '../../web/share/link.js';
import { DesignSession } from '../../web/worker/design-session.js';

let core: HedgehogCore;
let leaf: Design;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
});

const scale = (indices: number[], factor: number): FieldEdit => ({
  field: 'force',
  op: 'scale',
  indices,
  factor,
});

const height = (y: number): Record<string, unknown> => ({ 'initial.position': [0, y, 0] });

describe('params entries in the history', () => {
  it('a λ change fits the edits after it, not those before (replayed in order)', () => {
    const document = DesignDocument.fromDesign(core, leaf);
    document.commit([{ field: 'force', op: 'scale', indices: [10, 11, 12], factor: 2 }]);
    document.commit([{ op: 'params', set: { lambda: 0.01 } }]);
    document.commit([scale([100, 101, 102], 0.5)]);
    const entries = document.history();
    expect((entries[0] as FieldEdit).lambda).toBe(1);
    expect(entries[1]).toEqual({ op: 'params', set: { lambda: 0.01 }, from: { lambda: 1 } });
    expect((entries[2] as FieldEdit).lambda).toBe(0.01);

    // A file whose field edits carry no λ of their own: the λ in effect at each is used.
    const file = document.designAt();
    for (const entry of file.history) delete (entry as FieldEdit).lambda;
    const reopened = DesignDocument.fromDesign(core, file);
    const again = reopened.fieldsAt();
    expect(relativeError(again.force.coefficients, flat(file.force.coefficients))).toBeLessThan(
      1e-9,
    );

    // The same two edits both at λ = 1 give other coefficients: the params entry counts.
    const allAtOne = DesignDocument.fromDesign(core, leaf);
    allAtOne.commit([{ field: 'force', op: 'scale', indices: [10, 11, 12], factor: 2 }]);
    allAtOne.commit([scale([100, 101, 102], 0.5)]);
    expect(
      relativeError(allAtOne.fieldsAt().force.coefficients, again.force.coefficients),
    ).toBeGreaterThan(1e-6);
  });

  it('undo and redo of a parameter give back its value and its fall; the file carries both', () => {
    const document = DesignDocument.fromDesign(core, leaf);
    const before = document.fallAt();
    const [entry] = document.commit([{ op: 'params', set: height(5) }]) as ParamsEntry[];
    expect(entry.from).toEqual({ 'initial.position': leaf.initial.position });
    const after = document.fallAt();
    expect(after.frames).not.toEqual(before.frames);
    expect(after.frames[2]).toBeCloseTo(5, 12);
    document.undo();
    expect(document.paramsAt()['initial.position']).toEqual(leaf.initial.position);
    expect(document.fallAt().frames).toEqual(before.frames);
    expect(document.designAt().history).toEqual([]);
    expect(document.designAt(document.cursor, true).initial.position).toEqual([0, 5, 0]);
    document.redo();
    expect(document.fallAt().frames).toEqual(after.frames);
    expect(document.designAt().initial.position).toEqual([0, 5, 0]);
  });

  it('an entry that changes nothing is no step; a refused one changes nothing', () => {
    const document = DesignDocument.fromDesign(core, leaf);
    expect(document.commit([{ op: 'params', set: { lambda: leaf.lambda } }])).toEqual([]);
    expect(() => document.commit([{ op: 'params', set: { 'body.mass': -1 } }])).toThrow(
      'edit.set["body.mass"]: -1 is out of range',
    );
    expect(() => document.commit([{ op: 'params', set: { 'torque.coefficients': [] } }])).toThrow(
      'coefficient key',
    );
    expect(document.history()).toEqual([]);
  });

  it('a link and a file reopen to the same parameters, fields, cursor and fall', async () => {
    const document = await DesignDocument.fromPreset(core, publicAssets, 'leaf');
    document.commit([scale([3, 4, 5], 1.5)]);
    document.commit([{ op: 'params', set: { ...height(4), 'air.wind': [0.5, 0, 0] } }]);
    document.commit([
      { op: 'params', set: { 'air.gust.intensity': [0.3, 0.1], 'air.gust.seed': 9 } },
    ]);
    document.undo();
    const whole = document.designAt(document.cursor, true);
    const decoded = decodeLink(encodeLink(whole, { cursor: document.cursor }));
    if (!decoded.ok) throw new Error(decoded.message);
    const fromLink = (await DesignDocument.fromLink(core, publicAssets, decoded.content)).document;
    const fromFile = (
      await DesignDocument.read(
        core,
        publicAssets,
        JSON.parse(JSON.stringify(whole)),
        document.cursor,
      )
    ).document;
    for (const other of [fromLink, fromFile]) {
      expect(other.cursor).toBe(2);
      expect(other.history()).toEqual(document.history());
      expect(other.paramsAt()).toEqual(document.paramsAt());
      expect(other.fallAt().frames).toEqual(document.fallAt().frames);
      other.redo();
      expect(other.paramsAt()['air.gust.seed']).toBe(9);
    }
  });

  it('a preset design without the new physics keys takes its preset’s', async () => {
    const file = JSON.parse(JSON.stringify(leaf)) as Record<string, Record<string, unknown>>;
    delete file.body.addedMass;
    delete file.air.rotationalLift;
    const { document } = await DesignDocument.read(core, publicAssets, file);
    const design = document.designAt();
    expect(design.body.addedMass).toEqual(leaf.body.addedMass);
    expect(design.air.rotationalLift).toEqual(leaf.air.rotationalLift);
    // Without a preset mesh, absent means zero.
    file.body.mesh = null;
    const plain = (await DesignDocument.read(core, publicAssets, file)).document.designAt();
    expect(plain.air.rotationalLift).toEqual([0, 0, 0]);
  });
});

describe('the worker’s session', () => {
  it('a typed parameter is one step: previews not kept, the commit undoable', async () => {
    const session = new DesignSession(core, publicAssets);
    const start = (await session.loadPreset('leaf')).snapshot;
    for (const y of [3, 3.5, 4]) {
      const preview = session.setParams(height(y), true);
      expect(preview.preview).toBe(true);
      expect(preview).not.toHaveProperty('history');
      expect(preview.arrows).toEqual({});
      expect(preview.trajectory.frames[2]).toBeCloseTo(y, 12);
    }
    const committed = session.setParams(height(4));
    expect(committed.history.entries).toHaveLength(1);
    expect(committed.params.initial.position).toEqual([0, 4, 0]);
    const undone = session.undo();
    expect(undone.params.initial.position).toEqual(start.params.initial.position);
    expect(undone.trajectory.frames).toEqual(start.trajectory.frames);
    expect(() => session.setParams({ 'sim.duration': 1e9 })).toThrow(
      'edit.set["sim.duration"]: 1000000000 is out of range, must be in (0, 3600] s',
    );
    expect(session.getDesign(true).design.history).toHaveLength(1);
  });
});

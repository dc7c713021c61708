// The worker's design session under Node: a stroke's previews are not committed, a commit is
// one history entry, undo/redo/jump give back exactly the arrows and fall of each state.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { beforeAll, describe, expect, it, vi } from 'vitest';

import { loadCore, packageRoot } from '../../web/core/load-node.js';
import type { AssetSource } from '../../web/engine/preset-library.js';
import { relativeError } from '../../web/engine/fields.js';
import { DesignSession } from '../../web/worker/design-session.js';
import type { PreviewSnapshot, Snapshot } from '../../web/design/view-model.js';
import { scaleStroke as scale } from '../support/brush-strokes.js';

/** public/ as shipped, with a stand-in leaf spec where the preset file is not there yet. */
const assets: AssetSource = {
  async readText(path) {
    try {
      return await readFile(join(packageRoot(), 'public', path), 'utf8');
    } catch (error) {
      if (path !== 'presets/leaf.json') throw error;
      return JSON.stringify({
        name: 'leaf',
        title: 'Leaf',
        mesh: 'meshes/leaf.obj',
        material: { kind: 'thin', arealDensity: 0.15 },
        rotationalDragScale: 5,
      });
    }
  },
};

let session: DesignSession;
let start: Snapshot;

beforeAll(async () => {
  session = new DesignSession(await loadCore(), assets);
  start = (await session.loadPreset('leaf')).snapshot;
});

describe('design session', () => {
  it('a preview changes the arrows and the fall but is not committed', () => {
    const preview = session.applyEdit(scale([10, 11, 12], 2), true);
    expect(preview.preview).toBe(true);
    expect(preview).not.toHaveProperty('history');
    expect(preview.arrows.torque).toBeUndefined();
    expect(preview.arrows.force).not.toEqual(start.arrows.force);
    expect(preview.trajectory.frames).not.toEqual(start.trajectory.frames);
    expect(session.cancelPreview().arrows.force).toEqual(start.arrows.force);
  });

  it('a stroke of many previews commits as one entry equal to the last preview', () => {
    let last: PreviewSnapshot | null = null;
    for (const f of [1.1, 1.4, 1.8, 2.5]) last = session.applyEdit(scale([40, 41, 42], f), true);
    const committed = session.applyEdit(scale([40, 41, 42], 2.5), false);
    expect(committed.history.entries).toHaveLength(1);
    expect(committed.history.cursor).toBe(1);
    expect(committed.arrows.force).toEqual(last?.arrows.force);
    expect(committed.trajectory.frames).toEqual(last?.trajectory.frames);
  });

  it('undo restores the arrows and the fall exactly, redo brings the edit back', () => {
    const edited = session.jumpTo(1);
    const undone = session.undo();
    expect(undone.arrows.force).toEqual(start.arrows.force);
    expect(undone.trajectory.frames).toEqual(start.trajectory.frames);
    const redone = session.redo();
    expect(redone.arrows.force).toEqual(edited.arrows.force);
    expect(redone.trajectory.frames).toEqual(edited.trajectory.frames);
  });

  it('refuses a bad edit with a message and keeps the design', () => {
    const before = session.getDesign().design;
    expect(() => session.applyEdit({ ...scale([1], 2), factor: Number.NaN }, false)).toThrow(
      /factor/,
    );
    expect(() => session.applyEdit(scale([], 2), false)).toThrow();
    expect(session.getDesign().design).toEqual(before);
  });

  it('an edit after an undo drops the undone entries', () => {
    session.jumpTo(0);
    const next = session.applyEdit(scale([7], 0.5), false);
    expect(next.history.entries).toHaveLength(1);
    expect(next.history.entries[0].factor).toBe(0.5);
    expect(session.getDesign().design.history).toHaveLength(1);
  });

  it('a design reopened with its undone entries gives back the same states and cursor', async () => {
    session.applyEdit(scale([20, 21], 1.5), false);
    session.applyEdit({ field: 'torque', op: 'smooth', indices: [3, 4, 5], strength: 0.5 }, false);
    const edited = session.undo();
    const { design, cursor } = session.getDesign(true);
    expect(design.history).toHaveLength(3);
    const other = new DesignSession(await loadCore(), assets);
    const reopened = await other.openDesign(design, cursor);
    expect(reopened.snapshot.history).toEqual(edited.history);
    expect(reopened.snapshot.arrows.force).toEqual(edited.arrows.force);
    expect(reopened.snapshot.arrows.torque).toEqual(edited.arrows.torque);
    // Reading the design back re-normalises the initial quaternion (an ulp), hence not exact.
    const fall = reopened.snapshot.trajectory.frames;
    expect(fall.length).toBe(edited.trajectory.frames.length);
    expect(relativeError(fall, edited.trajectory.frames)).toBeLessThan(1e-9);
    expect(other.redo().arrows.torque).toEqual(session.redo().arrows.torque);
  });
});

describe('a stroke committed after its last preview', () => {
  it('promotes the preview: no fit or simulation again, the same design as a fresh commit', async () => {
    const core = await loadCore();
    const promoting = new DesignSession(core, assets);
    await promoting.loadPreset('leaf');
    const stroke = [scale([30, 31, 32], 1.3), scale([30, 31, 32], 1.7)];
    for (const entry of stroke) promoting.applyEdit(entry, true, scale([33, 34], 0.9));
    const fitter = vi.spyOn(core, 'fitter');
    const simulate = vi.spyOn(core, 'simulate');
    const committed = promoting.applyEdit(stroke[1], false, scale([33, 34], 0.9));
    expect(fitter).not.toHaveBeenCalled();
    expect(simulate).not.toHaveBeenCalled();
    fitter.mockRestore();
    simulate.mockRestore();

    const fresh = new DesignSession(await loadCore(), assets);
    await fresh.loadPreset('leaf');
    const direct = fresh.applyEdit(stroke[1], false, scale([33, 34], 0.9));
    expect(promoting.getDesign(true)).toEqual(fresh.getDesign(true));
    expect(committed.arrows).toEqual(direct.arrows);
    expect(committed.trajectory).toEqual(direct.trajectory);
    expect(committed.history).toEqual(direct.history);
  });

  it('fits again where the entries differ from the last preview or the cursor moved', async () => {
    const core = await loadCore();
    const other = new DesignSession(core, assets);
    await other.loadPreset('leaf');
    other.applyEdit(scale([5], 1.2), false);
    other.applyEdit(scale([6], 1.4), true);
    const simulate = vi.spyOn(core, 'simulate');
    other.applyEdit(scale([6], 1.5), false);
    expect(simulate).toHaveBeenCalledTimes(1);
    other.applyEdit(scale([8], 1.4), true);
    other.undo();
    simulate.mockClear();
    const after = other.applyEdit(scale([8], 1.4), false);
    expect(simulate).toHaveBeenCalledTimes(1);
    expect(after.history.cursor).toBe(2);
    simulate.mockRestore();
  });
});

describe('the body mesh’s mirror plane', () => {
  it('is found in the worker and sent with the mesh, once per mesh', async () => {
    const other = new DesignSession(await loadCore(), assets);
    const loaded = await other.loadPreset('leaf');
    expect(loaded.mesh).not.toBeNull();
    expect(loaded.symmetry).not.toBeNull();
    expect(loaded.symmetry?.error).toBeLessThan(0.05);
    const { design, cursor } = other.getDesign(true);
    expect((await other.openDesign(design, cursor)).symmetry).toEqual(loaded.symmetry);
  });
});

// The core worker's side of a solve (web/explore): the design at the cursor with its contact
// vertices and basis (solveInput), and the answer committed as one undo step through the
// design document (commitEntries); refused, nothing changed, once the design has moved.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore, packageRoot } from '../../web/core/load-node.js';
import type { AssetSource } from '../../web/engine/preset-library.js';
import { DesignSession } from '../../web/worker/design-session.js';

const assets: AssetSource = {
  readText: (path) => readFile(join(packageRoot(), 'public', path), 'utf8'),
};

let session: DesignSession;
beforeAll(async () => {
  session = new DesignSession(await loadCore(), assets);
  await session.loadPreset('leaf');
});

describe('solveInput and commitEntries', () => {
  it('a solve’s entries are one undo step; a moved design refuses them unchanged', () => {
    const input = session.solveInput();
    expect(input.basis).toEqual({ cursor: 0, entries: 0 });
    expect(input.contactVertices?.length).toBeGreaterThan(0);
    const before = session.cancelPreview();
    const entries = [
      {
        field: 'force' as const,
        op: 'scale' as const,
        indices: [3, 4],
        weights: [1, 0.5],
        factor: 1.2,
      },
      { op: 'params' as const, set: { 'initial.velocity': [0.2, 0, 0] } },
    ];
    const after = session.commitEntries(entries, input.basis);
    expect(after.history.entries).toHaveLength(2);
    expect(after.history.cursor).toBe(2);
    expect(after.params.initial.velocity).toEqual([0.2, 0, 0]);
    // The same answer again: the design moved since its basis, so it is refused.
    expect(() => session.commitEntries(entries, input.basis)).toThrow(/changed/);
    expect(session.cancelPreview().history.entries).toHaveLength(2);
    // One undo step takes both back.
    const undone = session.undo();
    expect(undone.history.cursor).toBe(0);
    expect(undone.trajectory.frames).toEqual(before.trajectory.frames);
  });
});

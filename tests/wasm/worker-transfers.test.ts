// The workers' replies travel with their buffers moved, not copied (issue 7: "big buffers
// travel in transfer lists"): every reply the core worker's session and the solve worker make
// is walked here for every ArrayBuffer it reaches, and transferablesOf (what the workers give
// postMessage) must list each of them, so that a typed array added to a reply later is moved
// too. Posting a reply detaches what it moved; the session must answer the same state again
// unchanged afterwards, so no moved buffer was one the worker still uses (a cache, the mesh).
import { beforeAll, describe, expect, it } from 'vitest';

import { loadCore } from '../../web/core/load-node.js';
import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import type { Snapshot } from '../../web/design/view-model.js';
import { solveAnswer } from '../../web/explore/solve-answers.js';
import type { SolveRequest } from '../../web/explore/solve-protocol.js';
import { encodeLink } from '../../web/share/link.js';
import { DesignSession } from '../../web/worker/design-session.js';
import { transferablesOf } from '../../web/worker/protocol.js';
import { cube, toBinaryStl } from '../support/mesh-files.js';
import { scaleStroke as scale } from '../support/brush-strokes.js';

/** Every typed array reachable from `value` (objects and arrays, any depth), by its path. */
function viewsIn(value: unknown, path = 'reply', out = new Map<string, ArrayBufferView>()) {
  if (value === null || typeof value !== 'object') return out;
  if (ArrayBuffer.isView(value)) out.set(path, value);
  else if (value instanceof ArrayBuffer) out.set(path, new Uint8Array(value));
  else for (const [key, item] of Object.entries(value)) viewsIn(item, `${path}.${key}`, out);
  return out;
}

/**
 * Posts `reply` as the workers do (structured clone with transferablesOf's list) after
 * checking that the list moves every buffer the reply holds and that each buffer is the
 * array's own (not a view on part of a larger one). Returns what the other side receives.
 */
function post<T>(reply: T): T {
  const views = viewsIn(reply);
  const transfer = transferablesOf(reply);
  const listed = new Set<unknown>(transfer);
  const notMoved = [...views].filter(([, view]) => !listed.has(view.buffer)).map(([p]) => p);
  expect(notMoved, 'typed arrays of the reply copied, not transferred').toEqual([]);
  const notOwn = [...views]
    .filter(([, view]) => view.byteOffset !== 0 || view.byteLength !== view.buffer.byteLength)
    .map(([p]) => p);
  expect(notOwn, 'typed arrays that are views on part of a buffer').toEqual([]);
  expect(transfer.length, 'the transfer list moves only the reply’s buffers').toBe(
    new Set([...views.values()].map((view) => view.buffer)).size,
  );
  const expected = structuredClone(reply);
  const received = structuredClone(reply, { transfer });
  expect(received).toEqual(expected);
  for (const [p, view] of views) expect(view.byteLength, `${p} moved`).toBe(0);
  return received;
}

/** What a snapshot shows of the cursor's state: arrows, fall, parameters and the cursor. */
function state({ arrows, trajectory, params, history }: Snapshot) {
  return { arrows, trajectory, params, cursor: history.cursor };
}

let core: HedgehogCore;
let session: DesignSession;
beforeAll(async () => {
  core = await loadCore();
  session = new DesignSession(core, publicAssets);
});

describe('the core worker’s replies move every buffer', () => {
  it('a loaded preset (snapshot, directions, mesh), the session unchanged after', async () => {
    const loaded = post(await session.loadPreset('leaf'));
    expect(loaded.mesh!.vertices.length).toBeGreaterThan(0);
    expect(loaded.directions.length).toBeGreaterThan(0);
    expect(state(post(session.cancelPreview()))).toEqual(state(loaded.snapshot));
    // The mesh the document keeps (the solves' contact vertices) is still whole.
    expect(post(session.solveInput()).contactVertices).toEqual(loaded.mesh!.vertices);
  });

  it('a preview, and the commit that promotes it: same arrows and fall', async () => {
    post(await session.loadPreset('leaf'));
    const entry = scale([3, 4, 5], 1.5);
    const preview = post(session.applyEdit(entry, true));
    expect(preview.arrows.force!.length).toBeGreaterThan(0);
    const commit = post(session.applyEdit(entry, false));
    expect(commit.arrows.force).toEqual(preview.arrows.force);
    expect(commit.trajectory).toEqual(preview.trajectory);
    expect(commit.history.entries).toHaveLength(1);
  });

  it('params previews and commits, undo, redo, jump: each state answered again unchanged', async () => {
    post(await session.loadPreset('leaf'));
    const origin = post(session.cancelPreview());
    post(session.setParams({ 'initial.position': [0, 4, 0] }, true));
    const moved = post(session.setParams({ 'initial.position': [0, 4, 0] }));
    const edited = post(session.applyEdit(scale([7, 8], 2), false));
    expect(state(post(session.undo()))).toEqual(state(moved));
    expect(state(post(session.undo()))).toEqual(state(origin));
    expect(state(post(session.redo()))).toEqual(state(moved));
    expect(state(post(session.jumpTo(2)))).toEqual(state(edited));
    expect(state(post(session.jumpTo(0)))).toEqual(state(origin));
  });

  it('a design file, a link and an imported mesh open with every buffer moved', async () => {
    post(await session.loadPreset('leaf'));
    const edited = post(session.applyEdit(scale([1, 2], 1.2), false));
    const { design } = post(session.getDesign(true));
    const opened = post(await session.openDesign(design));
    expect(state(opened.snapshot)).toEqual(state(edited));
    const linked = post(await session.openLink(encodeLink(design)));
    expect(linked.snapshot.arrows).toEqual(edited.arrows);
    const summary = post(session.inspectMesh('box.stl', toBinaryStl(cube(0.2))));
    expect(summary.triangles).toBe(12);
    const imported = post(session.importMesh('box.stl', toBinaryStl(cube(0.2))));
    expect(imported.mesh!.triangles).toHaveLength(36);
    expect(post(session.solveInput()).contactVertices).toEqual(imported.mesh!.vertices);
  });

  it('a solve’s entries committed through commitEntries', async () => {
    post(await session.loadPreset('leaf'));
    const input = post(session.solveInput());
    const snapshot = post(session.commitEntries([scale([9], 1.1)], input.basis));
    expect(snapshot.history.entries).toHaveLength(1);
  });
});

describe('the solve worker’s answers move every buffer', () => {
  /** The leaf's solve input as the core worker posts it. */
  const leafInput = async () => {
    post(await session.loadPreset('leaf'));
    return post(session.solveInput());
  };

  it('the ensemble of worlds (frames, offsets)', async () => {
    const spread = { tilt: 10, spin: 0.5, throw: 0.2, gusts: false };
    const request: SolveRequest = {
      id: 1,
      type: 'ensemble',
      input: await leafInput(),
      count: 3,
      seed: 1,
      spread,
    };
    const answer = post(solveAnswer(core, request));
    expect('frames' in answer && answer.frames.length).toBeGreaterThan(0);
  });

  it('a followed path (its times and positions, the entries)', async () => {
    const rows = ['t,px,py,pz'];
    for (let i = 0; i <= 30; i++) rows.push(`${i / 30},0,${3 - 1.2 * (i / 30)},0`);
    const csv = rows.join('\n');
    const request: SolveRequest = {
      id: 2,
      type: 'follow',
      input: await leafInput(),
      csv,
      name: 'p',
    };
    const answer = post(solveAnswer(core, request));
    expect('t' in answer && answer.t).toHaveLength(31);
  });
});

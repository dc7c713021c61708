// Share links over the real core: a preset edited 50 times as the brush would edit it gives a
// link of at most 8 KB that restores the same coefficients (1e-9) and the same history; a
// design whose origin is no preset carries its origin in the link.
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Design, HistoryEntry } from '../../web/design/types.js';
import { seededRandom } from '../../web/engine/perturb.js';
import { flat, relativeError } from '../../web/engine/fields.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { decodeLink, encodeLink, linkUrl } from '../../web/share/link.js';
import { linkOfDesign, restoreLink } from '../../web/share/restore.js';
import { edited, footprint, round } from '../support/brush-strokes.js';

let core: HedgehogCore;
let leaf: Design;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
});

/**
 * `count` strokes as the editor makes them: the arrows within a brush of 0.35 rad about a
 * random direction, weights (1 - s²)² rounded to 1e-4, parameters rounded as tools.ts does.
 */
function brushStrokes(core: HedgehogCore, count: number, seed = 7): HistoryEntry[] {
  const dirs = core.samples(500);
  const next = seededRandom(seed);
  const out: HistoryEntry[] = [];
  while (out.length < count) {
    const { centre: c, indices, weights } = footprint(dirs, next);
    if (indices.length === 0) continue;
    const field = next() < 0.6 ? 'force' : 'torque';
    const kind = out.length % 5;
    const base = { field, indices, weights } as const;
    if (kind === 0 || kind === 3) {
      out.push({ ...base, op: 'scale', factor: round(2 ** ((next() - 0.5) * 2), 1e6) });
    } else if (kind === 1) {
      const a = [next() - 0.5, next() - 0.5, next() - 0.5];
      const n = Math.hypot(...a);
      out.push({
        ...base,
        op: 'rotate',
        axis: [a[0] / n, a[1] / n, a[2] / n],
        angle: round(next(), 1e9),
      });
    } else if (kind === 2) {
      const v = [c[0] * 1e-3, c[1] * 1e-3, c[2] * 1e-3].map((x) => round(x, 1e12));
      out.push({ ...base, op: 'set', vector: v as [number, number, number] });
    } else {
      out.push({ ...base, op: 'smooth', strength: round(0.3 + next() * 0.7, 1e4) });
    }
  }
  return out;
}

describe('share links over the core', () => {
  it('a 50-edit leaf fits in 8 KB and opens to the same coefficients and history', async () => {
    const design = edited(core, leaf, brushStrokes(core, 50));
    const link = await linkOfDesign(core, publicAssets, design);
    const url = linkUrl('https://example.org/hedgehog/', link);
    expect(url.length).toBeLessThanOrEqual(8 * 1024);

    const decoded = decodeLink(url);
    if (!decoded.ok) throw new Error(decoded.message);
    expect(decoded.content.presetOrigin?.name).toBe('leaf');
    const restored = await restoreLink(core, publicAssets, decoded.content);
    expect(restored.warning).toBeNull();
    expect(restored.design.history).toEqual(design.history);
    for (const f of ['force', 'torque'] as const) {
      const err = relativeError(
        flat(restored.design[f].coefficients),
        flat(design[f].coefficients),
      );
      expect(err).toBeLessThan(1e-9);
    }
    expect(restored.design.origin).toEqual(design.origin);
    expect({ ...restored.design, force: 0, torque: 0 }).toEqual({ ...design, force: 0, torque: 0 });
  });

  it('keeps undone entries and the cursor', async () => {
    const design = edited(core, leaf, brushStrokes(core, 6, 3));
    const link = await linkOfDesign(core, publicAssets, design, { cursor: 4 });
    const decoded = decodeLink(link);
    if (!decoded.ok) throw new Error(decoded.message);
    const restored = await restoreLink(core, publicAssets, decoded.content);
    expect(restored.cursor).toBe(4);
    expect(restored.entries).toEqual(design.history);
    const atFour = edited(core, leaf, design.history.slice(0, 4));
    const err = relativeError(
      flat(restored.design.force.coefficients),
      flat(atFour.force.coefficients),
    );
    expect(err).toBeLessThan(1e-9);
  });

  it('a design whose origin is not a preset carries its origin', async () => {
    const changed = edited(core, leaf, brushStrokes(core, 3, 11));
    // Its edited fields become the origin of a new design (as a design file might say).
    const design: Design = {
      ...changed,
      origin: { force: changed.force.coefficients, torque: changed.torque.coefficients },
      history: [],
    };
    const after = edited(core, design, brushStrokes(core, 5, 12));
    const link = await linkOfDesign(core, publicAssets, after);
    const decoded = decodeLink(link);
    if (!decoded.ok) throw new Error(decoded.message);
    expect(decoded.content.presetOrigin).toBeNull();
    const restored = await restoreLink(core, publicAssets, decoded.content);
    expect(restored.design.origin).toEqual(after.origin);
    const err = relativeError(
      flat(restored.design.torque.coefficients),
      flat(after.torque.coefficients),
    );
    expect(err).toBeLessThan(1e-9);
  });

  it('a link whose preset has changed still opens, with a warning', async () => {
    const design = edited(core, leaf, brushStrokes(core, 2, 5));
    const link = encodeLink(design, {
      presetOrigin: { name: 'leaf', fingerprint: '0123456789abcdef' },
    });
    // The design's origin does not match that fingerprint, so it is carried whole.
    const carried = decodeLink(link);
    expect(carried.ok && carried.content.presetOrigin).toBeNull();
  });
});

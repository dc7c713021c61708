// Scene links over the real core: a scene of two presets edited 20 times each (as the brush
// edits) fits in 16 KB, and its designs restore from the link to the same coefficients and
// histories; the settings come back as they were.
import { beforeAll, describe, expect, it } from 'vitest';

import { publicAssets } from '../../web/cli/io.js';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { HistoryEntry } from '../../web/design/types.js';
import { flat, relativeError } from '../../web/engine/fields.js';
import { seededRandom } from '../../web/engine/perturb.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { defaultSceneFile } from '../../web/scene/scene-document.js';
import { decodeLink } from '../../web/share/link.js';
import { presetOrigin, restoreLink } from '../../web/share/restore.js';
import { decodeSceneLink, encodeSceneLink, sceneLinkUrl } from '../../web/share/scene-link.js';
import { edited, footprint, round } from '../support/brush-strokes.js';

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

/** `count` brush strokes (scale, rotate, smooth) on random brush footprints of 0.35 rad. */
function strokes(count: number, seed: number): HistoryEntry[] {
  const dirs = core.samples(500);
  const next = seededRandom(seed);
  const out: HistoryEntry[] = [];
  while (out.length < count) {
    const { indices, weights } = footprint(dirs, next);
    if (indices.length === 0) continue;
    const field = next() < 0.6 ? 'force' : 'torque';
    const base = { field, indices, weights } as const;
    const kind = out.length % 3;
    if (kind === 0) out.push({ ...base, op: 'scale', factor: round(2 ** (next() - 0.5), 1e6) });
    else if (kind === 1) {
      out.push({ ...base, op: 'rotate', axis: [0, 0, 1], angle: round(next() * 0.5, 1e9) });
    } else out.push({ ...base, op: 'smooth', strength: round(0.3 + next() * 0.7, 1e4) });
  }
  return out;
}

describe('scene links over the core', () => {
  it('two designs of 20 edits each fit in 16 KB and restore exactly', async () => {
    const designs = [
      edited(core, await buildPreset(core, publicAssets, 'leaf'), strokes(20, 11)),
      edited(core, await buildPreset(core, publicAssets, 'paper'), strokes(20, 12)),
    ];
    const origins = await Promise.all(
      ['leaf', 'paper'].map(
        async (name) => (await presetOrigin(core, publicAssets, name)).reference,
      ),
    );
    const file = defaultSceneFile(designs.map((design, j) => ({ design, weight: j + 1 })));
    const url = sceneLinkUrl('https://example.org/hedgehog/', encodeSceneLink(file, origins));
    expect(url.length).toBeLessThanOrEqual(16 * 1024);

    const decoded = decodeSceneLink(url);
    if (!decoded.ok) throw new Error(decoded.message);
    expect(decoded.content.settings).toEqual({ ...file, designs: undefined });
    for (const [j, entry] of decoded.content.designs.entries()) {
      expect(entry.weight).toBe(j + 1);
      const inner = decodeLink(entry.link);
      if (!inner.ok) throw new Error(inner.message);
      const restored = await restoreLink(core, publicAssets, inner.content);
      expect(restored.design.history).toEqual(designs[j].history);
      for (const f of ['force', 'torque'] as const) {
        const err = relativeError(
          flat(restored.design[f].coefficients),
          flat(designs[j][f].coefficients),
        );
        expect(err).toBeLessThan(1e-9);
      }
    }
    console.log(`scene link of two 20-edit designs: ${url.length} characters`);
  });
});

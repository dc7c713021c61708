// The Variations view's worlds (web/explore/ensemble-worlds.ts) against `hedgehog ensemble`'s
// runEnsemble: the same starts, the same landings and spreads, each world's frames the fall
// of the design with that start; a variation's adoption entry gives exactly that fall; the
// band of the plots holds the fall. (Their cost beside runEnsemble's is a figure of
// `hedgehog bench`: ensemble_editor_ms, ensemble_editor_ratio.)
import { beforeAll, describe, expect, it } from 'vitest';
import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { FRAME_STRIDE } from '../../web/design/trajectory.js';
import type { Design } from '../../web/design/types.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { DesignDocument } from '../../web/engine/design-document.js';
import { runEnsemble } from '../../web/engine/ensemble-run.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { publicAssets } from '../../web/cli/io.js';
import { adoptionSet, ensembleWorlds } from '../../web/explore/ensemble-worlds.js';
import { bandOf, seriesOf } from '../../web/explore/plot-series.js';

let core: HedgehogCore;
let leaf: Design;
let vertices: Float64Array;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
  vertices = (await contactVertices(core, publicAssets, leaf)) as Float64Array;
});

const input = (design: Design) => ({
  design,
  contactVertices: vertices,
  basis: { cursor: 0, entries: 0 },
});

describe('the Variations view’s worlds', () => {
  it('are the ensemble of hedgehog ensemble: same starts, landings and spread', () => {
    const spread = { tilt: 15, spin: 1, throw: 0.3 };
    const worlds = ensembleWorlds(core, input(leaf), {
      count: 32,
      seed: 7,
      spread: { ...spread, gusts: false },
    });
    const cli = runEnsemble(core, leaf, {
      count: 32,
      seed: 7,
      spread,
      simulate: { contactVertices: vertices },
    });
    expect(worlds.starts).toEqual(cli.members.map((m) => m.initial));
    cli.members.forEach((m, i) => {
      const l = worlds.landings[i];
      expect(l === null).toBe(m.stats.landing === null);
      if (l && m.stats.landing) {
        expect(l.x).toBeCloseTo(m.stats.landing.x, 12);
        expect(l.z).toBeCloseTo(m.stats.landing.z, 12);
        expect(l.t).toBeCloseTo(m.stats.landing.t, 12);
      }
    });
    expect(worlds.spread.radius_50).toBeCloseTo(cli.radius_50 as number, 12);
    expect(worlds.spread.radius_90).toBeCloseTo(cli.radius_90 as number, 12);
  });

  it('adopting world i gives the design exactly world i’s fall, as one params entry', () => {
    const worlds = ensembleWorlds(core, input(leaf), {
      count: 8,
      seed: 3,
      spread: { tilt: 20, spin: 1, throw: 0.3, gusts: true },
    });
    const document = DesignDocument.fromDesign(core, leaf, {
      vertices,
      triangles: new Int32Array(0),
    });
    document.commit([{ op: 'params', set: adoptionSet(worlds, 5) }]);
    expect(document.history()).toHaveLength(1);
    const fall = document.fallAt();
    const first = worlds.offsets[5];
    const count = worlds.offsets[6] - first;
    expect(fall.frameCount).toBe(count);
    const mine = worlds.frames.subarray(first * FRAME_STRIDE, (first + count) * FRAME_STRIDE);
    expect(Array.from(fall.frames.subarray(0, count * FRAME_STRIDE))).toEqual(Array.from(mine));
  });

  it('the plots’ band holds most of the worlds at every frame', () => {
    const worlds = ensembleWorlds(core, input(leaf), {
      count: 32,
      seed: 1,
      spread: { tilt: 15, spin: 1, throw: 0.3, gusts: false },
    });
    const series = Array.from({ length: worlds.count }, (_, w) =>
      seriesOf(
        worlds.frames,
        worlds.offsets[w],
        worlds.offsets[w + 1] - worlds.offsets[w],
        leaf.initial.position,
      ),
    );
    const band = bandOf(series, 60);
    for (let i = 0; i < 60; i++) {
      const lo = band.height.lo[i] as number;
      const hi = band.height.hi[i] as number;
      const inside = series.filter((s) => s.height[i] >= lo - 1e-12 && s.height[i] <= hi + 1e-12);
      expect(inside.length).toBeGreaterThanOrEqual(24);
    }
    // Frame 0: every world starts at the release point, at rest sideways.
    expect(series.every((s) => Math.abs(s.sideways[0]) < 1e-12)).toBe(true);
  });
});

// Brush strokes as the editor makes them, for the link tests over the core: the arrows within
// a brush of 0.35 rad about a random direction, weights (1 - s²)² rounded to 1e-4 (s the
// chord distance over the brush's chord radius, arrows under 0.01 left out).
import type { HedgehogCore } from '../../web/core/core.js';
import type { Design, HistoryEntry } from '../../web/design/types.js';
import { applyEdit } from '../../web/engine/design-document.js';

/** x rounded to a multiple of 1 / p, as tools.ts rounds a stroke's parameters. */
export const round = (x: number, p: number) => Math.round(x * p) / p;

export interface Footprint {
  /** The brush's centre, a unit direction. */
  centre: number[];
  indices: number[];
  weights: number[];
}

/**
 * The footprint of one stroke over the first 500 sample directions `dirs` (core.samples(500)),
 * its centre drawn from `next`; no arrows when the brush misses them all.
 */
export function footprint(dirs: Float64Array, next: () => number): Footprint {
  const radius = 2 * Math.sin(0.35 / 2);
  const z = 2 * next() - 1;
  const phi = 2 * Math.PI * next();
  const r = Math.sqrt(1 - z * z);
  const centre = [r * Math.cos(phi), r * Math.sin(phi), z];
  const indices: number[] = [];
  const weights: number[] = [];
  for (let i = 0; i < 500; i++) {
    const d = Math.hypot(
      dirs[3 * i] - centre[0],
      dirs[3 * i + 1] - centre[1],
      dirs[3 * i + 2] - centre[2],
    );
    const s = d / radius;
    const w = s >= 1 ? 0 : (1 - s * s) ** 2;
    if (w >= 0.01) {
      indices.push(i);
      weights.push(round(w, 1e4));
    }
  }
  return { centre, indices, weights };
}

/** `design` with `entries` applied in order, each at the design's λ. */
export function edited(core: HedgehogCore, design: Design, entries: HistoryEntry[]): Design {
  return entries.reduce((d, e) => applyEdit(core, d, { ...e, lambda: d.lambda }), design);
}

/** A stroke scaling the force arrows `indices` by `factor` (the first at weight 1, the rest 0.5). */
export const scaleStroke = (indices: number[], factor: number): HistoryEntry => ({
  field: 'force',
  op: 'scale',
  indices,
  weights: indices.map((_, k) => (k === 0 ? 1 : 0.5)),
  factor,
});

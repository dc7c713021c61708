// The plots' quantities of a fall against time (pure): height, speed, sideways offset from
// the release's vertical, tilt (the body's y axis from the world's, as stats.md `tilt_max`)
// and spin rate about the world vertical (|ŷ · R ω| / 2π, as stats.md `spin_rate`); and the
// band of an ensemble: the 10th and 90th percentiles over the worlds still falling.
import { verticalRow } from '../design/stats.js';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';

export const QUANTITIES = [
  { key: 'height', label: 'Height', unit: 'm' },
  { key: 'speed', label: 'Speed', unit: 'm/s' },
  { key: 'sideways', label: 'Sideways', unit: 'm' },
  { key: 'tilt', label: 'Tilt', unit: '°' },
  { key: 'spin', label: 'Spin', unit: 'rev/s' },
] as const;

export type QuantityKey = (typeof QUANTITIES)[number]['key'];
export type Series = Record<QuantityKey, Float64Array>;

/** The five quantities of `count` frames from frame `first` of `frames` (packed layout). */
export function seriesOf(
  frames: Float64Array,
  first: number,
  count: number,
  release: readonly number[],
): Series {
  const out = Object.fromEntries(QUANTITIES.map((q) => [q.key, new Float64Array(count)])) as Series;
  for (let i = 0; i < count; i++) {
    const o = (first + i) * FRAME_STRIDE;
    const p = o + FRAME_OFFSETS.position;
    const q = o + FRAME_OFFSETS.orientation;
    const v = o + FRAME_OFFSETS.velocity;
    const w = o + FRAME_OFFSETS.angularVelocity;
    const [px, py, pz] = [frames[p], frames[p + 1], frames[p + 2]];
    const [vx, vy, vz] = [frames[v], frames[v + 1], frames[v + 2]];
    const [wx, wy, wz] = [frames[w], frames[w + 1], frames[w + 2]];
    // The world y components of the body axes, as stats.ts reads tilt and spin.
    const [ryx, ryy, ryz] = verticalRow([frames[q], frames[q + 1], frames[q + 2], frames[q + 3]]);
    out.height[i] = py;
    out.speed[i] = Math.hypot(vx, vy, vz);
    out.sideways[i] = Math.hypot(px - release[0], pz - release[2]);
    out.tilt[i] = (Math.acos(Math.max(-1, Math.min(1, ryy))) * 180) / Math.PI;
    out.spin[i] = Math.abs(ryx * wx + ryy * wy + ryz * wz) / (2 * Math.PI);
  }
  return out;
}

export interface Band {
  lo: (number | null)[];
  hi: (number | null)[];
}

/** The q-quantile of sorted values (linear between neighbours). */
function quantile(sorted: number[], q: number): number {
  const x = q * (sorted.length - 1);
  const i = Math.floor(x);
  const a = x - i;
  return i + 1 < sorted.length ? sorted[i] * (1 - a) + sorted[i + 1] * a : sorted[i];
}

/** Worlds needed at a frame for the band to be drawn there. */
export const BAND_MIN_WORLDS = 3;

/** The 10–90% band of each quantity over `worlds` at frames 0 … length − 1. */
export function bandOf(worlds: readonly Series[], length: number): Record<QuantityKey, Band> {
  const out = {} as Record<QuantityKey, Band>;
  for (const { key } of QUANTITIES) {
    const lo: (number | null)[] = new Array<number | null>(length).fill(null);
    const hi: (number | null)[] = new Array<number | null>(length).fill(null);
    const values: number[] = [];
    for (let i = 0; i < length; i++) {
      values.length = 0;
      for (const w of worlds) {
        const v = w[key];
        if (i < v.length && Number.isFinite(v[i])) values.push(v[i]);
      }
      if (values.length < BAND_MIN_WORLDS) continue;
      values.sort((a, b) => a - b);
      lo[i] = quantile(values, 0.1);
      hi[i] = quantile(values, 0.9);
    }
    out[key] = { lo, hi };
  }
  return out;
}

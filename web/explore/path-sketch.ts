// "Draw path" (explore bar): a stroke drawn over the preview made into a target path for
// `follow`. The pure parts: where a pointer ray meets the vertical plane through the fall's
// start that faces the camera, the time the current fall first comes down to a height, and
// the stroke thinned into the rows of a path CSV (formats.md; web/steer/path-csv.ts reads it).
// docs/steering.md "Drawing the path" says how the times are assigned and where the limits are.
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';

export type Vec3 = readonly [number, number, number];

/** s: a drawn path shorter than this is refused. */
export const MIN_SKETCH_SECONDS = 0.2;
/** s: below the fall's landing the times use its descent over this last stretch. */
const DESCENT_WINDOW = 0.1;
/** The camera must look at least this far from straight down (sine): else the plane is edge-on. */
const MIN_HORIZONTAL = Math.sin((10 * Math.PI) / 180);

/**
 * The unit normal of the vertical plane that faces a camera looking along `view`: the view
 * direction's horizontal part. Null when the camera looks (nearly) straight down or up, where
 * that plane is seen edge-on and nothing can be drawn on it.
 */
export function facingNormal(view: Vec3): Vec3 | null {
  const length = Math.hypot(view[0], view[1], view[2]);
  const horizontal = Math.hypot(view[0], view[2]);
  if (!(length > 0) || horizontal / length < MIN_HORIZONTAL) return null;
  return [view[0] / horizontal, 0, view[2] / horizontal];
}

/**
 * Where the ray from `origin` along `direction` meets the plane through `start` with unit
 * normal `normal`; null if the ray runs along the plane or away from it.
 */
export function rayOnPlane(origin: Vec3, direction: Vec3, start: Vec3, normal: Vec3): Vec3 | null {
  const along = direction[0] * normal[0] + direction[1] * normal[1] + direction[2] * normal[2];
  if (Math.abs(along) < 1e-9) return null;
  const gap =
    (start[0] - origin[0]) * normal[0] +
    (start[1] - origin[1]) * normal[1] +
    (start[2] - origin[2]) * normal[2];
  const s = gap / along;
  if (!(s > 0)) return null;
  return [origin[0] + s * direction[0], origin[1] + s * direction[1], origin[2] + s * direction[2]];
}

/** The current fall's heights against time: when it first comes down to a height. */
export interface HeightClock {
  /** s: when the fall first comes down to height y (extended below its lowest point). */
  timeAt(y: number): number;
  /** The start (first frame). */
  start: { t: number; y: number };
  /** The lowest point of the fall and when it first gets there (its landing). */
  lowest: { t: number; y: number };
  /** m/s: the descent speed over the last stretch before the lowest point (null: none). */
  descentSpeed: number | null;
  /** s: the fall's frame spacing. */
  frameStep: number;
}

/**
 * The clock of a fall packed as the core packs it (design/trajectory.ts FRAME_OFFSETS).
 * A height at or above the start is reached at the start's time; between frames the time is
 * interpolated linearly; below the lowest point it goes on at the last descent speed.
 */
export function heightClock(frames: ArrayLike<number>, frameCount: number): HeightClock {
  if (frameCount < 1) throw new RangeError('heightClock: a fall of no frames');
  const t = new Float64Array(frameCount);
  const y = new Float64Array(frameCount);
  /** The running minimum of the height: where the fall has come down to by frame i. */
  const low = new Float64Array(frameCount);
  for (let i = 0; i < frameCount; i++) {
    t[i] = frames[i * FRAME_STRIDE + FRAME_OFFSETS.t];
    y[i] = frames[i * FRAME_STRIDE + FRAME_OFFSETS.position + 1];
    low[i] = i === 0 ? y[0] : Math.min(low[i - 1], y[i]);
  }
  const last = frameCount - 1;
  let lowestAt = 0;
  while (lowestAt < last && low[lowestAt] > low[last]) lowestAt++;
  const lowest = { t: t[lowestAt], y: low[last] };

  // The descent speed over the last DESCENT_WINDOW before the lowest point; where that
  // stretch is flat, the average descent of the whole fall.
  let j = lowestAt;
  while (j > 0 && t[j] > lowest.t - DESCENT_WINDOW) j--;
  let descentSpeed: number | null = j < lowestAt ? (y[j] - lowest.y) / (lowest.t - t[j]) : null;
  if (descentSpeed === null || !(descentSpeed > 1e-6)) {
    const whole = lowestAt > 0 ? (y[0] - lowest.y) / (lowest.t - t[0]) : 0;
    descentSpeed = whole > 1e-6 ? whole : null;
  }

  const timeAt = (h: number): number => {
    if (h >= y[0]) return t[0];
    if (h < lowest.y) {
      return descentSpeed === null ? Infinity : lowest.t + (lowest.y - h) / descentSpeed;
    }
    // The first frame at or below h (low is non-increasing): a binary search.
    let lo = 1;
    let hi = last;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (low[mid] <= h) hi = mid;
      else lo = mid + 1;
    }
    // Frame lo is the first at or below h, so frame lo − 1 is above it.
    const f = (y[lo - 1] - h) / (y[lo - 1] - y[lo]);
    return t[lo - 1] + f * (t[lo] - t[lo - 1]);
  };
  const frameStep = frameCount > 1 ? (t[last] - t[0]) / last : 1 / 60;
  return { timeAt, start: { t: t[0], y: y[0] }, lowest, descentSpeed, frameStep };
}

/** One row of a path: s and world m. */
export interface PathRow {
  t: number;
  x: number;
  y: number;
  z: number;
}

export type Sketch =
  | { ok: true; rows: PathRow[]; dropped: { rising: number; thinned: number } }
  | { ok: false; message: string };

/**
 * The drawn points (world, in drawing order) as a path: each point timed by `clock` (a point
 * under the ground is put on it), points that would go back up in time dropped (the path must
 * descend), the rest thinned to one row per `step` s (the fall's frame spacing by default; the
 * stroke's last point is kept). Refused with a message when fewer than 2 rows or less than
 * MIN_SKETCH_SECONDS are left.
 */
export function sketchPath(
  points: readonly Vec3[],
  clock: HeightClock,
  options: { ground: number; step?: number },
): Sketch {
  const step = options.step ?? clock.frameStep;
  const rows: PathRow[] = [];
  let rising = 0;
  let thinned = 0;
  let tail: PathRow | null = null;
  for (const p of points) {
    const y = Math.max(p[1], options.ground);
    const t = clock.timeAt(y);
    if (!Number.isFinite(t)) continue;
    const row = { t, x: p[0], y, z: p[2] };
    const previous = rows[rows.length - 1];
    if (!previous) {
      rows.push(row);
      continue;
    }
    if (t <= previous.t) {
      rising++;
      continue;
    }
    if (t - previous.t < step) {
      thinned++;
      if (!tail || t > tail.t) tail = row;
      continue;
    }
    rows.push(row);
    tail = null;
  }
  // The stroke's end: kept (instead of the row before it, where that is too close).
  if (tail) {
    if (rows.length > 1 && tail.t - rows[rows.length - 1].t < step / 2) rows.pop();
    rows.push(tail);
    thinned--;
  }
  const first = points[0];
  const end = points[points.length - 1];
  if (rows.length < 2 || rows[rows.length - 1].t - rows[0].t < MIN_SKETCH_SECONDS) {
    if (points.length > 0 && points.every((p) => p[1] >= clock.start.y)) {
      return {
        ok: false,
        message:
          `The drawn path is all above where the fall starts (y = ${clock.start.y.toFixed(2)} m): ` +
          'its times come from the heights the fall comes down to, so draw from the start downward. ' +
          'The design is unchanged.',
      };
    }
    if (first && end && end[1] > first[1] && rows.length < 2) {
      return {
        ok: false,
        message:
          'The drawn path goes up: a fall comes down. Draw it downward from where it should start. The design is unchanged.',
      };
    }
    const span = rows.length < 2 ? 0 : rows[rows.length - 1].t - rows[0].t;
    return {
      ok: false,
      message:
        `The drawn path is too short: ${span.toFixed(2)} s of the fall (at least ${MIN_SKETCH_SECONDS} s, ` +
        'and at least 2 points going down). Draw a longer stroke downward. The design is unchanged.',
    };
  }
  return { ok: true, rows, dropped: { rising, thinned } };
}

/**
 * The rows as a path CSV (formats.md: header t,px,py,pz), every number written exactly (a
 * stroke begun on the start keeps the release point to the last bit).
 */
export function pathCsv(rows: readonly PathRow[]): string {
  const lines = rows.map((r) => `${r.t},${r.x},${r.y},${r.z}`);
  return `t,px,py,pz\n${lines.join('\n')}\n`;
}

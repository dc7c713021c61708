// "Draw path" (web/explore/path-sketch.ts): a stroke drawn on the vertical plane through the
// fall's start is timed by the heights the current fall comes down to, thinned, and written
// as a path CSV that the follow solver's reader takes; strokes that cannot be a fall's path
// are refused with a message.
import { describe, expect, it } from 'vitest';

import {
  facingNormal,
  heightClock,
  MIN_SKETCH_SECONDS,
  pathCsv,
  rayOnPlane,
  sketchPath,
} from '../../web/explore/path-sketch.js';
import type { Vec3 } from '../../web/explore/path-sketch.js';
import { checkPathStart, parseTargetPath } from '../../web/steer/path-csv.js';

const STRIDE = 23;
const FPS = 60;
const START: Vec3 = [0.2, 2, -0.1];
const GROUND = 0;
/** Where the leaf-like fall comes to rest (its centre of mass above the ground). */
const REST = 0.01;

/**
 * A leaf-like fall packed as the core packs it: from rest to 0.6 m/s with a flutter that
 * lifts it a little now and then, drifting sideways, resting at REST from when it gets there.
 */
function leafFall(seconds = 6): {
  frames: Float64Array;
  count: number;
  height: (t: number) => number;
} {
  const tau = 0.25;
  const height = (t: number) =>
    Math.max(
      REST,
      START[1] -
        0.6 * (t - tau * (1 - Math.exp(-t / tau))) +
        0.12 * Math.sin(2 * Math.PI * 1.5 * t) * (1 - Math.exp(-t / tau)) * Math.exp(-t / 3),
    );
  const count = seconds * FPS + 1;
  const frames = new Float64Array(count * STRIDE);
  for (let i = 0; i < count; i++) {
    const t = i / FPS;
    frames[i * STRIDE] = t;
    frames[i * STRIDE + 1] = START[0] + 0.05 * t;
    frames[i * STRIDE + 2] = height(t);
    frames[i * STRIDE + 3] = START[2];
    frames[i * STRIDE + 7] = 1;
  }
  return { frames, count, height };
}

/** The fall's height at time t, read from its frames as a user would (linear between them). */
function heightAt(fall: ReturnType<typeof leafFall>, t: number): number {
  const i = Math.min(Math.floor(t * FPS), fall.count - 2);
  const f = t * FPS - i;
  return (1 - f) * fall.frames[i * STRIDE + 2] + f * fall.frames[(i + 1) * STRIDE + 2];
}

/** A stroke of `n` points from a to b (as a pointer drag gives them). */
function stroke(a: Vec3, b: Vec3, n: number): Vec3[] {
  return Array.from({ length: n }, (_, i) => {
    const f = i / (n - 1);
    return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])] as Vec3;
  });
}

describe('the plane facing the camera, through the start', () => {
  const camera: Vec3 = [3, 2.5, 4];
  const look: Vec3 = [START[0] - camera[0], START[1] - 0.8 - camera[1], START[2] - camera[2]];

  it('is vertical, faces the camera, and a ray at the start meets it at the start', () => {
    const n = facingNormal(look)!;
    expect(n[1]).toBe(0);
    expect(Math.hypot(...n)).toBeCloseTo(1, 12);
    // Perpendicular to the camera's horizontal view direction.
    const h = Math.hypot(look[0], look[2]);
    expect(n[0] * (-look[2] / h) + n[2] * (look[0] / h)).toBeCloseTo(0, 12);
    const toStart: Vec3 = [START[0] - camera[0], START[1] - camera[1], START[2] - camera[2]];
    const hit = rayOnPlane(camera, toStart, START, n)!;
    hit.forEach((v, k) => expect(v).toBeCloseTo(START[k], 12));
  });

  it('a ray below the start meets the plane straight under it in depth, on the plane', () => {
    const n = facingNormal(look)!;
    const below: Vec3 = [START[0] + 0.3 * -n[2], 0.5, START[2] + 0.3 * n[0]];
    const dir: Vec3 = [below[0] - camera[0], below[1] - camera[1], below[2] - camera[2]];
    const hit = rayOnPlane(camera, dir, START, n)!;
    hit.forEach((v, k) => expect(v).toBeCloseTo(below[k], 12));
    const off = (hit[0] - START[0]) * n[0] + (hit[2] - START[2]) * n[2];
    expect(off).toBeCloseTo(0, 12);
  });

  it('a camera looking straight down, or a ray away from the plane, gives no point', () => {
    expect(facingNormal([0, -1, 0])).toBeNull();
    expect(facingNormal([0.05, -1, 0])).toBeNull();
    const n = facingNormal(look)!;
    const away: Vec3 = [-look[0], look[1], -look[2]];
    expect(rayOnPlane(camera, away, START, n)).toBeNull();
  });
});

describe('times from the current fall', () => {
  const fall = leafFall();
  const clock = heightClock(fall.frames, fall.count);

  it('a straight line drawn down from the start gets the times the fall has those heights', () => {
    const points = stroke(START, [START[0], 0.3, START[2]], 400);
    const sketch = sketchPath(points, clock, { ground: GROUND });
    expect(sketch.ok).toBe(true);
    if (!sketch.ok) return;
    const { rows } = sketch;
    expect(rows[0]).toEqual({ t: 0, x: START[0], y: START[1], z: START[2] });
    for (const r of rows) expect(heightAt(fall, r.t)).toBeCloseTo(r.y, 9);
    // The fall first reaches y = 0.3 at about 3.08 s (from 2 m at about 0.6 m/s).
    expect(rows[rows.length - 1].y).toBeCloseTo(0.3, 12);
    expect(rows[rows.length - 1].t).toBeGreaterThan(2.8);
    expect(rows[rows.length - 1].t).toBeLessThan(3.3);
    // Thinned to about one row per frame of the fall, times increasing.
    for (let i = 1; i < rows.length; i++) {
      expect(rows[i].t - rows[i - 1].t).toBeGreaterThanOrEqual(1 / FPS / 2 - 1e-12);
    }
    expect(rows.length).toBeLessThan(rows[rows.length - 1].t * FPS + 2);
    expect(rows.length).toBeGreaterThan(rows[rows.length - 1].t * FPS * 0.5);
  });

  it('where the flutter lifts the fall, a height gets the first time it comes down to it', () => {
    // A height the fall passes after its first half second, rises back above, and passes again.
    let t1 = -1;
    for (let i = FPS / 2; i < fall.count; i++) {
      if (fall.frames[i * STRIDE + 2] > fall.frames[(i - 1) * STRIDE + 2]) {
        t1 = (i - 1) / FPS;
        break;
      }
    }
    expect(t1).toBeGreaterThan(0);
    const y = fall.height(t1) + 0.001;
    const t = clock.timeAt(y);
    expect(t).toBeLessThan(t1);
    expect(heightAt(fall, t)).toBeCloseTo(y, 9);
    expect(clock.timeAt(START[1] + 1)).toBe(0);
  });

  it('below where the fall lands, time goes on at its last descent speed', () => {
    expect(clock.lowest.y).toBeCloseTo(REST, 12);
    // The speed it comes down at over its last tenth of a second before resting.
    const landing = clock.lowest.t;
    const before = (fall.height(landing - 0.1) - REST) / 0.1;
    expect(clock.descentSpeed!).toBeCloseTo(before, 2);
    expect(clock.descentSpeed!).toBeGreaterThan(0.1);
    const t = clock.timeAt(REST - 0.006);
    expect(t).toBeCloseTo(clock.lowest.t + 0.006 / clock.descentSpeed!, 12);
    // A stroke down past the ground ends on the ground.
    const sketch = sketchPath(stroke(START, [START[0], -0.5, START[2]], 800), clock, {
      ground: GROUND,
    });
    expect(sketch.ok).toBe(true);
    if (!sketch.ok) return;
    const last = sketch.rows[sketch.rows.length - 1];
    expect(last.y).toBe(GROUND);
    expect(last.t).toBeCloseTo(clock.lowest.t + REST / clock.descentSpeed!, 9);
  });

  it('a stroke that wavers back up keeps only the points going down', () => {
    const down1 = stroke(START, [0.3, 1.5, START[2]], 100);
    const up = stroke([0.3, 1.5, START[2]], [0.35, 1.7, START[2]], 50);
    const down2 = stroke([0.35, 1.7, START[2]], [0.4, 1.0, START[2]], 100);
    const sketch = sketchPath([...down1, ...up, ...down2], clock, { ground: GROUND });
    expect(sketch.ok).toBe(true);
    if (!sketch.ok) return;
    expect(sketch.dropped.rising).toBeGreaterThan(50);
    for (let i = 1; i < sketch.rows.length; i++) {
      expect(sketch.rows[i].t).toBeGreaterThan(sketch.rows[i - 1].t);
      expect(sketch.rows[i].y).toBeLessThan(sketch.rows[i - 1].y);
    }
    expect(sketch.rows[sketch.rows.length - 1].y).toBeCloseTo(1.0, 12);
  });

  it('an upward stroke is refused: the path must come down', () => {
    const sketch = sketchPath(stroke([0.2, 1, -0.1], [0.3, 1.8, -0.1], 80), clock, {
      ground: GROUND,
    });
    expect(sketch).toEqual({ ok: false, message: expect.stringMatching(/goes up.*unchanged/) });
  });

  it('a stroke above the start is refused: the fall never comes down to it', () => {
    const sketch = sketchPath(stroke([0.2, 2.5, -0.1], [0.3, 2.1, -0.1], 80), clock, {
      ground: GROUND,
    });
    expect(sketch).toEqual({
      ok: false,
      message: expect.stringMatching(/above where the fall starts/),
    });
  });

  it('a stroke of under 0.2 s of the fall, or a single point, is refused as too short', () => {
    // 3 cm down the middle of the fall (about 0.6 m/s there): a twentieth of a second.
    const y = fall.height(1.5);
    const short = sketchPath(stroke([0.2, y, -0.1], [0.25, y - 0.03, -0.1], 20), clock, {
      ground: GROUND,
    });
    expect(short).toEqual({ ok: false, message: expect.stringMatching(/too short.*0\.2 s/) });
    const dot = sketchPath([[0.2, 1, -0.1]], clock, { ground: GROUND });
    expect(dot).toEqual({ ok: false, message: expect.stringMatching(/too short/) });
    expect(MIN_SKETCH_SECONDS).toBe(0.2);
  });
});

describe('the drawn path as a CSV', () => {
  const fall = leafFall();
  const clock = heightClock(fall.frames, fall.count);

  it('reads back with the follow solver’s reader: same rows, a start above the ground', () => {
    // A thousand pointer moves drifting sideways as it comes down.
    const points = stroke(START, [START[0] + 0.4, 0.2, START[2] + 0.1], 1000);
    const sketch = sketchPath(points, clock, { ground: GROUND });
    expect(sketch.ok).toBe(true);
    if (!sketch.ok) return;
    const csv = pathCsv(sketch.rows);
    expect(csv.split('\n')[0]).toBe('t,px,py,pz');
    const path = parseTargetPath(csv, 'drawn path');
    expect(path.rows).toBe(sketch.rows.length);
    expect(path.rows).toBeLessThan(points.length / 3);
    expect(() => checkPathStart(path, GROUND, 'drawn path')).not.toThrow();
    sketch.rows.forEach((r, i) => {
      expect(path.t[i]).toBe(r.t);
      expect([...path.position.subarray(3 * i, 3 * i + 3)]).toEqual([r.x, r.y, r.z]);
    });
    // The stroke's end is the path's end.
    expect(path.position[3 * (path.rows - 1) + 1]).toBeCloseTo(0.2, 12);
  });
});

// "Draw path": a stroke over the preview, drawn live on the upright plane through the fall's
// start facing the camera (the orbit controls off meanwhile), then timed by the current fall
// (path-sketch.ts), checked as a CSV is, and handed to the follow solve.
import { Vector3 } from 'three';
import { describeError } from '../design/errors.js';
import { FRAME_OFFSETS } from '../design/trajectory.js';
import type { EditorHost } from '../host/editor-host.js';
import type { View } from '../render/view.js';
import { checkPathStart, parseTargetPath } from '../steer/path-csv.js';
import { facingNormal, heightClock, pathCsv, rayOnPlane, sketchPath } from './path-sketch.js';
import type { PathRow, Vec3 } from './path-sketch.js';
import type { FollowAnswer } from './solve-protocol.js';
import { viewRay } from './steer-marks.js';
import type { SteerMarks } from './steer-marks.js';

/** CSS px: a stroke pressed this close to the fall's start begins exactly at the start. */
const START_SNAP = 12;

/** A pointer's position in a view's CSS px. */
export function viewPoint(view: View, e: PointerEvent): { x: number; y: number } {
  const r = view.container.getBoundingClientRect();
  return { x: e.clientX - r.left, y: e.clientY - r.top };
}

export class PathDrawing {
  /** The last drawn path handed to the follow solve (its rows), or null. */
  lastSketch: PathRow[] | null = null;
  /** The stroke under way: its points (world), the plane drawn on, the orbit's state before. */
  private stroke: {
    pointerId: number;
    points: Vec3[];
    start: Vec3;
    normal: Vec3;
    orbitWas: boolean;
  } | null = null;

  constructor(
    private readonly host: EditorHost,
    private readonly marks: SteerMarks,
    /** Follows a path given as CSV text (the drawn path's, once checked). */
    private readonly follow: (csv: string, name: string) => Promise<FollowAnswer | null>,
    /** Called when a drawn path is about to be followed ("Draw path" turns off). */
    private readonly drawn: () => void,
  ) {}

  /** Whether a stroke is under way (of this pointer, where given). */
  drawing(pointerId?: number): boolean {
    return this.stroke !== null && (pointerId === undefined || this.stroke.pointerId === pointerId);
  }

  /** A left press over the preview with "Draw path" on: a stroke starts, orbiting stops. */
  begin(e: PointerEvent): void {
    const snapshot = this.host.snapshot;
    const trajectory = snapshot?.trajectory;
    if (!snapshot || !trajectory || trajectory.frameCount < 1) return;
    const view = this.host.preview.view;
    const look = view.camera.getWorldDirection(new Vector3());
    const normal = facingNormal([look.x, look.y, look.z]);
    if (!normal) {
      this.host.messages.error(
        'The camera looks straight down: orbit it to look at the fall from the side to draw its path.',
      );
      return;
    }
    const f = trajectory.frames;
    const p = FRAME_OFFSETS.position; // the first frame's
    const start: Vec3 = [f[p], f[p + 1], f[p + 2]];
    const orbit = this.host.preview.orbit;
    this.stroke = {
      pointerId: e.pointerId,
      points: [],
      start,
      normal,
      orbitWas: orbit.enabled,
    };
    orbit.enabled = false;
    try {
      view.surface.setPointerCapture(e.pointerId);
    } catch {
      // No capture (a synthetic event): the stroke still follows moves over the preview.
    }
    e.preventDefault();
    this.extend(e);
    // Pressed on the body's start: the path starts there (the release point kept).
    const at = viewPoint(view, e);
    const s = view.toScreen(new Vector3(...start));
    if (Math.hypot(at.x - s.x, at.y - s.y) <= START_SNAP) {
      this.stroke.points[0] = this.stroke.start;
    }
  }

  /** The point under the pointer on the stroke's plane, added to the stroke (drawn live). */
  extend(e: PointerEvent): void {
    const stroke = this.stroke;
    if (!stroke) return;
    const view = this.host.preview.view;
    const at = viewPoint(view, e);
    const { origin: o, direction: d } = viewRay(view, at.x, at.y);
    const p = rayOnPlane([o.x, o.y, o.z], [d.x, d.y, d.z], stroke.start, stroke.normal);
    if (!p) return;
    stroke.points.push(p);
    this.marks.setPath(Float64Array.from(stroke.points.flat()));
  }

  /** Ends the stroke (orbiting as before); `follow`: the drawn path is followed. */
  end(follow: boolean): void {
    const stroke = this.stroke;
    if (!stroke) return;
    this.stroke = null;
    this.host.preview.orbit.enabled = stroke.orbitWas;
    const surface = this.host.preview.view.surface;
    if (surface.hasPointerCapture(stroke.pointerId)) {
      surface.releasePointerCapture(stroke.pointerId);
    }
    if (!follow) {
      this.marks.setPath(null);
      return;
    }
    void this.followStroke(stroke.points);
  }

  /** The drawn points timed by the current fall, checked as a CSV is, and followed. */
  async followStroke(points: readonly Vec3[]): Promise<FollowAnswer | null> {
    const snapshot = this.host.snapshot;
    if (!snapshot) return null;
    const ground = snapshot.params.sim.ground;
    const t = snapshot.trajectory;
    const sketch = sketchPath(points, heightClock(t.frames, t.frameCount), { ground });
    if (!sketch.ok) {
      this.marks.setPath(null);
      this.host.messages.error(sketch.message);
      return null;
    }
    const csv = pathCsv(sketch.rows);
    try {
      checkPathStart(parseTargetPath(csv, 'drawn path'), ground, 'drawn path');
    } catch (error) {
      this.marks.setPath(null);
      this.host.messages.error(`${describeError(error)}. The design is unchanged.`);
      return null;
    }
    this.lastSketch = sketch.rows;
    this.drawn();
    const answer = await this.follow(csv, 'drawn path');
    if (!answer) this.marks.setPath(null);
    return answer;
  }
}

// The scene's air for display: the wind w(t, x) of model.md's gusty wind ("Gusts", core
// sim/gust.h) — the mean wind plus 16 cosine partials per axis, frozen into the air and
// carried by the mean wind — evaluated by its direct sum (web/design/gust.ts windField, as the
// preview's wind indicator does), on the scene's clock (every object's gusts' clock: its
// sim.start is its release), so the streaks of the scene view move as the bodies' air does.
// Only the view reads it; the falls are the core's.
import type { WindField } from '../design/gust.js';
import { windField } from '../design/gust.js';
import type { SceneFile } from '../scene/scene-document.js';

export class GustDisplay {
  private readonly field: WindField;
  private readonly point = [0, 0, 0];
  /** Whether there is any air motion to show. */
  readonly moving: boolean;

  constructor(air: SceneFile['air']) {
    this.field = windField(air, 0);
    this.moving = this.field.gusty || Math.hypot(...air.wind) > 1e-6;
  }

  /** The wind at scene time t and point (x, y, z), m/s, into `out`. */
  at(t: number, x: number, y: number, z: number, out: number[]): void {
    const p = this.point;
    p[0] = x;
    p[1] = y;
    p[2] = z;
    this.field.at(t, p, out);
  }
}

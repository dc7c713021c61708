// The scene's air for display: the wind w(t, x) of physics.md ("Gusts", core sim/gust.h) —
// the mean wind plus 16 cosine partials per axis, frozen into the air and carried by the
// mean wind — evaluated by its direct sum, so the streaks of the scene view move as the
// bodies' air does. Only the view reads it; the falls are the core's.
import type { Vec3 } from '../design/types.js';
import { sceneRandom } from '../scene/random.js';
import type { SceneFile } from '../scene/scene-document.js';

const PARTIALS = 16;

export class GustDisplay {
  private readonly omega = new Float64Array(PARTIALS);
  private readonly amplitude = new Float64Array(PARTIALS);
  private readonly phase = [0, 1, 2].map(() => new Float64Array(PARTIALS));
  private readonly sigma: Vec3;
  private readonly mean: Vec3;
  private readonly advection: Vec3;
  readonly gusty: boolean;

  constructor(air: SceneFile['air']) {
    const { gust, wind } = air;
    this.mean = [...wind];
    const [sh, sv] = gust.intensity;
    this.sigma = [sh, sv, sh];
    this.gusty = sh > 0 || sv > 0;
    const [lo, hi] = gust.band;
    let sum = 0;
    for (let j = 0; j < PARTIALS; j++) {
      const f = lo * (hi / lo) ** (j / (PARTIALS - 1));
      this.omega[j] = 2 * Math.PI * f;
      this.amplitude[j] = f ** (-1 / 3);
      sum += this.amplitude[j] ** 2 / 2;
    }
    const c = 1 / Math.sqrt(sum);
    for (let j = 0; j < PARTIALS; j++) this.amplitude[j] *= c;
    const next = sceneRandom(gust.seed);
    for (const axis of this.phase)
      for (let j = 0; j < PARTIALS; j++) axis[j] = 2 * Math.PI * next();
    const w2 = wind[0] ** 2 + wind[1] ** 2 + wind[2] ** 2;
    this.advection = w2 < 1e-18 ? [0, 0, 0] : [wind[0] / w2, wind[1] / w2, wind[2] / w2];
  }

  /** The wind at scene time t and point (x, y, z), m/s, into `out`. */
  at(t: number, x: number, y: number, z: number, out: number[]): void {
    out[0] = this.mean[0];
    out[1] = this.mean[1];
    out[2] = this.mean[2];
    if (!this.gusty) return;
    const a = this.advection;
    const tau = t - (x * a[0] + y * a[1] + z * a[2]);
    for (let axis = 0; axis < 3; axis++) {
      let g = 0;
      const phase = this.phase[axis];
      for (let j = 0; j < PARTIALS; j++)
        g += this.amplitude[j] * Math.cos(this.omega[j] * tau + phase[j]);
      out[axis] += this.sigma[axis] * g;
    }
  }

  /** Whether there is any air motion to show. */
  get moving(): boolean {
    return this.gusty || Math.hypot(...this.mean) > 1e-6;
  }
}

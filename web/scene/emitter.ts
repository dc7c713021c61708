// Where a scene's objects start: a point drawn in the emitter (formats.md "Scene file").
// - box: uniform in the axis-aligned box `center ± size/2`;
// - disk: uniform over the disk of `radius` about `center`, horizontal (in the plane
//   y = center.y), or vertical facing the mean wind (its normal the wind's horizontal
//   direction; the x axis where the wind has no horizontal part);
// - point: `center`.
// Every draw takes exactly three uniform numbers, whatever the shape, so that a scene's other
// draws do not shift when only the emitter changes.
import type { Vec3 } from '../design/types.js';
import type { Emitter } from './scene.js';

/** Uniform numbers each emitter draw takes. */
export const EMITTER_DRAWS = 3;

/** The position for the uniform numbers u (three of them, each in [0, 1)). */
export function emitterPoint(emitter: Emitter, u: readonly number[], wind: Vec3): Vec3 {
  const [cx, cy, cz] = emitter.center;
  switch (emitter.shape) {
    case 'point':
      return [cx, cy, cz];
    case 'box': {
      const [sx, sy, sz] = emitter.size;
      return [cx + (u[0] - 0.5) * sx, cy + (u[1] - 0.5) * sy, cz + (u[2] - 0.5) * sz];
    }
    case 'disk': {
      const r = emitter.radius * Math.sqrt(u[0]);
      const angle = 2 * Math.PI * u[1];
      const a = r * Math.cos(angle);
      const b = r * Math.sin(angle);
      if (emitter.horizontal) return [cx + a, cy, cz + b];
      const [nx, nz] = diskNormal(wind);
      // In-plane axes: horizontal (−n_z, 0, n_x) and vertical y.
      return [cx - a * nz, cy + b, cz + a * nx];
    }
  }
}

/** The horizontal unit normal (x, z) of a vertical disk: along the wind, else +x. */
export function diskNormal(wind: readonly number[]): [number, number] {
  const h = Math.hypot(wind[0], wind[2]);
  return h < 1e-9 ? [1, 0] : [wind[0] / h, wind[2] / h];
}

/** The lowest height an emitter reaches (objects start at or above it). */
export function emitterBottom(emitter: Emitter): number {
  const cy = emitter.center[1];
  switch (emitter.shape) {
    case 'point':
      return cy;
    case 'box':
      return cy - emitter.size[1] / 2;
    case 'disk':
      return emitter.horizontal ? cy : cy - emitter.radius;
  }
}

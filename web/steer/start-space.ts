// The free quantities of a start (issue 10 "Land here"): what the landing solver may change
// and how far, as a vector u of normalised variables. The release point is never free.
//   tilt   (tx, tz) in the unit disk: the design's orientation tilted by up to TILT_MAX about
//          the horizontal axis (tx, 0, tz)/|…| (world frame); yaw in [−1, 1): then turned by
//          yaw·180° about the vertical (any heading).
//   spin   (wx, wy, wz) in [−1, 1]³: body-frame angular velocity = the design's + SPIN_MAX·w.
//   throw  (vx, vz) in the unit disk, vy in [−1, 1]: velocity = the design's +
//          (THROW_HORIZONTAL·vx, THROW_VERTICAL·vy, THROW_HORIZONTAL·vz).
//   wind-seed: the gusts' seed (air.gust.seed), an integer, searched by sampling only.
// docs/steering.md explains the ranges.
import { normalisedOrNull } from '../design/unit-vectors.js';
import type { InitialState, Quat, Vec3 } from '../design/types.js';
import { multiplyQuaternions as multiply } from '../design/orientation.js';

export const FREE_QUANTITIES = ['tilt', 'spin', 'throw', 'wind-seed'] as const;
export type FreeQuantity = (typeof FREE_QUANTITIES)[number];

/** The documented ranges of the free quantities. */
export const FREE_RANGES = {
  /** Largest tilt from the design's orientation, degrees (any heading on top). */
  tiltDegrees: 60,
  /** Largest change of each body-frame angular velocity component, rad/s. */
  spin: 10,
  /** Largest horizontal throw added to the design's velocity, m/s. */
  throwHorizontal: 5,
  /** Largest vertical throw (up or down) added to the design's velocity, m/s. */
  throwVertical: 2,
} as const;

export function isFreeQuantity(name: string): name is FreeQuantity {
  return (FREE_QUANTITIES as readonly string[]).includes(name);
}

/** How a group of variables is kept in range. */
type Shape = 'disk' | 'interval' | 'angle';

interface VariableGroup {
  quantity: Exclude<FreeQuantity, 'wind-seed'>;
  /** Offset of the group's first variable in u. */
  offset: number;
  shapes: Shape[];
}

/** The rotation by the rotation vector r (radians, world frame). */
function rotationQuat(r: Vec3): Quat {
  const angle = Math.hypot(r[0], r[1], r[2]);
  if (angle === 0) return [0, 0, 0, 1];
  const s = Math.sin(angle / 2) / angle;
  return [r[0] * s, r[1] * s, r[2] * s, Math.cos(angle / 2)];
}

/** (x, z) turned by ψ about +y: the heading atan2(x, z) grows by ψ. */
export function turnAboutVertical(x: number, z: number, psi: number): [number, number] {
  const c = Math.cos(psi);
  const s = Math.sin(psi);
  return [x * c + z * s, -x * s + z * c];
}

/** The normalised variables of the chosen free quantities and the starts they give. */
export class StartSpace {
  readonly groups: VariableGroup[] = [];
  /** Number of continuous variables. */
  readonly size: number;
  readonly seedFree: boolean;

  constructor(
    readonly base: InitialState,
    free: readonly FreeQuantity[],
  ) {
    let offset = 0;
    const add = (quantity: VariableGroup['quantity'], shapes: Shape[]) => {
      this.groups.push({ quantity, offset, shapes });
      offset += shapes.length;
    };
    // Disk pairs are listed as two 'disk' entries (the pair is projected together).
    if (free.includes('tilt')) add('tilt', ['disk', 'disk', 'angle']);
    if (free.includes('spin')) add('spin', ['interval', 'interval', 'interval']);
    if (free.includes('throw')) add('throw', ['disk', 'interval', 'disk']);
    this.size = offset;
    this.seedFree = free.includes('wind-seed');
  }

  private group(quantity: VariableGroup['quantity']): VariableGroup | undefined {
    return this.groups.find((g) => g.quantity === quantity);
  }

  /** u made feasible: disks projected radially, intervals clamped, the yaw wrapped. */
  project(u: Float64Array): Float64Array {
    const out = u.slice();
    for (const g of this.groups) {
      const disk = g.shapes.flatMap((s, i) => (s === 'disk' ? [g.offset + i] : []));
      if (disk.length === 2) {
        const r = Math.hypot(out[disk[0]], out[disk[1]]);
        if (r > 1) {
          out[disk[0]] /= r;
          out[disk[1]] /= r;
        }
      }
      g.shapes.forEach((s, i) => {
        const k = g.offset + i;
        if (s === 'interval') out[k] = Math.min(1, Math.max(-1, out[k]));
        if (s === 'angle') out[k] = out[k] - 2 * Math.floor((out[k] + 1) / 2);
      });
    }
    return out;
  }

  /** A uniform draw from the free space scaled by `spread` ∈ (0, 1] (disks by area). */
  sample(next: () => number, spread: number): Float64Array {
    const u = new Float64Array(this.size);
    for (const g of this.groups) {
      const r = spread * Math.sqrt(next());
      const phi = 2 * Math.PI * next();
      g.shapes.forEach((s, i) => {
        const k = g.offset + i;
        if (s === 'interval') u[k] = spread * (2 * next() - 1);
        // The heading is free whatever the spread: turning a start costs nothing.
        if (s === 'angle') u[k] = 2 * next() - 1;
      });
      const disk = g.shapes.flatMap((s, i) => (s === 'disk' ? [g.offset + i] : []));
      if (disk.length === 2) {
        u[disk[0]] = r * Math.cos(phi);
        u[disk[1]] = r * Math.sin(phi);
      }
    }
    return u;
  }

  /** The start that u gives (the release point and the fixed quantities as the design's). */
  initial(u: ArrayLike<number>): InitialState {
    const start = structuredClone(this.base);
    const tilt = this.group('tilt');
    if (tilt) {
      const k = tilt.offset;
      const scale = (FREE_RANGES.tiltDegrees * Math.PI) / 180;
      const tilted = multiply(
        rotationQuat([scale * u[k], 0, scale * u[k + 1]]),
        this.base.orientation,
      );
      const q = multiply(rotationQuat([0, Math.PI * u[k + 2], 0]), tilted);
      start.orientation = normalisedOrNull(q) ?? this.base.orientation;
    }
    const spin = this.group('spin');
    if (spin) {
      start.angularVelocity = this.base.angularVelocity.map(
        (w, i) => w + FREE_RANGES.spin * u[spin.offset + i],
      ) as Vec3;
    }
    const thrown = this.group('throw');
    if (thrown) {
      const k = thrown.offset;
      const [vx, vy, vz] = this.base.velocity;
      start.velocity = [
        vx + FREE_RANGES.throwHorizontal * u[k],
        vy + FREE_RANGES.throwVertical * u[k + 1],
        vz + FREE_RANGES.throwHorizontal * u[k + 2],
      ];
    }
    return start;
  }

  /**
   * u with the start turned by ψ about the vertical through the release point: the heading
   * (where the tilt is free) and the horizontal velocity (where the throw is). Where both are
   * free, the wind is zero, the gusts off and gravity vertical, the fall turns with it
   * exactly, so its landing turns by ψ about the release point.
   */
  turned(u: Float64Array, psi: number): Float64Array {
    const out = u.slice();
    const tilt = this.group('tilt');
    if (tilt) out[tilt.offset + 2] += psi / Math.PI;
    const thrown = this.group('throw');
    if (thrown) {
      const k = thrown.offset;
      const [bx, , bz] = this.base.velocity;
      const h = FREE_RANGES.throwHorizontal;
      const [x, z] = turnAboutVertical(bx + h * u[k], bz + h * u[k + 2], psi);
      out[k] = (x - bx) / h;
      out[k + 2] = (z - bz) / h;
    }
    return this.project(out);
  }

  /** Finite-difference steps per variable (normalised units). */
  steps(): Float64Array {
    return new Float64Array(this.size).fill(1e-4);
  }
}

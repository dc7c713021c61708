// The trajectory of formats.md (a simulated fall, frame by frame): its types, its frames
// unpacked from the core's flat layout, and its JSON and CSV forms.
import { jsonNumber, writeJson } from './json-writer.js';
import type { Quat, Vec3 } from './types.js';

/** Why a run ended: its duration, ground contact (sim.contact "stop"), a non-finite or too
 *  fast state, or at rest after settling (sim.contact "settle"). */
export type TrajectoryEnd = 'duration' | 'ground' | 'diverged' | 'rest';

export interface Frame {
  /** s. */
  t: number;
  /** World frame, m. */
  position: Vec3;
  /** Body → world, [x, y, z, w]. */
  orientation: Quat;
  /** World frame, m/s. */
  velocity: Vec3;
  /** Body frame, rad/s. */
  angularVelocity: Vec3;
  /** d, body frame (the direction in which the air streams past the body). */
  windDirection: Vec3;
  /** Aerodynamic force, world frame, N. */
  force: Vec3;
  /** Aerodynamic torque about the centre of mass, body frame, N·m. */
  torque: Vec3;
}

export interface Trajectory {
  format: 'hedgehog-trajectory';
  version: 1;
  fps: number;
  end: TrajectoryEnd;
  frames: Frame[];
}

/** Doubles per frame in the core's packed output. */
export const FRAME_STRIDE = 23;

/** Where each quantity of a frame starts in the packed layout (and the CSV's columns). */
export const FRAME_OFFSETS = Object.freeze({
  t: 0,
  position: 1,
  orientation: 4,
  velocity: 8,
  angularVelocity: 11,
  windDirection: 14,
  force: 17,
  torque: 20,
} as const);

/** The CSV header: one column per double of the packed layout, in its order. */
export const TRAJECTORY_CSV_HEADER =
  't,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz';

/**
 * Frames from the core's packed layout, 23 doubles per frame: t, px py pz, qx qy qz qw,
 * vx vy vz, wx wy wz, dx dy dz, fx fy fz, tx ty tz. Throws RangeError if `flat` holds
 * fewer than `count` frames.
 */
export function framesFromFlat(flat: Float64Array, count: number): Frame[] {
  if (!Number.isInteger(count) || count < 0 || count * FRAME_STRIDE > flat.length) {
    throw new RangeError(
      `framesFromFlat: ${count} frames need ${count * FRAME_STRIDE} doubles, got ${flat.length}`,
    );
  }
  const frames: Frame[] = new Array<Frame>(count);
  for (let i = 0; i < count; i++) {
    const o = i * FRAME_STRIDE;
    const v3 = (at: number): Vec3 => [flat[o + at], flat[o + at + 1], flat[o + at + 2]];
    const q = o + FRAME_OFFSETS.orientation;
    frames[i] = {
      t: flat[o + FRAME_OFFSETS.t],
      position: v3(FRAME_OFFSETS.position),
      orientation: [flat[q], flat[q + 1], flat[q + 2], flat[q + 3]],
      velocity: v3(FRAME_OFFSETS.velocity),
      angularVelocity: v3(FRAME_OFFSETS.angularVelocity),
      windDirection: v3(FRAME_OFFSETS.windDirection),
      force: v3(FRAME_OFFSETS.force),
      torque: v3(FRAME_OFFSETS.torque),
    };
  }
  return frames;
}

/** The packed layout of framesFromFlat, for frames made in TypeScript. */
export function framesToFlat(frames: readonly Frame[]): Float64Array {
  const flat = new Float64Array(frames.length * FRAME_STRIDE);
  frames.forEach((frame, i) => flat.set(frameValues(frame), i * FRAME_STRIDE));
  return flat;
}

/** One frame's 23 numbers in the packed (and CSV) order. */
function frameValues(f: Frame): number[] {
  return [
    f.t,
    ...f.position,
    ...f.orientation,
    ...f.velocity,
    ...f.angularVelocity,
    ...f.windDirection,
    ...f.force,
    ...f.torque,
  ];
}

/**
 * CSV: the header row, then one row per frame, numbers in their shortest round-trip form
 * (non-finite values of a diverged run as NaN, Infinity, -Infinity). Ends with a newline.
 */
export function trajectoryToCsv(trajectory: Trajectory): string {
  const lines = [TRAJECTORY_CSV_HEADER];
  for (const frame of trajectory.frames) {
    lines.push(frameValues(frame).map(csvNumber).join(','));
  }
  return lines.join('\n') + '\n';
}

function csvNumber(n: number): string {
  return Number.isFinite(n) ? jsonNumber(n) : String(n);
}

/**
 * JSON, one frame per line. JSON holds no NaN or Infinity: such values (in the last
 * frame of a diverged run) are written as null, as JSON.stringify would. Ends with a newline.
 */
export function trajectoryToJson(trajectory: Trajectory): string {
  return writeJson(trajectory, { width: Infinity }) + '\n';
}

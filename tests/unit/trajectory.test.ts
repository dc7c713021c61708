// Trajectories: frames unpacked from the core's 23-doubles-per-frame layout, and the CSV and
// JSON forms of formats.md (header, full-precision numbers).
import { describe, expect, it } from 'vitest';

import {
  FRAME_STRIDE,
  framesFromFlat,
  framesToFlat,
  type Trajectory,
  TRAJECTORY_CSV_HEADER,
  trajectoryToCsv,
  trajectoryToJson,
} from '../../web/design/trajectory.js';

/** Two frames whose doubles are 0, 1, 2, … 45 in packed order. */
const counting = () => Float64Array.from({ length: 2 * FRAME_STRIDE }, (_, i) => i);

function trajectory(): Trajectory {
  const flat = counting();
  flat.set([1 / 3, 0.1 + 0.2, -0, 1e-7, 12345.678, -2.5e-300], FRAME_STRIDE);
  return {
    format: 'hedgehog-trajectory',
    version: 1,
    fps: 60,
    end: 'ground',
    frames: framesFromFlat(flat, 2),
  };
}

describe('framesFromFlat', () => {
  it('unpacks t, position, orientation, velocity, angular velocity, d, force, torque', () => {
    const [first, second] = framesFromFlat(counting(), 2);
    expect(first).toEqual({
      t: 0,
      position: [1, 2, 3],
      orientation: [4, 5, 6, 7],
      velocity: [8, 9, 10],
      angularVelocity: [11, 12, 13],
      windDirection: [14, 15, 16],
      force: [17, 18, 19],
      torque: [20, 21, 22],
    });
    expect(second.t).toBe(23);
    expect(second.torque).toEqual([43, 44, 45]);
  });

  it('reads only `count` frames and refuses a buffer too short', () => {
    expect(framesFromFlat(counting(), 1)).toHaveLength(1);
    expect(framesFromFlat(new Float64Array(0), 0)).toEqual([]);
    expect(() => framesFromFlat(counting(), 3)).toThrow(RangeError);
  });

  it('is undone by framesToFlat', () => {
    expect(framesToFlat(framesFromFlat(counting(), 2))).toEqual(counting());
  });
});

describe('trajectoryToCsv', () => {
  it('writes the header of formats.md and one full-precision row per frame', () => {
    const lines = trajectoryToCsv(trajectory()).split('\n');
    expect(lines[0]).toBe('t,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz');
    expect(TRAJECTORY_CSV_HEADER.split(',')).toHaveLength(FRAME_STRIDE);
    expect(lines[1]).toBe('0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22');
    expect(lines[2]).toBe(
      '0.3333333333333333,0.30000000000000004,-0,1e-7,12345.678,-2.5e-300,' +
        '29,30,31,32,33,34,35,36,37,38,39,40,41,42,43,44,45',
    );
    expect(lines).toHaveLength(4);
    expect(lines[3]).toBe('');
  });

  it('reads back every number exactly', () => {
    const t = trajectory();
    const rows = trajectoryToCsv(t)
      .trim()
      .split('\n')
      .slice(1)
      .map((line) => line.split(',').map(Number));
    expect(Float64Array.from(rows.flat())).toEqual(framesToFlat(t.frames));
  });

  it('writes non-finite values of a diverged run as NaN and Infinity', () => {
    const flat = new Float64Array(FRAME_STRIDE);
    flat[1] = NaN;
    flat[2] = -Infinity;
    const t: Trajectory = {
      format: 'hedgehog-trajectory',
      version: 1,
      fps: 60,
      end: 'diverged',
      frames: framesFromFlat(flat, 1),
    };
    expect(trajectoryToCsv(t).split('\n')[1].startsWith('0,NaN,-Infinity,0,')).toBe(true);
  });
});

describe('trajectoryToJson', () => {
  it('reads back as the trajectory, one frame per line', () => {
    const t = trajectory();
    const text = trajectoryToJson(t);
    expect(JSON.parse(text)).toEqual(t);
    const frameLines = text.split('\n').filter((line) => line.trimStart().startsWith('{ "t": '));
    expect(frameLines).toHaveLength(2);
    expect(frameLines[0]).toBe(
      '    { "t": 0, "position": [1, 2, 3], "orientation": [4, 5, 6, 7], "velocity": [8, 9, 10], ' +
        '"angularVelocity": [11, 12, 13], "windDirection": [14, 15, 16], "force": [17, 18, 19], ' +
        '"torque": [20, 21, 22] },',
    );
    expect(text.startsWith('{\n  "format": "hedgehog-trajectory",\n  "version": 1,\n')).toBe(true);
  });
});

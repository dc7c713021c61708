// The one frame layout (web/design/trajectory.ts FRAME_FIELDS): the C header the core is built
// with is the one generated from it, its offsets follow its columns, and the CSV header and the
// packed frames are counted from it.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

import { packageRoot } from '../../web/core/load-node.js';
import type { Frame } from '../../web/design/trajectory.js';
import {
  FRAME_FIELDS,
  FRAME_OFFSETS,
  FRAME_STRIDE,
  framesFromFlat,
  framesToFlat,
  renderFrameHeader,
  TRAJECTORY_CSV_HEADER,
} from '../../web/design/trajectory.js';

describe('the frame layout', () => {
  it('the generated C header is the one the core is built with', () => {
    const header = readFileSync(
      join(packageRoot(), 'wasm-core', 'src', 'sim', 'frame_layout.h'),
      'utf8',
    );
    expect(header).toBe(renderFrameHeader());
    expect(header).toContain('HH_FRAME_ANGULAR_VELOCITY = 11,');
    expect(header).toContain('HH_FRAME_VALUES = 23');
  });

  it('holds every quantity of a frame once, its offsets following the columns', () => {
    const frame: Frame = framesFromFlat(new Float64Array(FRAME_STRIDE), 1)[0];
    expect(FRAME_FIELDS.map((f) => f.key).sort()).toEqual(Object.keys(frame).sort());
    let at = 0;
    for (const f of FRAME_FIELDS) {
      expect(FRAME_OFFSETS[f.key], f.key).toBe(at);
      const value = frame[f.key];
      expect(typeof value === 'number' ? 1 : value.length, f.key).toBe(f.columns.length);
      at += f.columns.length;
    }
    expect(FRAME_STRIDE).toBe(at);
  });

  it('gives formats.md’s CSV header, and packs each quantity at its columns', () => {
    expect(TRAJECTORY_CSV_HEADER).toBe(
      't,px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,dx,dy,dz,fx,fy,fz,tx,ty,tz',
    );
    const counting = Float64Array.from({ length: FRAME_STRIDE }, (_, i) => i + 0.5);
    const [frame] = framesFromFlat(counting, 1);
    const columns = TRAJECTORY_CSV_HEADER.split(',');
    for (const f of FRAME_FIELDS) {
      const at = columns.indexOf(f.columns[0]);
      expect([frame[f.key]].flat(), f.key).toEqual(
        Array.from(counting.subarray(at, at + f.columns.length)),
      );
    }
    expect(framesToFlat([frame])).toEqual(counting);
  });
});

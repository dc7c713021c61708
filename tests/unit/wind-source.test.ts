// The preview's wind at the body (web/preview/wind-indicator.ts designWind): steady without
// gusts; with gusts, model.md's w(t, x) at each frame's time and centre of mass, so that the
// indicator changes over the playback, and the air's path ∫|w| dt for the streaks' drift.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { windField } from '../../web/design/gust.js';
import { FRAME_STRIDE } from '../../web/design/trajectory.js';
import type { Air } from '../../web/design/types.js';
import { designWind } from '../../web/preview/wind-indicator.js';
import type { PackedTrajectory } from '../../web/design/view-model.js';

/** A fall at 60 fps straight down from 3 m at 1 m/s. */
function fall(n: number): PackedTrajectory {
  const frames = new Float64Array(n * FRAME_STRIDE);
  for (let i = 0; i < n; i++) {
    frames[i * FRAME_STRIDE] = i / 60;
    frames[i * FRAME_STRIDE + 2] = 3 - i / 60;
  }
  return { frames, frameCount: n, fps: 60, end: 'duration' } as unknown as PackedTrajectory;
}

const air = (sigma: [number, number]): Pick<Air, 'wind' | 'gust'> => ({
  wind: [1.5, 0, 0.5],
  gust: { seed: 3, intensity: sigma, band: [0.05, 2] },
});

describe('the wind at the body in the preview', () => {
  it('is the steady wind without gusts, its path |w|·t', () => {
    const t = fall(120);
    const source = designWind(air([0, 0]), 0);
    expect(source.at(t, 90, new THREE.Vector3()).toArray()).toEqual([1.5, 0, 0.5]);
    expect(source.travelled(t, 60)).toBeCloseTo(Math.hypot(1.5, 0.5), 12);
  });

  it('follows the gusts frame by frame, as model.md defines them', () => {
    const t = fall(180);
    const source = designWind(air([0.8, 0.3]), 2);
    const field = windField(air([0.8, 0.3]), 2);
    const w = [0, 0, 0];
    const speeds: number[] = [];
    for (const i of [0, 45, 90, 179]) {
      const o = i * FRAME_STRIDE;
      field.at(t.frames[o], t.frames.subarray(o + 1, o + 4), w);
      const got = source.at(t, i, new THREE.Vector3());
      for (let a = 0; a < 3; a++) expect(got.getComponent(a)).toBeCloseTo(w[a], 12);
      speeds.push(got.length());
    }
    expect(Math.max(...speeds) - Math.min(...speeds)).toBeGreaterThan(0.05);
    // The air's path grows with every frame (a trapezoid sum of |w|).
    expect(source.travelled(t, 0)).toBe(0);
    expect(source.travelled(t, 100)).toBeGreaterThan(source.travelled(t, 50));
  });
});

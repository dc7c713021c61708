// Motion statistics (web/design/stats.ts) on synthetic falls whose answers are known in
// closed form: a straight drop, a sinusoidal side-to-side swing, a constant spin about the
// vertical, a steady tumble about a horizontal body axis.
import { describe, expect, it } from 'vitest';

import { motionStats, REGIME_RULE, SWING_DEAD_BAND, swingsOf } from '../../web/design/stats.js';
import type { Frame, Trajectory, TrajectoryEnd } from '../../web/design/trajectory.js';
import type { Quat, Vec3 } from '../../web/design/types.js';
import { multiplyQuaternions as multiply } from '../../web/design/orientation.js';

interface State {
  position: Vec3;
  orientation?: Quat;
  velocity: Vec3;
  angularVelocity?: Vec3;
}

const FPS = 60;

/** Frames at 60 fps from t = 0 to `duration` (a whole number of frames) from a closed form. */
function fall(
  duration: number,
  at: (t: number) => State,
  end: TrajectoryEnd = 'ground',
): Trajectory {
  const count = Math.round(duration * FPS) + 1;
  const frames: Frame[] = [];
  for (let i = 0; i < count; i++) {
    const t = i / FPS;
    const s = at(t);
    frames.push({
      t,
      position: s.position,
      orientation: s.orientation ?? [0, 0, 0, 1],
      velocity: s.velocity,
      angularVelocity: s.angularVelocity ?? [0, 0, 0],
      windDirection: [0, 1, 0],
      force: [0, 0, 0],
      torque: [0, 0, 0],
    });
  }
  return { format: 'hedgehog-trajectory', version: 1, fps: FPS, end, frames };
}

/** Rotation by `angle` about a unit axis, [x, y, z, w]. */
function about(axis: Vec3, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

const DEG = Math.PI / 180;

describe('a straight drop', () => {
  // 3 m at a constant 1.2 m/s: lands at t = 2.5 s below its start.
  const drop = fall(2.5, (t) => ({ position: [0.4, 3 - 1.2 * t, -0.7], velocity: [0, -1.2, 0] }));

  it('descends at its speed and goes nowhere sideways', () => {
    const s = motionStats(drop);
    expect(s.end).toBe('ground');
    expect(s.duration).toBeCloseTo(2.5, 12);
    expect(s.drop).toBeCloseTo(3, 12);
    expect(s.descent_speed).toBeCloseTo(1.2, 12);
    expect(s.lateral_max).toBe(0);
    expect(s.lateral_path).toBe(0);
    expect(s.swings).toBe(0);
    expect(s.tilt_max).toBe(0);
    expect(s.spin_rate).toBe(0);
    expect(s.turns).toBe(0);
    expect(s.landing).toEqual({ x: 0.4, z: -0.7, t: 2.5 });
    expect(s.regime).toBe('steady');
  });

  it('a free fall: drop ½gT², descent speed ½gT', () => {
    const g = 9.81;
    const T = 0.75;
    const s = motionStats(
      fall(T, (t) => ({ position: [0, 5 - 0.5 * g * t * t, 0], velocity: [0, -g * t, 0] })),
    );
    expect(s.drop).toBeCloseTo(0.5 * g * T * T, 12);
    expect(s.descent_speed).toBeCloseTo(0.5 * g * T, 12);
  });

  it('numerical jitter in the horizontal velocity is not counted as swings', () => {
    // ±0.1 mm/s, changing sign every frame: 150 sign changes without the dead band.
    const jitter = 1e-4;
    expect(jitter).toBeLessThan(SWING_DEAD_BAND.absolute);
    const s = motionStats(
      fall(2.5, (t) => {
        const v = Math.round(t * FPS) % 2 === 0 ? jitter : -jitter;
        return { position: [0, 3 - 1.2 * t, 0], velocity: [v, -1.2, v / 2] };
      }),
    );
    expect(s.swings).toBe(0);
    expect(s.regime).toBe('steady');
  });

  it('still falling at the end: no landing', () => {
    const s = motionStats(
      fall(1, (t) => ({ position: [0, 3 - t, 0], velocity: [0, -1, 0] }), 'duration'),
    );
    expect(s.landing).toBeNull();
  });

  it('a diverged run: its non-finite last frame is left out, and the regime is chaotic', () => {
    const run = fall(1, (t) => ({ position: [0, 3 - t, 0], velocity: [0, -1, 0] }), 'diverged');
    run.frames[run.frames.length - 1].position = [NaN, NaN, NaN];
    const s = motionStats(run);
    expect(s.duration).toBeCloseTo(1 - 1 / FPS, 12);
    expect(s.drop).toBeCloseTo(1 - 1 / FPS, 12);
    expect(s.landing).toBeNull();
    expect(s.regime).toBe('chaotic');
  });
});

describe('a sinusoidal side-to-side swing', () => {
  // x = A sin(2πft), rocking about the body's (and world's) z axis by θ₀ sin(2πft), falling
  // at 0.8 m/s for 3 s: v_x = 2πfA cos(2πft) changes sign at t = 0.25, 0.75, …, 2.75 s — six
  // times after 0.2 s; the path goes 4A per period.
  const A = 0.2;
  const f = 1;
  const tilt0 = 30 * DEG;
  const w = 2 * Math.PI * f;
  const swing = (drift: number) =>
    fall(3, (t) => ({
      position: [A * Math.sin(w * t), 3 - 0.8 * t, drift * t],
      orientation: about([0, 0, 1], tilt0 * Math.sin(w * t)),
      velocity: [A * w * Math.cos(w * t), -0.8, drift],
      angularVelocity: [0, 0, tilt0 * w * Math.cos(w * t)],
    }));

  it('counts its swings, amplitude, path and tilt', () => {
    const s = motionStats(swing(0));
    expect(s.swings).toBe(6);
    expect(s.lateral_max).toBeCloseTo(A, 12);
    expect(s.lateral_path).toBeCloseTo(3 * 4 * A, 9);
    expect(s.tilt_max).toBeCloseTo(30, 9);
    // Rocking back and forth: no net turn (θ(3) = θ(0) = 0).
    expect(s.turns).toBeLessThan(1e-3);
    expect(s.spin_rate).toBeLessThan(1e-12);
    expect(s.regime).toBe('flutter');
  });

  it('a swing’s size is its velocity amplitude 2πfA (half-swing peaks)', () => {
    const { count, amplitude } = swingsOf(swing(0).frames, 0.2);
    expect(count).toBe(6);
    expect(amplitude).toBeCloseTo(A * w, 12);
  });

  it('a throw that dies away is not a swing: a decaying push and a small wobble are steady', () => {
    // 1 m/s sideways decaying with τ = 0.3 s, and a 15 mm wobble at 1 Hz (94 mm/s, 3% of the
    // 3 m/s descent). The spread of v_x is mostly the throw's — √2 σ is over 5% of the
    // descent — but the completed half-swings are the wobble's.
    const a = 0.015;
    const throwV = (t: number) => Math.exp(-t / 0.3);
    const run = fall(3, (t) => ({
      position: [0.3 * (1 - throwV(t)) + a * Math.sin(w * t), 10 - 3 * t, 0],
      velocity: [throwV(t) + a * w * Math.cos(w * t), -3, 0],
    }));
    const vx = run.frames.filter((f) => f.t >= 0.2).map((f) => f.velocity[0]);
    const mean = vx.reduce((sum, v) => sum + v, 0) / vx.length;
    const sigma = Math.sqrt(vx.reduce((sum, v) => sum + (v - mean) ** 2, 0) / vx.length);
    expect((Math.SQRT2 * sigma) / 3).toBeGreaterThan(REGIME_RULE.swingStrength);
    const s = motionStats(run);
    expect(s.swings).toBeGreaterThanOrEqual(4);
    expect(s.regime).toBe('steady');
  });

  it('a steady drift across the swing leaves the count (principal axis of the variation)', () => {
    // 0.3 m/s along z: bigger than the mean of v_x, but the swing is along x.
    const s = motionStats(swing(0.3));
    expect(s.swings).toBe(6);
    expect(s.regime).toBe('flutter');
  });

  it('a wobble too small to see is steady, though its sign changes count', () => {
    // 4 mm at 1 Hz while falling at 3 m/s: 25 mm/s sideways, a slope under 1%.
    const a = 0.004;
    const s = motionStats(
      fall(3, (t) => ({
        position: [a * Math.sin(w * t), 10 - 3 * t, 0],
        velocity: [a * w * Math.cos(w * t), -3, 0],
      })),
    );
    expect(a * w).toBeGreaterThan(SWING_DEAD_BAND.absolute);
    expect((a * w) / 3).toBeLessThan(REGIME_RULE.swingStrength);
    expect(s.swings).toBe(6);
    expect(s.regime).toBe('steady');
  });
});

describe('a constant spin about the vertical', () => {
  // Tilted by α about x, turning about the world's y at Ω: q(t) = rot_y(Ωt) ⊗ rot_x(α); in
  // the body frame ω = Ω (0, cos α, −sin α), constant.
  const alpha = 20 * DEG;
  const rev = 15;
  const spin = (sense: number) => {
    const omega = sense * 2 * Math.PI * rev;
    return fall(2.5, (t) => ({
      position: [0, 3 - 1.2 * t, 0],
      orientation: multiply(about([0, 1, 0], omega * t), about([1, 0, 0], alpha)),
      velocity: [0, -1.2, 0],
      angularVelocity: [0, omega * Math.cos(alpha), -omega * Math.sin(alpha)],
    }));
  };

  it('spins at Ω/2π rev/s (ω taken to the world frame), tilted by α, and autorotates', () => {
    for (const sense of [1, -1]) {
      const s = motionStats(spin(sense));
      expect(s.spin_rate).toBeCloseTo(rev, 9);
      expect(s.tilt_max).toBeCloseTo(20, 9);
      // Net turn about the body's y axis, which turned most: Ω cos α T / 2π.
      expect(s.turns).toBeCloseTo(rev * Math.cos(alpha) * 2.5, 9);
      expect(s.swings).toBe(0);
      expect(s.regime).toBe('autorotate');
    }
  });
});

describe('a steady tumble about the body x axis', () => {
  // Turning end over end at 0.75 rev/s for 3 s while drifting 0.3 m/s sideways: 2.25 turns;
  // upside down at t = 2/3 s (frame 40).
  const tumble = (sense: number) => {
    const omega = sense * 2 * Math.PI * 0.75;
    return fall(3, (t) => ({
      position: [0.3 * t, 3 - t, 0],
      orientation: about([1, 0, 0], omega * t),
      velocity: [0.3, -1, 0],
      angularVelocity: [omega, 0, 0],
    }));
  };

  it('counts its turns about the horizontal axis and tumbles', () => {
    for (const sense of [1, -1]) {
      const s = motionStats(tumble(sense));
      expect(s.turns).toBeCloseTo(2.25, 9);
      expect(s.tilt_max).toBeCloseTo(180, 6);
      expect(s.spin_rate).toBeLessThan(1e-12);
      expect(s.lateral_max).toBeCloseTo(0.9, 12);
      expect(s.lateral_path).toBeCloseTo(0.9, 9);
      expect(s.regime).toBe('tumble');
    }
  });

  it('less than a turn is not a tumble: turned over without swinging is chaotic', () => {
    // 0.3 rev/s for 3 s: 0.9 turns, past upside down.
    const s = motionStats(
      fall(3, (t) => ({
        position: [0, 3 - t, 0],
        orientation: about([1, 0, 0], 2 * Math.PI * 0.3 * t),
        velocity: [0, -1, 0],
        angularVelocity: [2 * Math.PI * 0.3, 0, 0],
      })),
    );
    expect(s.turns).toBeCloseTo(0.9, 9);
    expect(s.regime).toBe('chaotic');
  });
});

describe('the start', () => {
  it("lateral_max is measured from the design's start where given", () => {
    const drop = fall(1, (t) => ({ position: [0.3, 3 - t, 0.4], velocity: [0, -1, 0] }));
    expect(motionStats(drop).lateral_max).toBe(0);
    const design = {
      initial: {
        position: [0, 3, 0],
        orientation: [0, 0, 0, 1],
        velocity: [0, 0, 0],
        angularVelocity: [0, 0, 0],
      },
    } as const;
    // eslint-disable-next-line @typescript-eslint/no-explicit-any -- a minimal design
    expect(motionStats(drop, design as any).lateral_max).toBeCloseTo(0.5, 12);
  });
});

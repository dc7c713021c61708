// Motion statistics of a fall (formats.md "Motion statistics"): a handful of numbers that say
// how a trajectory looks — how fast it descends, how far it travels sideways, whether it
// swings, tilts, spins or tumbles — and one word for its regime. One pure function serves
// `hedgehog stats`, `hedgehog ensemble` and the editor's readout. docs/stats.md gives every
// definition and the reasons for the regime rule's thresholds.
import type { Frame, Trajectory, TrajectoryEnd } from './trajectory.js';
import { flowNumbers } from './flow-regime.js';
import type { Design, Quat, Vec3 } from './types.js';

/** What the flow numbers need of a design (flow-regime.ts). */
export interface FlowKeys {
  body: Pick<Design['body'], 'mass' | 'inertia'>;
  air: Pick<Design['air'], 'density'>;
}

export type Regime = 'steady' | 'flutter' | 'tumble' | 'autorotate' | 'chaotic';

export interface Landing {
  /** World frame, m. */
  x: number;
  z: number;
  /** s, the trajectory's time of ground contact. */
  t: number;
}

/** The keys of formats.md, in its order and with its names. */
export interface MotionStats {
  end: TrajectoryEnd;
  /** s, last frame's time minus the first's. */
  duration: number;
  /** m, start height minus end height. */
  drop: number;
  /** m/s, drop / duration (0 for a zero duration). */
  descent_speed: number;
  /** m, largest horizontal distance from the start's vertical. */
  lateral_max: number;
  /** m, horizontal distance travelled (sum over frames). */
  lateral_path: number;
  /** Sign changes of the horizontal velocity along its principal axis, after the first 0.2 s. */
  swings: number;
  /** Degrees, largest angle between the body's y axis and the world's. */
  tilt_max: number;
  /** rev/s, time mean of |ω · ŷ_world| over the last half. */
  spin_rate: number;
  /** Net rotation about the body axis that turned most, in turns (≥ 0). */
  turns: number;
  landing: Landing | null;
  regime: Regime;
  /** U L / ν with U the mean speed along the path (flow-regime.ts); null without a body. */
  reynolds: number | null;
  /** I* = I_min / (ρ_f L⁵) (flow-regime.ts); null without a body. */
  inertia_ratio: number | null;
  /** Where Re or I* leave the range the laws were checked over; null inside it. */
  model_note: string | null;
}

/** Swings are counted after this settling time (formats.md), s. */
export const SWING_START = 0.2;

/**
 * The swing counter's dead band: a sign change counts only once the velocity along the
 * principal axis has gone past ±ε, ε = max(absolute, relative × its largest |value|), so that
 * numerical jitter around zero (and ripples on a near-zero velocity) is not counted.
 */
export const SWING_DEAD_BAND = { absolute: 0.005, relative: 0.05 } as const;

/** Thresholds of the regime rule (docs/stats.md "Regime"). */
export const REGIME_RULE = {
  /** tumble: at least this many net turns about one body axis … */
  tumbleTurns: 1,
  /** … that stays near horizontal: time mean of |vertical component| at most this (30°). */
  horizontalAxis: 0.5,
  /** autorotate: spin_rate at least this, rev/s … */
  spinRate: 1,
  /** … in one sense: |net| / total vertical rotation over the last half at least this … */
  spinSteadiness: 0.8,
  /** … with the tilt over the last half at most this, degrees. */
  spinTilt: 60,
  /** flutter: at least this many swings, each swing's velocity amplitude at least this
   *  fraction of the descent speed (a zigzag of ≈ 3°; below it the path looks straight) … */
  flutterSwings: 2,
  swingStrength: 0.05,
  /** … and the body never turned past this tilt, degrees (past it, it turns over). */
  flutterTilt: 90,
  // steady: no flutter-sized swings, never turned over (tilt under flutterTilt) and no fast
  // spin (spin_rate under spinRate): falling flat, edge-on or in a steady glide, at most
  // wobbling or turning slowly.
} as const;

const TWO_PI = 2 * Math.PI;
const DEGREES = 180 / Math.PI;

/**
 * Row 1 of the rotation matrix of q (body → world): the world-vertical component of a body
 * vector v is row · v. Normalises q, so a slightly non-unit quaternion is harmless.
 */
export function verticalRow(q: Quat): Vec3 {
  const [x, y, z, w] = q;
  const s = 2 / (x * x + y * y + z * z + w * w);
  return [s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)];
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function isFiniteFrame(f: Frame): boolean {
  return [f.t, ...f.position, ...f.orientation, ...f.velocity, ...f.angularVelocity].every(
    Number.isFinite,
  );
}

/** Trapezoid weights of samples at times ts (their sum is the time span). */
function trapezoidWeights(ts: readonly number[]): number[] {
  const w = new Array<number>(ts.length).fill(0);
  for (let i = 1; i < ts.length; i++) {
    const h = (ts[i] - ts[i - 1]) / 2;
    w[i - 1] += h;
    w[i] += h;
  }
  return w;
}

/** Time mean of values at times ts (the plain value for a single sample, 0 for none). */
function timeMean(ts: readonly number[], values: readonly number[]): number {
  if (values.length === 0) return 0;
  const w = trapezoidWeights(ts);
  const span = ts[ts.length - 1] - ts[0];
  if (!(span > 0)) return values[0];
  return values.reduce((sum, v, i) => sum + w[i] * v, 0) / span;
}

/** The swings of a fall: their count and the size of a swing. */
export interface Swings {
  /** Sign changes of the velocity along the principal axis (the `swings` key). */
  count: number;
  /**
   * Median over the complete half-swings (from one counted sign change to the next) of the
   * largest |velocity| along the axis, m/s: a sinusoid's velocity amplitude; 0 with fewer
   * than two sign changes. A throw that decays before the first reversal does not count.
   */
  amplitude: number;
}

function medianOf(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const n = sorted.length;
  if (n === 0) return 0;
  return n % 2 === 1 ? sorted[(n - 1) / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

/**
 * Sign changes of the horizontal velocity along its principal axis, from `startTime` on.
 * The axis is the major eigenvector of the covariance (about the mean) of the horizontal
 * velocities, so it follows the oscillation even under a steady drift across it; the sign
 * changes are those of the velocity itself along the axis (a drift along it that the swing
 * never reverses is not a swing), counted with the dead band's hysteresis.
 */
export function swingsOf(frames: readonly Frame[], startTime: number): Swings {
  const vs = frames.filter((f) => f.t >= startTime).map((f) => [f.velocity[0], f.velocity[2]]);
  if (vs.length < 2) return { count: 0, amplitude: 0 };
  const n = vs.length;
  const mx = vs.reduce((s, v) => s + v[0], 0) / n;
  const mz = vs.reduce((s, v) => s + v[1], 0) / n;
  let cxx = 0;
  let cxz = 0;
  let czz = 0;
  for (const [vx, vz] of vs) {
    cxx += (vx - mx) ** 2;
    cxz += (vx - mx) * (vz - mz);
    czz += (vz - mz) ** 2;
  }
  // The major axis of a symmetric 2×2 matrix is at angle ½ atan2(2 c_xz, c_xx − c_zz).
  const angle = 0.5 * Math.atan2(2 * cxz, cxx - czz);
  const ux = Math.cos(angle);
  const uz = Math.sin(angle);
  const along = vs.map(([vx, vz]) => vx * ux + vz * uz);
  const peak = along.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
  const band = Math.max(SWING_DEAD_BAND.absolute, SWING_DEAD_BAND.relative * peak);
  let sign = 0;
  let count = 0;
  // Largest |v| since the last counted sign change, and those of the completed half-swings.
  let halfPeak = 0;
  const halfPeaks: number[] = [];
  for (const v of along) {
    const s = v > band ? 1 : v < -band ? -1 : 0;
    if (s !== 0 && s !== sign) {
      if (sign !== 0) {
        if (count > 0) halfPeaks.push(halfPeak);
        count++;
      }
      sign = s;
      halfPeak = 0;
    }
    halfPeak = Math.max(halfPeak, Math.abs(v));
  }
  return { count, amplitude: medianOf(halfPeaks) };
}

/** What the regime rule reads beyond the reported keys. */
interface RegimeInputs {
  end: TrajectoryEnd;
  swings: number;
  /** Swing amplitude over the mean descent speed (the path's zigzag slope). */
  swingStrength: number;
  tiltMax: number;
  spinRate: number;
  turns: number;
  /** Time mean of |vertical component| of the most-turned body axis (world frame). */
  turnAxisVertical: number;
  /** |net| / total vertical rotation over the last half (1: one sense throughout). */
  spinSteadiness: number;
  /** Largest tilt over the last half, degrees. */
  lateTiltMax: number;
}

/** The regime rule of docs/stats.md, first match wins. */
export function classify(r: RegimeInputs): Regime {
  const rule = REGIME_RULE;
  if (r.end === 'diverged') return 'chaotic';
  if (r.turns >= rule.tumbleTurns && r.turnAxisVertical <= rule.horizontalAxis) return 'tumble';
  if (
    r.spinRate >= rule.spinRate &&
    r.spinSteadiness >= rule.spinSteadiness &&
    r.lateTiltMax <= rule.spinTilt
  )
    return 'autorotate';
  const swinging = r.swings >= rule.flutterSwings && r.swingStrength >= rule.swingStrength;
  if (swinging && r.tiltMax < rule.flutterTilt) return 'flutter';
  if (!swinging && r.tiltMax < rule.flutterTilt && r.spinRate < rule.spinRate) return 'steady';
  return 'chaotic';
}

/**
 * The statistics of a fall. Frames with a non-finite value (the end of a diverged run) are
 * left out. `design`, where given, places the start's vertical at its `initial.position`
 * (the first frame's position otherwise; the two agree for a design's own fall).
 */
export function motionStats(
  trajectory: Pick<Trajectory, 'end' | 'frames'>,
  design?: Pick<Design, 'initial'> & Partial<FlowKeys>,
): MotionStats {
  const frames = trajectory.frames.filter(isFiniteFrame);
  const end = trajectory.end;
  if (frames.length === 0) {
    return {
      end,
      duration: 0,
      drop: 0,
      descent_speed: 0,
      lateral_max: 0,
      lateral_path: 0,
      swings: 0,
      tilt_max: 0,
      spin_rate: 0,
      turns: 0,
      landing: null,
      regime: 'chaotic',
      reynolds: null,
      inertia_ratio: null,
      model_note: null,
    };
  }
  const first = frames[0];
  const last = frames[frames.length - 1];
  const t0 = first.t;
  const duration = last.t - t0;
  const drop = first.position[1] - last.position[1];
  const [sx, , sz] = design?.initial.position ?? first.position;

  let lateralMax = 0;
  let lateralPath = 0;
  let path = 0;
  frames.forEach((f, i) => {
    lateralMax = Math.max(lateralMax, Math.hypot(f.position[0] - sx, f.position[2] - sz));
    if (i > 0) {
      const p = frames[i - 1].position;
      lateralPath += Math.hypot(f.position[0] - p[0], f.position[2] - p[2]);
      path += Math.hypot(f.position[0] - p[0], f.position[1] - p[1], f.position[2] - p[2]);
    }
  });
  const flow =
    design?.body && design.air && duration > 0
      ? flowNumbers(path / duration, design.body, design.air)
      : null;

  const ts = frames.map((f) => f.t);
  const rows = frames.map((f) => verticalRow(f.orientation));
  // Tilt: the body's y axis (column 1 of R) against the world's y: cos = R_yy.
  const tilts = rows.map((row) => Math.acos(Math.max(-1, Math.min(1, row[1]))) * DEGREES);

  // Net rotation per body axis: ∫ ω_a dt (exact for rotation about a fixed body axis, and
  // what "turned most" means for a tumble or a spin); the most-turned axis and how vertical
  // it is in the world, on average.
  const weights = trapezoidWeights(ts);
  const net = [0, 1, 2].map((a) =>
    frames.reduce((s, f, i) => s + weights[i] * f.angularVelocity[a], 0),
  );
  const axis = [0, 1, 2].reduce((best, a) => (Math.abs(net[a]) > Math.abs(net[best]) ? a : best));
  const turnAxisVertical = timeMean(
    ts,
    rows.map((row) => Math.abs(row[axis])),
  );

  // The last half: the world-vertical component of ω (ω is body frame: ŷ_world · R ω).
  const lateFrom = frames.findIndex((f) => f.t >= t0 + duration / 2);
  const late = frames.slice(lateFrom);
  const lateTs = ts.slice(lateFrom);
  const spinY = late.map((f, i) => dot(rows[lateFrom + i], f.angularVelocity));
  const spinAbs = timeMean(lateTs, spinY.map(Math.abs));
  const spinNet = Math.abs(timeMean(lateTs, spinY));

  const swings = swingsOf(frames, t0 + SWING_START);
  const descentSpeed = duration > 0 ? drop / duration : 0;
  const tiltMax = Math.max(...tilts);
  const spinRate = spinAbs / TWO_PI;
  const turns = Math.abs(net[axis]) / TWO_PI;
  const regime = classify({
    end,
    swings: swings.count,
    swingStrength:
      descentSpeed > 0 ? swings.amplitude / descentSpeed : swings.amplitude > 0 ? Infinity : 0,
    tiltMax,
    spinRate,
    turns,
    turnAxisVertical,
    spinSteadiness: spinAbs > 0 ? spinNet / spinAbs : 0,
    lateTiltMax: Math.max(...tilts.slice(lateFrom)),
  });
  return {
    end,
    duration,
    drop,
    descent_speed: descentSpeed,
    lateral_max: lateralMax,
    lateral_path: lateralPath,
    swings: swings.count,
    tilt_max: tiltMax,
    spin_rate: spinRate,
    turns,
    // A settled fall's landing is where it came to rest, and when (the end of its trajectory).
    landing:
      end === 'ground' || end === 'rest'
        ? { x: last.position[0], z: last.position[2], t: last.t }
        : null,
    regime,
    reynolds: flow?.reynolds ?? null,
    inertia_ratio: flow?.inertia_ratio ?? null,
    model_note: flow?.model_note ?? null,
  };
}

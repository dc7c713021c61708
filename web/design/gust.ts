// Gusty wind as model.md defines it ("Beyond OmniAD"), evaluated directly from its 16 cosines
// per axis: the wind w(t, x) at a point and its rate along a motion. The core integrates the
// same definition (wasm-core/src/sim/gust.cpp, by a Taylor series on a time grid, equal to
// ~4e-16); the editor uses this one to show the wind at the body over a fall's frames.
//
//   f_j = f_lo·(f_hi/f_lo)^(j/15), α_j ∝ f_j^(−1/3) with Σ α_j²/2 = 1, j = 0 … 15;
//   φ_{a,j} = 2π·u, u from splitmix64 seeded with `seed`, for a = x (all j), then y, then z;
//   g_a(τ) = Σ_j α_j cos(2π f_j τ + φ_{a,j});
//   w(t, x) = wind + (σ_h g_x(τ), σ_v g_y(τ), σ_h g_z(τ)), τ = t + sim.start − x·w̄/|w̄|²
//   (τ = t + sim.start where |w̄| < 1e−9); the rate along a motion v: ∂w/∂t + (v·∇)w.
import type { Air, Vec3 } from './types.js';
import { splitmixRandom } from './splitmix64.js';

export const GUST_PARTIALS = 16;
/** m/s: below this mean wind the gusts do not travel (model.md). */
const STILL_WIND = 1e-9;

/** The first `count` uniform numbers in [0, 1) of splitmix64 seeded with `seed`. */
export function splitmix64Uniforms(seed: number, count: number): number[] {
  const next = splitmixRandom(seed);
  return Array.from({ length: count }, next);
}

/** The wind of a design's air at any time and place of its fall (t from the first frame). */
export interface WindField {
  /** Whether the wind varies (σ_h or σ_v > 0). */
  readonly gusty: boolean;
  /** w(t, x), m/s, world frame, written into `out`. */
  at(t: number, x: ArrayLike<number>, out: number[] | Float64Array): void;
  /** dw/dt along a body at x moving with velocity v (∂w/∂t + (v·∇)w), written into `out`. */
  rate(t: number, x: ArrayLike<number>, v: ArrayLike<number>, out: number[] | Float64Array): void;
}

/** The wind field of `air` (wind, gust) with the gusts' clock starting at `start` (sim.start). */
export function windField(air: Pick<Air, 'wind' | 'gust'>, start: number): WindField {
  const mean: Vec3 = [air.wind[0], air.wind[1], air.wind[2]];
  const [sigmaH, sigmaV] = air.gust.intensity;
  const sigma = [sigmaH, sigmaV, sigmaH];
  const gusty = sigmaH !== 0 || sigmaV !== 0;
  const speed2 = mean[0] ** 2 + mean[1] ** 2 + mean[2] ** 2;
  const advection: Vec3 =
    Math.sqrt(speed2) >= STILL_WIND
      ? [mean[0] / speed2, mean[1] / speed2, mean[2] / speed2]
      : [0, 0, 0];
  const [lo, hi] = air.gust.band;
  const omega = new Float64Array(GUST_PARTIALS);
  const amplitude = new Float64Array(GUST_PARTIALS);
  let sum = 0;
  for (let j = 0; j < GUST_PARTIALS; j++) {
    const f = lo * (hi / lo) ** (j / (GUST_PARTIALS - 1));
    omega[j] = 2 * Math.PI * f;
    amplitude[j] = f ** (-1 / 3);
    sum += amplitude[j] ** 2;
  }
  const c = Math.sqrt(2 / sum);
  for (let j = 0; j < GUST_PARTIALS; j++) amplitude[j] *= c;
  const u = gusty ? splitmix64Uniforms(air.gust.seed, 3 * GUST_PARTIALS) : [];
  const phase = u.map((x) => 2 * Math.PI * x);
  const dot = (x: ArrayLike<number>) =>
    x[0] * advection[0] + x[1] * advection[1] + x[2] * advection[2];

  return {
    gusty,
    at(t, x, out) {
      for (let a = 0; a < 3; a++) out[a] = mean[a];
      if (!gusty) return;
      const tau = t + start - dot(x);
      for (let a = 0; a < 3; a++) {
        let g = 0;
        for (let j = 0; j < GUST_PARTIALS; j++) {
          g += amplitude[j] * Math.cos(omega[j] * tau + phase[a * GUST_PARTIALS + j]);
        }
        out[a] += sigma[a] * g;
      }
    },
    rate(t, x, v, out) {
      for (let a = 0; a < 3; a++) out[a] = 0;
      if (!gusty) return;
      const tau = t + start - dot(x);
      const dtau = 1 - dot(v);
      for (let a = 0; a < 3; a++) {
        let dg = 0;
        for (let j = 0; j < GUST_PARTIALS; j++) {
          dg -= amplitude[j] * omega[j] * Math.sin(omega[j] * tau + phase[a * GUST_PARTIALS + j]);
        }
        out[a] = sigma[a] * dg * dtau;
      }
    },
  };
}

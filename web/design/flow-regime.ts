// Where a fall sits among the flows the model was checked against (docs/validation.md): its
// Reynolds number and dimensionless moment of inertia, and a note where they leave the range
// the published laws were tested over. Part of the motion statistics (stats.ts), so that
// `hedgehog stats` and the editor's readout say when a fall is beyond what the model knows.
//
//   the body's chord c and span b: those of the uniform elliptic plate of the same mass and
//   the same two smallest principal moments I₁ ≤ I₂ (I = m (axis across)² / 16 for an
//   ellipse of that diameter): c = 4 √(I₁/m), b = 4 √(I₂/m), both a disk's diameter d
//   Re  = U c / ν, U the mean speed along the path, ν = μ / ρ_f with μ the dynamic viscosity
//         of air (1.81e−5 Pa s) where ρ_f < 100 kg/m³, else of water (1.0e−3 Pa s)
//   I*  = I₁ / (ρ_f c⁴ b), the moment about the axis it tumbles about (the smallest) over the
//         fluid's: for a disk I_diameter / (ρ_f d⁵) = πσ / (64 ρ_f d), the I* of Field, Klaus,
//         Moore & Nori (1997); for a rectangular plate of chord l and thickness h,
//         ρ_s h / (24.6 ρ_f l), APW's ρ_s h / (ρ_f l) over 24.6
import { symmetricEigenvalues } from './inertia.js';
import type { Design } from './types.js';

const AIR_VISCOSITY = 1.81e-5; // Pa s, at 20 °C
const WATER_VISCOSITY = 1.0e-3; // Pa s, at 20 °C
/** A fluid denser than this is taken for water (ν from water's viscosity). */
const WATER_FROM_DENSITY = 100; // kg/m³

/**
 * The ranges the laws were checked over (docs/validation.md: the disks, cards and plates of
 * tests/wasm/falls-any-shape.test.ts and scripts/validation.ts span Re ≈ 2·10² – 6·10³ and I* ≈ 4·10⁻³ – 3).
 */
export const CHECKED_RANGE = {
  /** Below it viscous forces matter and a quasi-steady model does not hold. */
  reynoldsQuasiSteady: 100,
  reynoldsMax: 2e4,
  inertiaRatioMin: 1e-3,
  inertiaRatioMax: 10,
} as const;

export interface FlowNumbers {
  reynolds: number;
  inertia_ratio: number;
  /** null inside the checked range; else what lies outside it. */
  model_note: string | null;
}

/** The flow numbers of a fall at mean path speed U (m/s), or null without a body or fluid. */
export function flowNumbers(
  pathSpeed: number,
  body: Pick<Design['body'], 'mass' | 'inertia'>,
  air: Pick<Design['air'], 'density'>,
): FlowNumbers | null {
  const rho = air.density;
  if (!(rho > 0) || !(body.mass > 0)) return null;
  const [smallest, middle] = symmetricEigenvalues(body.inertia);
  const chord = 4 * Math.sqrt(smallest / body.mass);
  const span = 4 * Math.sqrt(middle / body.mass);
  const viscosity = rho < WATER_FROM_DENSITY ? AIR_VISCOSITY : WATER_VISCOSITY;
  const reynolds = (pathSpeed * chord * rho) / viscosity;
  const inertiaRatio = smallest / (rho * chord ** 4 * span);
  return { reynolds, inertia_ratio: inertiaRatio, model_note: rangeNote(reynolds, inertiaRatio) };
}

function rangeNote(reynolds: number, inertiaRatio: number): string | null {
  const r = CHECKED_RANGE;
  const re = reynolds.toPrecision(2);
  if (reynolds < r.reynoldsQuasiSteady) {
    return `Re ${re}: below ${r.reynoldsQuasiSteady} viscous forces matter, a quasi-steady model does not hold`;
  }
  if (reynolds > r.reynoldsMax) {
    return `Re ${re}: above ${r.reynoldsMax.toExponential(0)}, the range the laws were checked over`;
  }
  const i = inertiaRatio.toPrecision(2);
  if (inertiaRatio < r.inertiaRatioMin) {
    return `I* ${i}: lighter than the bodies the laws were checked over (I* ≥ ${r.inertiaRatioMin})`;
  }
  if (inertiaRatio > r.inertiaRatioMax) {
    return `I* ${i}: heavier than the bodies the laws were checked over (I* ≤ ${r.inertiaRatioMax})`;
  }
  return null;
}

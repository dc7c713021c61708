// The default of every design key (model.md, formats.md): what a missing key takes on load,
// and the design a new document (or a refused link) starts from.
import type { Design } from './types.js';

/** Number K of spherical-harmonic basis functions up to degree N: (N+1)². */
export function shCount(degree: number): number {
  return (degree + 1) * (degree + 1);
}

/** The defaults of every key but the coefficient fields, origin and history. */
export type DesignDefaults = Pick<
  Design,
  'name' | 'degree' | 'samples' | 'lambda' | 'body' | 'air' | 'gravity' | 'initial' | 'sim'
>;

/**
 * Deep-frozen: copy before changing (defaultDesign() and parseDesign() do).
 * - degree 30, samples 500, λ 1: the paper's choices (model.md).
 * - body: model.md gives none; this is the body of the formats.md example (2.1 g,
 *   diag(1, 2, 1)·1e−6 kg·m²), without a mesh (contact uses the centre of mass).
 * - air: ρ 1.225 kg/m³, no wind; rotationalDrag 0 (off): presets compute c_rot from their
 *   mesh, a design without the key has none.
 * - gravity (0, −9.81, 0); released at rest 2 m up (the formats.md example), identity
 *   orientation; sim 10 s, dt 1 ms, 60 fps, ground at y = 0.
 */
export const DEFAULTS: DesignDefaults = deepFreeze({
  name: 'untitled',
  degree: 30,
  samples: 500,
  lambda: 1,
  body: {
    mass: 0.0021,
    inertia: [
      [1e-6, 0, 0],
      [0, 2e-6, 0],
      [0, 0, 1e-6],
    ],
    mesh: null,
  },
  air: { density: 1.225, wind: [0, 0, 0], rotationalDrag: [0, 0, 0] },
  gravity: [0, -9.81, 0],
  initial: {
    position: [0, 2, 0],
    orientation: [0, 0, 0, 1],
    velocity: [0, 0, 0],
    angularVelocity: [0, 0, 0],
  },
  sim: { duration: 10, dt: 0.001, fps: 60, ground: 0 },
});

/** K rows of [0, 0, 0]: the field of a design without coefficients (no aerodynamic load). */
export function zeroCoefficients(degree: number): number[][] {
  return Array.from({ length: shCount(degree) }, () => [0, 0, 0]);
}

/** A deep copy of a default (plain data: numbers, strings, null, arrays, objects). */
export function copyDefault<T>(value: T): T {
  return JSON.parse(JSON.stringify(value)) as T;
}

/** A fresh design with every key at its default: zero fields, origin = them, no history. */
export function defaultDesign(degree = DEFAULTS.degree, samples = DEFAULTS.samples): Design {
  const d = copyDefault(DEFAULTS);
  return {
    format: 'hedgehog-design',
    version: 1,
    name: d.name,
    degree,
    samples,
    lambda: d.lambda,
    body: d.body,
    air: d.air,
    gravity: d.gravity,
    initial: d.initial,
    sim: d.sim,
    force: { coefficients: zeroCoefficients(degree) },
    torque: { coefficients: zeroCoefficients(degree) },
    origin: { force: zeroCoefficients(degree), torque: zeroCoefficients(degree) },
    history: [],
  };
}

function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null) {
    for (const item of Object.values(value)) deepFreeze(item);
    Object.freeze(value);
  }
  return value;
}

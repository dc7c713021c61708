// The default of every design key (model.md, formats.md): what a missing key takes on load,
// and the design a new document (or a refused link) starts from.
import type { LayoutValue } from './layout-values.js';
import { isTensor, putValueAt } from './layout-values.js';
import type { LayoutField } from './sim-layout.js';
import { SIM_FIELDS } from './sim-layout.js';
import type { Design } from './types.js';

/** Number K of spherical-harmonic basis functions up to degree N: (N+1)². */
export function shCount(degree: number): number {
  return (degree + 1) * (degree + 1);
}

/** The defaults of every key but the coefficient fields, origin and history. */
export type DesignDefaults = Pick<
  Design,
  'name' | 'degree' | 'samples' | 'lambda' | 'body' | 'air' | 'gravity' | 'initial' | 'sim' | 'fit'
>;

/** A simulation field's default in the design's shape (a number, a vector, 3 rows of 3). */
export function layoutDefault(f: LayoutField): LayoutValue {
  if (f.choices) return f.choices[f.defaults[0]];
  if (isTensor(f)) return [0, 1, 2].map((r) => f.defaults.slice(3 * r, 3 * r + 3));
  if (f.check === 'panels') return []; // no panels: the rotation coupling is off
  return f.length === 1 ? f.defaults[0] : [...f.defaults];
}

/**
 * Deep-frozen: copy before changing (defaultDesign() and parseDesign() do). Every key of the
 * simulation block takes the default of its SIM_FIELDS row (sim-layout.ts); the others:
 * - degree 30, samples 500, λ 1: the paper's choices (model.md); fit.prior "paper" (the
 *   paper's fit is the default of a design that does not name a prior).
 * - body: model.md gives none; this is the body of the formats.md example (2.1 g,
 *   diag(1, 2, 1)·1e−6 kg·m²), without a mesh (contact uses the centre of mass), mesh scale 1.
 * - air: ρ 1.225 kg/m³, no wind; rotationalDrag, rotationalLift and added mass 0 (off):
 *   presets compute them from their mesh. A design that names a preset mesh and lacks the
 *   added mass or the rotational lift takes its preset's (docs/limits.md, "Absent keys").
 * - gravity (0, −9.81, 0); released at rest 2 m up (the formats.md example), identity
 *   orientation; sim 10 s, dt 1 ms, 60 fps, ground at y = 0, start 0; gusts off (σ 0,
 *   band [0.05, 2] Hz, seed 0).
 */
export const DEFAULTS: DesignDefaults = deepFreeze(buildDefaults());

function buildDefaults(): DesignDefaults {
  const zero3 = (): number[][] => [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  const defaults = {
    name: 'untitled',
    degree: 30,
    samples: 500,
    lambda: 1,
    body: { mesh: null, addedMass: { translational: zero3(), rotational: zero3() }, meshScale: 1 },
    air: { gust: {}, surface: {} },
    initial: {},
    sim: {},
    fit: { prior: 'paper' },
  } as unknown as DesignDefaults;
  for (const f of SIM_FIELDS) putValueAt(defaults, f.key, layoutDefault(f));
  // Keys in the order of the format (the layout lists the newer keys last).
  const { body, air, sim } = defaults;
  defaults.body = {
    mass: body.mass,
    inertia: body.inertia,
    mesh: body.mesh,
    addedMass: body.addedMass,
    meshScale: body.meshScale,
  };
  defaults.air = {
    density: air.density,
    wind: air.wind,
    rotationalDrag: air.rotationalDrag,
    rotationalLift: air.rotationalLift,
    rotationalLiftArm: air.rotationalLiftArm,
    gust: air.gust,
    surface: air.surface,
  };
  defaults.sim = {
    duration: sim.duration,
    dt: sim.dt,
    fps: sim.fps,
    ground: sim.ground,
    start: sim.start,
    contact: sim.contact,
    friction: sim.friction,
    restitution: sim.restitution,
  };
  const { name, degree, samples, lambda, gravity, initial, fit } = defaults;
  return {
    name,
    degree,
    samples,
    lambda,
    body: defaults.body,
    air: defaults.air,
    gravity,
    initial,
    sim: defaults.sim,
    fit,
  };
}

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
    fit: d.fit,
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

// A preset file (public/presets/NAME.json) and its mesh turned into a design: mass and
// inertia from the geometry (plus any point masses), the mesh centred on the centre of mass,
// both fields sampled by the per-face model (scaled for bluff solids) and fitted from A = 0
// with the preset's prior (model.md, "Presets from geometry", "A smoother fit"), and the
// added mass (equivalent ellipsoid) and rotational lift (strip integral) estimated from the
// mesh and written into the design (model.md "Beyond OmniAD"; docs/physics.md).
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import { DEFAULTS } from '../design/defaults.js';
import type { Design, Vec3 } from '../design/types.js';
import { parseDesign } from '../design/validate.js';
import { bluffBodyScale } from './bluff-body.js';
import { rows } from './fields.js';

export interface PresetSpec {
  name: string;
  title: string;
  mesh: string;
  material: { kind: 'thin'; arealDensity: number } | { kind: 'solid'; density: number };
  pointMasses?: { mass: number; position: Vec3 }[];
  /** Multiplies the mesh's c_rot: one factor for all axes, or [sx, sy, sz] per body axis. */
  rotationalDragScale?: number | Vec3;
  /**
   * Multiplies the mesh's estimate of c_R: one factor or per body axis. Default 1 for thin
   * shapes and for the finite body's estimate, 0 for a solid's strip estimate.
   */
  rotationalLiftScale?: number | Vec3;
  /**
   * Which estimate of c_R: "strip" (the 2-D strip integral, core.rotationalLift; the preset
   * files' factors were measured on it, the default) or "finite" (with the finite-span and
   * thickness factors, core.bodyRotationalLift; imported meshes).
   */
  rotationalLiftModel?: 'strip' | 'finite';
  /** Multiplies the areas of the surface panels of the rotation coupling; 0 (default): none. */
  surfaceScale?: number;
  smoothing?: { strength: number; passes: number } | null;
  /** Bluff solids: both sampled loads scaled to this mean drag coefficient (bluff-body.ts). */
  bluffBody?: { dragCoefficient: number } | null;
  /**
   * Design sections merged over the computed design, key by key (the file's keys pass through
   * to the design): `fit` (the prior the fields are fitted with; the paper's where absent),
   * `initial`, `sim`, and `air` and `body` beside the values computed from the mesh.
   */
  fit?: Partial<Design['fit']>;
  initial?: Partial<Design['initial']>;
  sim?: Partial<Design['sim']>;
  air?: Partial<Design['air']>;
  body?: Partial<Design['body']>;
  notes?: string;
}

/**
 * The version of what presetDesign computes from a preset file and its mesh. It is part of the
 * hash that names a precomputed design's inputs (preset-library.ts), so that a design built by
 * older code is ignored: change it whenever presetDesign's results change.
 * 2: added mass and rotational lift from the mesh, rotationalLiftScale.
 * 3: the design's new keys (air.rotationalLiftArm, air.surface); the finite body's estimates
 *    (rotationalLiftModel "finite", surfaceScale) that imports use.
 */
export const PRESET_CODE_VERSION = 3;

function perAxis(given: number | Vec3): Vec3 {
  return typeof given === 'number' ? [given, given, given] : given;
}

export interface PresetBody {
  /** The mesh in the body frame: centred on the centre of mass. */
  mesh: TriangleMesh;
  mass: number;
  inertia: number[][];
}

/** Mass properties of the mesh with its point masses, and the mesh moved to the body frame. */
export function presetBody(core: HedgehogCore, spec: PresetSpec, mesh: TriangleMesh): PresetBody {
  const material = spec.material;
  const thin = material.kind === 'thin';
  const density = material.kind === 'thin' ? material.arealDensity : material.density;
  const shell = core.massProperties(mesh, thin ? 'thin' : 'solid', density);
  const parts = [
    { mass: shell.mass, position: shell.centreOfMass, inertia: shell.inertia },
    ...(spec.pointMasses ?? []).map((p) => ({ mass: p.mass, position: p.position, inertia: null })),
  ];
  const mass = parts.reduce((s, p) => s + p.mass, 0);
  const com = [0, 1, 2].map((i) => parts.reduce((s, p) => s + p.mass * p.position[i], 0) / mass);
  const inertia = [0, 1, 2].map(() => [0, 0, 0]);
  for (const p of parts) {
    // Parallel axis: I += I_own + m (|a|^2 1 - a a^T), a from the common centre of mass.
    const a = [0, 1, 2].map((i) => p.position[i] - com[i]);
    const a2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        const own = p.inertia ? p.inertia[r][c] : 0;
        inertia[r][c] += own + p.mass * ((r === c ? a2 : 0) - a[r] * a[c]);
      }
    }
  }
  const vertices = mesh.vertices.slice();
  for (let i = 0; i < vertices.length; i++) vertices[i] -= com[i % 3];
  return { mesh: { vertices, triangles: mesh.triangles }, mass, inertia };
}

/** The design a preset starts from: history empty, origin = the fitted preset fields. */
export function presetDesign(core: HedgehogCore, spec: PresetSpec, mesh: TriangleMesh): Design {
  const body = presetBody(core, spec, mesh);
  const samples = DEFAULTS.samples;
  const degree = DEFAULTS.degree;
  const lambda = DEFAULTS.lambda;
  const sampled = core.sampleMeshFields(body.mesh, spec.material.kind === 'solid', samples);
  const fit = { ...structuredClone(DEFAULTS.fit), ...structuredClone(spec.fit ?? {}) };
  const fitter = core.fitter(samples, degree, lambda, fit.prior);
  const bluff = spec.bluffBody
    ? bluffBodyScale(
        body.mesh,
        sampled.force,
        core.samples(samples),
        spec.bluffBody.dragCoefficient,
      )
    : 1;
  const fitField = (sampledField: Float64Array) => {
    let state = fitter.fitArrows(sampledField.map((x) => x * bluff));
    const smoothing = spec.smoothing;
    if (smoothing && smoothing.strength > 0) {
      const all = Array.from({ length: samples }, (_, i) => i);
      for (let pass = 0; pass < smoothing.passes; pass++) {
        state = fitter.edit({
          op: 'smooth',
          params: [smoothing.strength],
          indices: all,
          coefficients: state.coefficients,
          arrows: state.arrows,
        });
      }
    }
    return rows(state.coefficients);
  };
  const force = fitField(sampled.force);
  const torque = fitField(sampled.torque);
  const scale = perAxis(spec.rotationalDragScale ?? 1);
  const kind = spec.material.kind;
  // The air's density the design will have (a preset may set it): both estimates scale with it.
  const airDensity = spec.air?.density ?? DEFAULTS.air.density;
  const addedMass = core.addedMass(body.mesh, kind, airDensity);
  const finite = spec.rotationalLiftModel === 'finite';
  const liftScale = perAxis(spec.rotationalLiftScale ?? (finite || kind === 'thin' ? 1 : 0));
  const finiteLift = finite ? core.bodyRotationalLift(body.mesh, kind) : null;
  const estimate = finiteLift ? finiteLift.lift : core.rotationalLift(body.mesh);
  const lift = estimate.map((c, i) => c * liftScale[i]) as Vec3;
  // The strip model's lift acts at the centre of mass (the preset files' factors were measured
  // so); the finite body's at its aerodynamic centre.
  const liftArm: Vec3 = finiteLift ? finiteLift.arm : [0, 0, 0];
  const surfaceScale = spec.surfaceScale ?? 0;
  const panels = surfaceScale > 0 ? core.surfacePanels(body.mesh, kind) : [];
  for (const row of panels) for (let i = 3; i < 6; i++) row[i] *= surfaceScale;
  // Through the validator: the preset file's numbers are checked and normalised (a unit
  // quaternion), so the design reads back exactly as it is written.
  return parseDesign({
    format: 'hedgehog-design',
    version: 1,
    name: spec.title,
    degree,
    samples,
    lambda,
    body: {
      mass: body.mass,
      inertia: body.inertia,
      mesh: `preset:${spec.name}`,
      addedMass,
      ...structuredClone(spec.body ?? {}),
    },
    air: {
      density: DEFAULTS.air.density,
      wind: [...DEFAULTS.air.wind] as Vec3,
      rotationalDrag: sampled.rotationalDrag.map((c, i) => c * scale[i]) as Vec3,
      rotationalLift: lift,
      rotationalLiftArm: liftArm,
      surface: { panels, oneSided: kind === 'solid' ? 1 : 0 },
      ...structuredClone(spec.air ?? {}),
    },
    gravity: [...DEFAULTS.gravity] as Vec3,
    initial: { ...structuredClone(DEFAULTS.initial), ...structuredClone(spec.initial ?? {}) },
    sim: { ...DEFAULTS.sim, ...(spec.sim ?? {}) },
    fit,
    force: { coefficients: force },
    torque: { coefficients: torque },
    origin: { force: structuredClone(force), torque: structuredClone(torque) },
    history: [],
  });
}

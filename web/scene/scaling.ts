// The size law of formats.md ("Scene file"): an object of size factor s is its design's body
// scaled as a similar shape (every length × s, the material unchanged). A thin shell's mass
// goes with its area (s²), a solid's with its volume (s³); inertia is mass × length², the
// air's loads at a given speed go with area (c_F, m², × s²) and area × length (c_T, m³, × s³),
// the added mass with the displaced volume (A, kg, × s³; B, kg·m², × s⁵), the rotational
// lift c_R (m³) × s³ and the rotational drag c_rot (m⁵) × s⁵, the lift's aerodynamic centre
// (m) × s, the surface panels' positions × s and areas × s². The mesh drawn and used for
// contact is scaled by s through body.meshScale.
import type { Design, Vec3 } from '../design/types.js';
import type { BodyKind } from './scene.js';

/** The factor each scaled quantity is multiplied by at size s. */
export interface SizeFactors {
  mesh: number;
  mass: number;
  inertia: number;
  addedMass: number;
  addedInertia: number;
  force: number;
  torque: number;
  rotationalLift: number;
  rotationalDrag: number;
}

export function sizeFactors(s: number, kind: BodyKind): SizeFactors {
  const s2 = s * s;
  const s3 = s2 * s;
  const s4 = s2 * s2;
  const s5 = s4 * s;
  return {
    mesh: s,
    mass: kind === 'thin' ? s2 : s3,
    inertia: kind === 'thin' ? s4 : s5,
    addedMass: s3,
    addedInertia: s5,
    force: s2,
    torque: s3,
    rotationalLift: s3,
    rotationalDrag: s5,
  };
}

const scaleRows = (rows: number[][], k: number) => rows.map((row) => row.map((x) => x * k));
const scaleVec = (v: Vec3, k: number) => v.map((x) => x * k) as Vec3;

/** The body and air of the design scaled to size s (the fields are scaledFields'). */
export function scaledBody(
  design: Design,
  s: number,
  kind: BodyKind,
): Pick<Design, 'body' | 'air'> {
  const k = sizeFactors(s, kind);
  const { body, air } = design;
  return {
    body: {
      ...body,
      mass: body.mass * k.mass,
      inertia: scaleRows(body.inertia, k.inertia),
      addedMass: {
        ...body.addedMass,
        translational: scaleRows(body.addedMass.translational, k.addedMass),
        rotational: scaleRows(body.addedMass.rotational, k.addedInertia),
      },
      meshScale: body.meshScale * k.mesh,
    },
    air: {
      ...air,
      rotationalDrag: scaleVec(air.rotationalDrag, k.rotationalDrag),
      rotationalLift: scaleVec(air.rotationalLift, k.rotationalLift),
      rotationalLiftArm: scaleVec(air.rotationalLiftArm, k.mesh),
      surface: {
        ...air.surface,
        panels: air.surface.panels.map((row) =>
          row.map((x, i) => x * (i < 3 ? k.mesh : k.mesh * k.mesh)),
        ),
      },
    },
  };
}

/**
 * The design scaled to size s: body (mass, inertia, added mass, meshScale), the rotational drag
 * and lift, and both coefficient fields (their origin too). The history is dropped: its
 * entries were made on the unscaled fields and would not replay to the scaled ones (a `set`
 * edit's vector is absolute), so the scaled design starts from its own fields. Every other key
 * is kept. At s = 1 every number is unchanged (the factors are exactly 1).
 */
export function scaledDesign(design: Design, s: number, kind: BodyKind): Design {
  const { force, torque } = scaledFields(design, s);
  return {
    ...design,
    ...scaledBody(design, s, kind),
    force,
    torque,
    origin: {
      ...design.origin,
      force: structuredClone(force.coefficients),
      torque: structuredClone(torque.coefficients),
    },
    history: [],
  };
}

/** The design's coefficient fields at size s: c_F × s², c_T × s³ (the same for thin and solid). */
export function scaledFields(design: Design, s: number): Pick<Design, 'force' | 'torque'> {
  const k = sizeFactors(s, 'thin');
  return {
    force: { ...design.force, coefficients: scaleRows(design.force.coefficients, k.force) },
    torque: { ...design.torque, coefficients: scaleRows(design.torque.coefficients, k.torque) },
  };
}

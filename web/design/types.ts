// The design file of formats.md (format version 1) as TypeScript types: the data a falling
// motion is reproduced from, and the edit history that drives undo, autosave, links and the CLI.

/** A 3-vector, in the frame its key says (body or world). */
export type Vec3 = [number, number, number];

/** A unit quaternion `[x, y, z, w]` (glTF/three.js order), body → world. */
export type Quat = [number, number, number, number];

/** A 3×3 matrix, row-major. */
export type Mat3 = [Vec3, Vec3, Vec3];

/** The two coefficient fields of a design. */
export type FieldName = 'force' | 'torque';

/** The edit operations of model.md. */
export type EditOp = 'scale' | 'rotate' | 'set' | 'smooth' | 'reset';

/**
 * Keys this version of Hedgehog does not know. They are kept on load and written back, so
 * every object of a design may carry them (forward compatibility).
 */
export interface UnknownKeys {
  [key: string]: unknown;
}

/**
 * One edit (one entry of a design's history, model.md "Edits"). Only the parameters of its
 * `op` are meaningful: scale → factor; rotate → axis (unit), angle (rad); set → vector;
 * smooth → strength; reset → none.
 */
export interface FieldEdit extends UnknownKeys {
  field: FieldName;
  op: EditOp;
  /** Selected sample indices, distinct, in 0 … samples−1. */
  indices: number[];
  /** Brush falloff per index, each in (0, 1]; 1 everywhere where absent. */
  weights?: number[];
  /** The λ the edit was fitted with; the design's λ where absent. */
  lambda?: number;
  factor?: number;
  axis?: Vec3;
  angle?: number;
  vector?: Vec3;
  strength?: number;
}

/**
 * A change of parameters (formats.md "Every change is a history entry"): dotted key paths of
 * the design (`initial.*`, `air.*`, `sim.*`, `gravity`, `body.mass`, `body.inertia`,
 * `body.addedMass.*`, `lambda`, `fit.prior`) and their new values, each validated as the
 * design's own key. `from` (optional, written by Hedgehog) holds the values before the change,
 * so that the history list reads "drop height 3 → 5 m"; replay ignores it.
 */
export interface ParamsEntry extends UnknownKeys {
  op: 'params';
  set: Record<string, unknown>;
  from?: Record<string, unknown>;
}

/** One entry of a design's history: a field edit or a change of parameters. */
export type HistoryEntry = FieldEdit | ParamsEntry;

/** Whether a history entry changes parameters (not a field). */
export function isParamsEntry(entry: HistoryEntry): entry is ParamsEntry {
  return entry.op === 'params';
}

export interface Body extends UnknownKeys {
  /** kg, > 0. */
  mass: number;
  /** Body-frame inertia about the centre of mass, kg·m²: 3 rows of 3 (a Mat3), symmetric
   *  positive definite. */
  inertia: number[][];
  /** `"preset:NAME"`, a URL or file name, or null (contact uses the centre of mass). */
  mesh: string | null;
  /** Added mass of the air the body carries (model.md "Beyond OmniAD"); zeros: none. */
  addedMass: AddedMass;
  /** The mesh drawn and used for ground contact is scaled by this (default 1). */
  meshScale: number;
}

export interface AddedMass extends UnknownKeys {
  /** A, body frame, kg: symmetric positive semi-definite 3×3 (rows). */
  translational: number[][];
  /** B, body frame, kg·m²: symmetric positive semi-definite 3×3 (rows). */
  rotational: number[][];
}

/** Gusty wind (model.md): travelling turbulence of 16 partials, seeded. */
export interface Gust extends UnknownKeys {
  /** Integer in [0, 2³²). */
  seed: number;
  /** [σ_h, σ_v], m/s, ≥ 0 (0: steady wind). */
  intensity: [number, number];
  /** [f_lo, f_hi], Hz, 0 < f_lo < f_hi ≤ 50. */
  band: [number, number];
}

export interface Air extends UnknownKeys {
  /** ρ, kg/m³, ≥ 0. */
  density: number;
  /** World frame, m/s. */
  wind: Vec3;
  /** c_rot per body axis, m⁵, ≥ 0 (0 turns it off). */
  rotationalDrag: Vec3;
  /** c_R per body axis, m³, ≥ 0 (rotational lift, model.md; 0 turns it off). */
  rotationalLift: Vec3;
  /**
   * The rotational lift's aerodynamic centre per body axis, m (a quarter of the mean chord
   * across the axis; 0: at the centre of mass). docs/physics.md.
   */
  rotationalLiftArm: Vec3;
  /** Gusts on top of the mean wind (intensity 0: steady). */
  gust: Gust;
  /** The surface panels of the rotation coupling (none: off; docs/physics.md). */
  surface: Surface;
}

export interface Surface extends UnknownKeys {
  /** At most 16 rows [x, y, z, a·n_x, a·n_y, a·n_z]: body-frame position (m), area vector (m²). */
  panels: number[][];
  /** 1: a closed solid's panels, felt on their windward side only; 0: a thin shell's. */
  oneSided: number;
}

export interface InitialState extends UnknownKeys {
  /** World frame, m. */
  position: Vec3;
  orientation: Quat;
  /** World frame, m/s. */
  velocity: Vec3;
  /** Body frame, rad/s. */
  angularVelocity: Vec3;
}

export interface SimSettings extends UnknownKeys {
  /** s, in (0, 3600]. */
  duration: number;
  /** Largest integration step, s, in (0, 1/fps]. */
  dt: number;
  /** Output frames per second, in (0, 1000]. */
  fps: number;
  /** Height of the ground plane y = ground, m. */
  ground: number;
  /** Scene time of the first frame, s, ≥ 0 (the gusts' clock). */
  start: number;
  /** "stop": the first contact ends the fall (the default); "settle": the body's contact hull
   *  lands, slides, tips over and comes to rest (docs/physics.md "Contact and settling"). */
  contact: 'stop' | 'settle';
  /** Coulomb friction μ of the contacts, in [0, 10] (default 0.5). */
  friction: number;
  /** Restitution e of the contacts' normal approach, in [0, 1] (default 0). */
  restitution: number;
}

/** The fit's prior (model.md "A smoother fit"): the paper's (default) or the degree-weighted. */
export type FitPrior = 'paper' | 'smooth';

export interface FitSettings extends UnknownKeys {
  prior: FitPrior;
}

export interface CoefficientField extends UnknownKeys {
  /** K = (degree+1)² rows of [x, y, z], row k = l² + l + m. */
  coefficients: number[][];
}

export interface Origin extends UnknownKeys {
  /** The force coefficients the history starts from (K rows). */
  force: number[][];
  /** The torque coefficients the history starts from (K rows). */
  torque: number[][];
}

export interface Design extends UnknownKeys {
  format: 'hedgehog-design';
  version: 1;
  name: string;
  /** Spherical-harmonic degree N, integer. */
  degree: number;
  /** Number M of hedgehog samples, integer. */
  samples: number;
  /** The fit's λ, ≥ 0. */
  lambda: number;
  body: Body;
  air: Air;
  /** World frame, m/s². */
  gravity: Vec3;
  initial: InitialState;
  sim: SimSettings;
  /** Absent in a file: the paper's fit. */
  fit: FitSettings;
  force: CoefficientField;
  torque: CoefficientField;
  origin: Origin;
  history: HistoryEntry[];
}

// The scene of formats.md ("Scene file", format version 1): many bodies falling together, one
// or more designs dropped from an emitter with seeded variation, in one shared air, exported
// as one animation. These are the checked, normalised values (validate.ts reads them).
import type { ContactMode } from '../design/sim-layout.js';
import type { Design, Vec3 } from '../design/types.js';

/** How a design's mass and inertia scale with its size (scaling.ts). */
export type BodyKind = 'thin' | 'solid';

/** One design of the scene and how often objects draw it. */
export interface SceneDesign {
  /** The design's file name as the scene gives it (relative to the scene file), or null: inline. */
  source: string | null;
  design: Design;
  /**
   * The design as the file gave it (JSON), where it came from a file or inline: prepareScene
   * opens it as `hedgehog simulate` and the editor do (its preset's values where it lacks
   * them, its history replayed, engine/design-document.ts) and uses that design.
   */
  input?: unknown;
  /** > 0; object i draws design j with probability weight_j / Σ weights. */
  weight: number;
  /** Thin shell or solid for the size law; undefined: decided from the design (scaling.ts). */
  material?: BodyKind;
}

/** A box (centre, full side lengths), a disk (centre, radius; horizontal, or vertical facing the
 *  mean wind) or a point. */
export type Emitter =
  | { shape: 'box'; center: Vec3; size: Vec3 }
  | { shape: 'disk'; center: Vec3; radius: number; horizontal: boolean }
  | { shape: 'point'; center: Vec3 };

/** The seeded spread of formats.md; each a largest value (0: none). */
export interface Variation {
  /** Degrees of tilt about a random horizontal axis, [0, 180]. */
  tilt: number;
  /** Degrees of turn about the vertical, [0, 180]. */
  yaw: number;
  /** rad/s added to each body-axis angular velocity. */
  spin: number;
  /** m/s of horizontal throw. */
  throw: number;
  /** Size factor s ∈ [1 − size, 1 + size]. */
  size: number;
}

/** The gusts of the shared air (model.md "Gusty wind"). */
export interface SceneGust {
  seed: number;
  /** [σ_h, σ_v], m/s. */
  intensity: [number, number];
  /** [f_lo, f_hi], Hz. */
  band: [number, number];
}

export interface SceneAir {
  density: number;
  wind: Vec3;
  gust: SceneGust;
}

/** The scene's set (formats.md): a static mesh file bodies land on, and how it is placed. */
export interface SceneSet {
  /** OBJ, STL, glTF or GLB file, relative to the scene file. */
  mesh: string;
  /** File units to metres, > 0. */
  scale: number;
  /** The file's up axis (turned to +y). */
  up: 'y' | 'z';
}

export interface Scene {
  format: 'hedgehog-scene';
  version: 1;
  name: string;
  designs: SceneDesign[];
  emitter: Emitter;
  /** Objects, 1 … MAX_SCENE_COUNT. */
  count: number;
  /** [first, last] release time, s, 0 ≤ first ≤ last < duration. */
  release: [number, number];
  /** Integer in [0, 2³²). */
  seed: number;
  variation: Variation;
  air: SceneAir;
  /** Height of the ground plane, m. */
  ground: number;
  /** s. */
  duration: number;
  /** Frames per second of every object and of the animation. */
  fps: number;
  /** sim.contact of every object: "settle" (the default of a scene) or "stop". */
  contact: ContactMode;
  /** The set bodies land on, or null (the ground only). */
  set: SceneSet | null;
}

/** Most objects one scene holds (formats.md / issue 9: a count over 5000 is refused). */
export const MAX_SCENE_COUNT = 5000;

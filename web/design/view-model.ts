// What the editor's views are given of a design (by the worker, through the client): arrows,
// the fall as the core packs it, the body's mesh, the history and the parameters. Plain data
// that crosses threads; the main thread imports these types and the client only.
import type { TrajectoryEnd } from './trajectory.js';
import type { Body, Design, HistoryEntry, Vec3 } from './types.js';

/** M x 3 arrows (C = Y A at the sample directions) of both fields, body frame. */
export interface FieldArrows {
  force: Float64Array;
  torque: Float64Array;
}

/** A fall as the core packs it: frameCount frames of FRAME_STRIDE doubles (FRAME_FIELDS). */
export interface PackedTrajectory {
  frames: Float64Array;
  frameCount: number;
  fps: number;
  end: TrajectoryEnd;
  /** Why a diverged run diverged (the core's words), where it did. */
  note?: string;
}

/** The body's mesh in the body frame (centred on the centre of mass), for drawing. */
export interface BodyMesh {
  vertices: Float64Array;
  triangles: Uint32Array;
}

/**
 * The parameters of the design at the history's cursor (every key a `params` entry may set,
 * in the design's own sections), for the parameters panel and the λ slider.
 */
export type ParameterView = Pick<
  Design,
  'lambda' | 'fit' | 'air' | 'gravity' | 'initial' | 'sim'
> & {
  body: Pick<Body, 'mass' | 'inertia' | 'addedMass' | 'meshScale'>;
};

/** The edit history: every entry that can be undone or redone, and how many are applied. */
export interface HistoryView {
  entries: HistoryEntry[];
  cursor: number;
}

/** What the views need after every change: arrows, the fall, the history and the params. */
export interface Snapshot {
  /** Counts every answer that changed something, so a view can skip stale ones. */
  revision: number;
  /** True for an uncommitted preview of a stroke under way. */
  preview: boolean;
  name: string;
  arrows: FieldArrows;
  trajectory: PackedTrajectory;
  history: HistoryView;
  params: ParameterView;
}

/**
 * The answer to a preview (a stroke or a drag under way): only what a preview changes — the
 * arrows of the fields its entries edit (none for a params entry), the fall and the
 * parameters. The history and the name are the last full snapshot's.
 */
export interface PreviewSnapshot {
  revision: number;
  preview: true;
  arrows: Partial<FieldArrows>;
  trajectory: PackedTrajectory;
  params: ParameterView;
}

/** A preview's answer put on the last full snapshot: what the views show meanwhile. */
export function withPreview(last: Snapshot, preview: PreviewSnapshot): Snapshot {
  return { ...last, ...preview, arrows: { ...last.arrows, ...preview.arrows } };
}

/** The body's mirror plane (engine/symmetry-plane.ts finds it, in the worker). */
export interface SymmetryPlane {
  /** Unit normal of the plane (body frame); the plane passes through the centre of mass. */
  normal: Vec3;
  /** Mean distance from a reflected vertex to the nearest vertex, over the body's radius. */
  error: number;
  /** Short name for tooltips: "x = 0", "y = 0", "z = 0" or "principal plane". */
  name: string;
}

/** What loading a design adds to a snapshot: the sample directions and the body. */
export interface Loaded {
  snapshot: Snapshot;
  /** M x 3 unit sample directions d_i (body frame). */
  directions: Float64Array;
  mesh: BodyMesh | null;
  /** The body mesh's best mirror plane (found once per mesh); null without a mesh. */
  symmetry: SymmetryPlane | null;
  /** Largest arrow length of each field at the design's origin: the panels' fixed scale. */
  originScale: { force: number; torque: number };
  /** Notes for the user about the opened design (an imported mesh's checks, a stand-in mesh). */
  notes?: string[];
}

/** What a mesh file holds, checked, before it is imported (for the import dialog). */
export interface MeshSummary {
  fileName: string;
  format: string;
  vertices: number;
  triangles: number;
  closed: boolean;
  openEdges: number;
  nonManifoldEdges: number;
  /** Bounding-box size in file units. */
  extent: [number, number, number];
  /** A scale that makes an absurd size plausible, or null. */
  suggestedScale: number | null;
  notes: string[];
}

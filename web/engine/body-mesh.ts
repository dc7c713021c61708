// The triangle mesh a design's body is drawn, exported and touches the ground with — the one
// resolver for every caller (the design document, the CLI, the exports): its preset's mesh
// centred on the centre of mass, an imported mesh (`body.meshData`), a box of the body's
// inertia for a mesh file that is not at hand, or null (no mesh: contact at the centre of
// mass, exports draw a placeholder). Scaled by `body.meshScale`.
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import type { Design } from '../design/types.js';
import type { AssetSource } from './preset-library.js';
import { localBodyMesh } from './mesh-import.js';
import { isPresetName, loadPresetMesh, loadPresetSpec } from './preset-library.js';
import { presetBody } from './preset.js';

export interface ResolvedMesh {
  /** Body frame, scaled by body.meshScale; null: the design has no mesh. */
  mesh: TriangleMesh | null;
  /** A note for the user where a stand-in box is drawn (the mesh file is not at hand). */
  note: string | null;
}

/** The mesh a design's body names, not scaled by body.meshScale (scenes scale it per object). */
export async function unscaledBodyMesh(
  core: HedgehogCore,
  source: AssetSource,
  design: Design,
): Promise<ResolvedMesh> {
  const name = design.body.mesh;
  if (typeof name === 'string' && name.startsWith('preset:')) {
    const preset = name.slice('preset:'.length);
    if (!isPresetName(preset)) return { mesh: null, note: null };
    const spec = await loadPresetSpec(source, preset);
    return { mesh: presetBody(core, spec, await loadPresetMesh(source, spec)).mesh, note: null };
  }
  const local = localBodyMesh(design);
  if (!local) return { mesh: null, note: null };
  const note = local.placeholder
    ? `The mesh ${String(name)} is not in this design (an imported mesh stays on the computer ` +
      'it was imported on): a box of the same mass and inertia stands in for it.'
    : null;
  return { mesh: local.mesh, note };
}

/** A mesh with its vertices scaled about the centre of mass (a copy; 1 keeps them). */
export function scaledMesh(mesh: TriangleMesh, scale: number): TriangleMesh {
  const vertices = mesh.vertices.slice();
  if (scale !== 1) for (let i = 0; i < vertices.length; i++) vertices[i] *= scale;
  return { vertices, triangles: mesh.triangles };
}

/** The body's mesh as drawn and touching the ground, and a note where it is a stand-in. */
export async function resolveBodyMesh(
  core: HedgehogCore,
  source: AssetSource,
  design: Design,
): Promise<ResolvedMesh> {
  const named = await unscaledBodyMesh(core, source, design);
  if (!named.mesh) return named;
  return { mesh: scaledMesh(named.mesh, design.body.meshScale), note: named.note };
}

export async function bodyMesh(
  core: HedgehogCore,
  source: AssetSource,
  design: Design,
): Promise<TriangleMesh | null> {
  return (await resolveBodyMesh(core, source, design)).mesh;
}

/** The body-frame vertices that touch the ground: the body mesh's, else none (the centre of
 * mass touches down). */
export async function contactVertices(
  core: HedgehogCore,
  source: AssetSource,
  design: Design,
): Promise<Float64Array | undefined> {
  return (await bodyMesh(core, source, design))?.vertices;
}

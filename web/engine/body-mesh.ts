// The triangle mesh a design's body is drawn and exported with: its preset's mesh centred on
// the centre of mass, an imported mesh (`body.meshData`), a box of the body's inertia for a
// mesh file that is not at hand, or null (no mesh: exports draw a placeholder at the centre
// of mass).
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import type { Design } from '../design/types.js';
import type { AssetSource } from './preset-library.js';
import { localBodyMesh } from './mesh-import.js';
import { isPresetName, loadPresetMesh, loadPresetSpec } from './preset-library.js';
import { presetBody } from './preset.js';

export async function bodyMesh(
  core: HedgehogCore,
  source: AssetSource,
  design: Design,
): Promise<TriangleMesh | null> {
  const mesh = design.body.mesh;
  if (typeof mesh !== 'string' || !mesh.startsWith('preset:')) {
    return localBodyMesh(design)?.mesh ?? null;
  }
  const name = mesh.slice('preset:'.length);
  if (!isPresetName(name)) return null;
  const spec = await loadPresetSpec(source, name);
  return presetBody(core, spec, await loadPresetMesh(source, spec)).mesh;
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

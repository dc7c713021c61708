// Whether a design's body scales as a thin shell or as a solid (the size law of scaling.ts:
// mass × s² or × s³). Decided from the design, in this order:
// 1. the scene's `material` for the design, where it gives one;
// 2. a preset mesh ("preset:NAME"): its preset's material (leaf, paper, card, umbrella, hat,
//    maple seed thin; sphere solid);
// 3. a mesh of its own (an imported mesh's `body.meshData`): the material whose mass
//    distribution the design's inertia matches — the squared radius of gyration
//    k² = trace(I)/m of the design against that of the mesh as a uniform thin shell and as a
//    uniform solid (core.massProperties), the nearer in ratio (an open mesh is a shell);
// 4. no mesh: thin (Hedgehog's bodies are leaves, paper and cards).
import type { HedgehogCore } from '../core/core.js';
import type { Design } from '../design/types.js';
import { bodyMesh } from '../engine/body-mesh.js';
import { isPresetName, loadPresetSpec } from '../engine/preset-library.js';
import type { AssetSource } from '../engine/preset-library.js';
import type { BodyKind, SceneDesign } from './scene.js';

const trace = (m: number[][]) => m[0][0] + m[1][1] + m[2][2];

export async function designBodyKind(
  core: HedgehogCore,
  source: AssetSource,
  entry: SceneDesign,
): Promise<BodyKind> {
  if (entry.material) return entry.material;
  const design = entry.design;
  const name = design.body.mesh;
  if (typeof name === 'string' && name.startsWith('preset:')) {
    const preset = name.slice('preset:'.length);
    if (isPresetName(preset)) return (await loadPresetSpec(source, preset)).material.kind;
  }
  if (design.body.meshData === undefined) return 'thin';
  const mesh = await bodyMesh(core, source, design);
  if (!mesh) return 'thin';
  return gyrationKind(core, design, mesh);
}

function gyrationKind(
  core: HedgehogCore,
  design: Design,
  mesh: NonNullable<Awaited<ReturnType<typeof bodyMesh>>>,
): BodyKind {
  const k2 = trace(design.body.inertia) / design.body.mass;
  const of = (kind: BodyKind) => {
    try {
      const p = core.massProperties(mesh, kind, 1);
      const value = trace(p.inertia) / p.mass;
      return p.mass > 0 && Number.isFinite(value) && value > 0 ? value : NaN;
    } catch {
      return NaN; // a mesh the core cannot integrate as this material
    }
  };
  const thin = of('thin');
  const solid = of('solid');
  if (!Number.isFinite(solid)) return 'thin';
  if (!Number.isFinite(thin)) return 'solid';
  return Math.abs(Math.log(k2 / solid)) < Math.abs(Math.log(k2 / thin)) ? 'solid' : 'thin';
}

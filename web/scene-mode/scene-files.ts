// Scene files as the scene mode reads them: which of the files dropped or picked is a scene
// file, a design file's text (a file too large refused), and the editable scene file of a
// checked scene (its named designs read from the design files given with it).
import type { Design } from '../design/types.js';
import type { SceneFile } from '../scene/scene-document.js';
import type { DesignFiles } from '../scene/validate.js';
import { parseScene } from '../scene/validate.js';

/** Design files larger than this are refused before they are read (as the editor's own). */
const MAX_DESIGN_FILE_BYTES = 50 * 1024 * 1024;

/** A dropped or picked file is a scene file: a .json whose first 4 KB name the format. */
export async function isSceneFile(file: File): Promise<boolean> {
  if (!/\.json$/i.test(file.name)) return false;
  const head = await file.slice(0, 4096).text();
  return /"format"\s*:\s*"hedgehog-scene"/.test(head);
}

/** A design file's text (a file too large refused). */
export async function readDesignFile(file: File): Promise<string> {
  if (file.size > MAX_DESIGN_FILE_BYTES) throw new Error('larger than 50 MB');
  return file.text();
}

/** The editable scene file of a checked scene (its named designs read from `designs`). */
export function fileOfParsed(input: unknown, files?: DesignFiles): SceneFile {
  const { scene } = parseScene(input, files);
  const { designs, ...rest } = scene;
  return {
    ...rest,
    designs: designs.map((d) => ({
      design: d.input as Design,
      weight: d.weight,
      ...(d.material ? { material: d.material } : {}),
    })),
  };
}

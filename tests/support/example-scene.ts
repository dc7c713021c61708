// The example scene file of docs/scenes.md ("The file"), for the scene tests: the file as the
// documentation shows it, and the same keys with a test's own designs and changes put over.
import { readFileSync } from 'node:fs';

const docs = readFileSync(new URL('../../docs/scenes.md', import.meta.url), 'utf8');
const block = /## The file\n\n```json\n([^`]*)```/.exec(docs);
if (!block) throw new Error('docs/scenes.md: no example scene file under "## The file"');
const exampleText = block[1];

/** The example's text, its placeholder inline design replaced by `inlineDesign` (JSON text). */
export function exampleSceneText(inlineDesign: string): string {
  return exampleText.replace('{ "…inline design…" }', inlineDesign);
}

/**
 * The example's keys with `designs` and `keys` put over them (each key given replaces the
 * example's): a scene file as raw JSON.
 */
export function exampleScene(
  designs: unknown[],
  keys: Record<string, unknown> = {},
): Record<string, unknown> {
  return { ...JSON.parse(exampleSceneText('{}')), designs, ...keys } as Record<string, unknown>;
}

// The layers of web/ (docs/architecture.md "Layers") as data, and the lint rule that holds the
// sources to them: a module imports its own folder and the layers below its own; the folders
// of one layer are peers and do not import each other. The table is the one source: the rule
// reads it, and tests/unit/layers-rule.test.ts checks that docs/architecture.md lists the same
// layers and folders in the same order.
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository's root (this file is in eslint-rules/). */
export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** Bottom first: each layer may import the layers above it in this list, never below. */
export const LAYERS = [
  { name: 'dom', folders: ['web/dom'] },
  { name: 'design', folders: ['web/design'] },
  { name: 'core', folders: ['build/wasm', 'web/core'] },
  { name: 'engine', folders: ['web/engine'] },
  { name: 'scene', folders: ['web/scene'] },
  { name: 'share', folders: ['web/share'] },
  { name: 'steer', folders: ['web/steer'] },
  { name: 'worker', folders: ['web/worker'] },
  { name: 'render', folders: ['web/render'] },
  { name: 'views', folders: ['web/editor', 'web/preview'] },
  { name: 'host', folders: ['web/host'] },
  { name: 'features', folders: ['web/explore', 'web/scene-mode'] },
  { name: 'shell', folders: ['web/ui'] },
  { name: 'CLI', folders: ['web/cli'] },
];

/** The layer and folder of a repository-relative path (posix), or null outside the layers. */
export function placeOf(relative) {
  for (let rank = 0; rank < LAYERS.length; rank++) {
    for (const folder of LAYERS[rank].folders) {
      if (relative === folder || relative.startsWith(folder + '/')) {
        return { rank, layer: LAYERS[rank].name, folder };
      }
    }
  }
  return null;
}

const toPosix = (p) => p.split(path.sep).join('/');

/** Why an import from `fromRelative` of `specifier` breaks the layers, or null when it does not. */
export function layerViolation(fromRelative, specifier) {
  const from = placeOf(fromRelative);
  if (!from || !specifier.startsWith('.')) return null; // not layered, or a package
  const target = toPosix(
    path.posix.normalize(
      path.posix.join(path.posix.dirname(fromRelative), specifier.split('?')[0]),
    ),
  );
  const to = placeOf(target);
  const where = `${fromRelative} (layer ${from.layer})`;
  if (!to) {
    return `${where} imports '${specifier}', which is in no layer (docs/architecture.md "Layers")`;
  }
  if (to.folder === from.folder || to.rank < from.rank) return null;
  if (to.rank === from.rank) {
    return (
      `${where} imports '${specifier}' of ${to.folder}, a peer in the same layer: ` +
      `peers do not import each other (docs/architecture.md "Layers")`
    );
  }
  return (
    `${where} imports '${specifier}' (layer ${to.layer}), a layer above it: ` +
    `a layer imports only the layers below it (docs/architecture.md "Layers")`
  );
}

/** The ESLint rule: every static import, re-export and literal dynamic import is checked. */
const layersRule = {
  meta: {
    type: 'problem',
    docs: { description: 'imports follow the layers of docs/architecture.md' },
    schema: [],
  },
  create(context) {
    const fromRelative = toPosix(path.relative(ROOT, context.filename));
    if (!placeOf(fromRelative)) return {};
    const check = (source) => {
      if (!source || typeof source.value !== 'string') return;
      const message = layerViolation(fromRelative, source.value);
      if (message) context.report({ node: source, message });
    };
    return {
      ImportDeclaration: (node) => check(node.source),
      ExportNamedDeclaration: (node) => check(node.source),
      ExportAllDeclaration: (node) => check(node.source),
      ImportExpression: (node) => check(node.source.type === 'Literal' ? node.source : null),
    };
  },
};

/** The local plugin eslint.config.js registers (rule `hedgehog/layers`). */
export const layersPlugin = { rules: { layers: layersRule } };

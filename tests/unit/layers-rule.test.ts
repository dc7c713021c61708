// The layers the build enforces: the lint rule (eslint-rules/layers.mjs, as eslint.config.js
// enables it) refuses an import that climbs a layer or crosses to a peer, with a message naming
// both layers, and passes the imports that go down; docs/architecture.md's table lists the
// rule's layers and folders in the rule's order.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { ESLint } from 'eslint';
import { describe, expect, it } from 'vitest';
import { LAYERS, ROOT } from '../../eslint-rules/layers.mjs';

const eslint = new ESLint({ cwd: ROOT });

/** The layer rule's messages for `code` as the file `relative` (the project's own config). */
async function layerMessages(relative: string, code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath: path.join(ROOT, relative) });
  return result.messages.filter((m) => m.ruleId === 'hedgehog/layers').map((m) => m.message);
}

describe('the layer rule', () => {
  it('fails an import that climbs a layer, naming both layers', async () => {
    const messages = await layerMessages(
      'web/core/new-module.ts',
      "import type { App } from '../ui/app.js';\nexport type A = App;\n",
    );
    expect(messages).toHaveLength(1);
    expect(messages[0]).toContain('(layer core)');
    expect(messages[0]).toContain('(layer shell), a layer above it');
  });

  it('fails the back-arrows the tree had: engine to share, a feature to the shell', async () => {
    const engine = await layerMessages(
      'web/engine/design-document.ts',
      "export { decodeLink } from '../share/link.js';\n",
    );
    expect(engine).toEqual([expect.stringContaining('(layer share), a layer above it')]);
    const feature = await layerMessages(
      'web/explore/explore.ts',
      "export const shell = () => import('../ui/app.js');\n",
    );
    expect(feature).toEqual([expect.stringContaining('(layer shell), a layer above it')]);
  });

  it('fails an import between peers of one layer, and one outside every layer', async () => {
    const peers = await layerMessages(
      'web/scene-mode/scene-mode.ts',
      "import { Explore } from '../explore/explore.js';\nexport const e = Explore;\n",
    );
    expect(peers).toEqual([expect.stringContaining('a peer in the same layer')]);
    const outside = await layerMessages(
      'web/dom/dom.ts',
      "import data from '../../tests/fixtures/x.json';\nexport const d = data;\n",
    );
    expect(outside).toEqual([expect.stringContaining('which is in no layer')]);
  });

  it('passes imports that go down, within a folder, and of packages', async () => {
    const messages = await layerMessages(
      'web/ui/app.ts',
      [
        "import { Stage } from '../render/stage.js';",
        "import { element } from '../dom/dom.js';",
        "import { Messages } from './messages.js';",
        "import * as THREE from 'three';",
        "import url from '../../build/wasm/hedgehog-core.wasm?url';",
        'export const all = [Stage, element, Messages, THREE, url];',
      ].join('\n'),
    );
    expect(messages).toEqual([]);
  });

  it('leaves the tests and scripts out of the layers', async () => {
    expect(
      await layerMessages('tests/unit/x.test.ts', "export { App } from '../../web/ui/app.js';\n"),
    ).toEqual([]);
  });
});

describe("docs/architecture.md's layer table", () => {
  it('lists the rule’s layers and folders, bottom first', () => {
    const doc = readFileSync(path.join(ROOT, 'docs/architecture.md'), 'utf8');
    const section = doc.slice(
      doc.indexOf('## Layers'),
      doc.indexOf('\n## ', doc.indexOf('## Layers') + 1),
    );
    const rows = section
      .split('\n')
      .filter(
        (line) => line.startsWith('| ') && !line.startsWith('| layer') && !line.startsWith('| ---'),
      )
      .map((line) => line.split('|').map((cell) => cell.trim()));
    const table = rows.map(([, name, folders]) => ({
      name,
      folders: [...folders.matchAll(/`([^`]+)`/g)].map((m) => m[1].replace(/\/$/, '')),
    }));
    expect(table).toEqual(LAYERS.map(({ name, folders }) => ({ name, folders })));
  });
});

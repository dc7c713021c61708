// A scene's designs named by path found among the files opened with it in the browser
// (docs/scenes.md "Files and links"): by relative path where the browser gives one, else by
// file name; a missing path, a shipped preset's name or two files of one name refused with the
// path named, through the scene reader's key path.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

import { defaultDesign } from '../../web/design/defaults.js';
import { designToJson } from '../../web/design/serialize.js';
import {
  isPresetFile,
  openedDesignFiles,
  pathParts,
  resolveDesignPath,
  type OpenedFile,
} from '../../web/scene/design-files.js';
import { parseScene } from '../../web/scene/validate.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));

interface Fake extends OpenedFile {
  text: string;
}

const file = (name: string, text = '', webkitRelativePath = ''): Fake => ({
  name,
  text,
  webkitRelativePath,
});
const designText = designToJson({ ...defaultDesign(), name: 'dropped leaf' });

function scene(paths: string[]): unknown {
  return {
    format: 'hedgehog-scene',
    version: 1,
    designs: paths.map((design) => ({ design })),
    emitter: { shape: 'point', center: [0, 3, 0] },
    count: 3,
  };
}

describe('design paths among opened files', () => {
  it('normalises a path as the file system would', () => {
    expect(pathParts('./designs/../leaf.json')).toEqual(['leaf.json']);
    expect(pathParts('designs\\leaf.json')).toEqual(['designs', 'leaf.json']);
    expect(pathParts('../shared/leaf.json')).toEqual(['..', 'shared', 'leaf.json']);
  });

  it('finds a dropped file by its name, whatever folder the path gives', () => {
    const leaf = file('leaf.json');
    const files = [file('card.json'), leaf];
    expect(resolveDesignPath('designs/leaf.json', file('a.scene.json'), files)).toEqual({
      file: leaf,
    });
    expect(resolveDesignPath('../leaf.json', file('a.scene.json'), files)).toEqual({ file: leaf });
  });

  it('prefers the relative path where the browser gives one (a folder opened)', () => {
    const theScene = file('a.scene.json', '', 'yard/scenes/a.scene.json');
    const near = file('leaf.json', '', 'yard/scenes/leaf.json');
    const far = file('leaf.json', '', 'yard/designs/leaf.json');
    expect(resolveDesignPath('../designs/leaf.json', theScene, [near, far])).toEqual({
      file: far,
    });
    expect(resolveDesignPath('leaf.json', theScene, [near, far])).toEqual({ file: near });
    // Two files of the name and neither at the path: refused, both named.
    const both = resolveDesignPath('other/leaf.json', theScene, [near, far]);
    expect(both).toEqual({
      error: expect.stringMatching(
        /2 files named leaf\.json.*yard\/scenes\/leaf\.json.*yard\/designs/,
      ),
    });
  });

  it('reads the named designs into the scene; a missing one names its path and key', async () => {
    const read = (f: Fake) => Promise.resolve(f.text);
    const dropped = [file('leaf.json', designText), file('notes.txt', 'x')];
    const input = scene(['designs/leaf.json', 'designs/leaf.json']);
    const designs = await openedDesignFiles(input, file('s.scene.json'), dropped, read);
    expect(designs.used.map((f) => f.name)).toEqual(['leaf.json']);
    const { scene: parsed } = parseScene(input, designs);
    expect(parsed.designs.map((d) => d.design.name)).toEqual(['dropped leaf', 'dropped leaf']);
    expect(parsed.designs[0].source).toBe('designs/leaf.json');

    const alone = await openedDesignFiles(input, file('s.scene.json'), [], read);
    expect(() => parseScene(input, alone)).toThrow(
      /^designs\[0\]\.design: designs\/leaf\.json: not among the files opened with the scene: drop \(or pick\) the scene file together with the design files it names$/,
    );
  });

  it('says that a shipped preset file is not a design file to drop', async () => {
    const input = scene(['presets/leaf.json']);
    const designs = await openedDesignFiles(input, file('s.json'), [], () => Promise.resolve(''), [
      'leaf',
      'card',
    ]);
    expect(() => parseScene(input, designs)).toThrow(
      /designs\[0\]\.design: presets\/leaf\.json: not among the files.*leaf is a shipped preset.*\+ Preset…/,
    );
    // A design file of the same name elsewhere is the user's own: no preset hint.
    const own = scene(['designs/leaf.json']);
    const mine = await openedDesignFiles(own, file('s.json'), [], () => Promise.resolve(''), [
      'leaf',
    ]);
    expect(() => parseScene(own, mine)).toThrow(
      /not among the files opened with the scene: .* the design files it names$/,
    );
  });

  it('a shipped preset file dropped under the name is not taken for a design', async () => {
    const input = scene(['leaf.json']);
    const preset = readFileSync(join(ROOT, 'public', 'presets', 'leaf.json'), 'utf8');
    const designs = await openedDesignFiles(
      input,
      file('s.json'),
      [file('leaf.json', preset)],
      (f) => Promise.resolve(f.text),
    );
    expect(designs.used).toEqual([]);
    expect(() => parseScene(input, designs)).toThrow(
      /^designs\[0\]\.design: leaf\.json: leaf\.json is a shipped preset's file.*not a design file/,
    );
    // A design file is not taken for a preset.
    expect(isPresetFile(designText)).toBe(false);
  });

  it('a named file that is no design is refused with the design key', async () => {
    const input = scene(['leaf.json']);
    const dropped = [file('leaf.json', '{"name": "leaf", "mesh": "meshes/leaf.obj"')];
    const designs = await openedDesignFiles(input, file('s.json'), dropped, (f) =>
      Promise.resolve(f.text),
    );
    expect(() => parseScene(input, designs)).toThrow(/^designs\[0\]\.design: leaf\.json: /);
  });
});

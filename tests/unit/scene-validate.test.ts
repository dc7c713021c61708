// Scene files (formats.md "Scene file") refused with the key path of the bad value, designs
// named by file read through the caller's reader (its own path in the message), unknown keys
// listed; the defaults of a minimal scene.
import { describe, expect, it } from 'vitest';

import { defaultDesign } from '../../web/design/defaults.js';
import { designToJson } from '../../web/design/serialize.js';
import { MAX_SCENE_COUNT } from '../../web/scene/scene.js';
import { checkSceneObjects, parseScene } from '../../web/scene/validate.js';
import type { DesignFiles } from '../../web/scene/validate.js';

import { exampleSceneText } from '../support/example-scene.js';

const designText = designToJson(defaultDesign());
const files: DesignFiles = {
  read(name) {
    if (name === 'leaf.json') return designText;
    if (name === 'broken.json') return designText.replace('"mass": 0.0021', '"mass": -1');
    if (name === 'garbage.json') return '{ not json';
    throw new Error('no such file');
  },
};

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases poke at raw JSON
function sceneInput(): any {
  return JSON.parse(exampleSceneText(designText));
}

describe('a valid scene', () => {
  it('reads the example of docs/scenes.md, designs by file and inline', () => {
    const { scene, ignored } = parseScene(sceneInput(), files);
    expect(ignored).toEqual([]);
    expect(scene.designs.map((d) => [d.source, d.weight])).toEqual([
      ['leaf.json', 3],
      [null, 1],
    ]);
    expect(scene.designs[0].design.body.mass).toBe(0.0021);
    expect(scene.air.gust).toEqual({ seed: 3, intensity: [0.8, 0.3], band: [0.05, 2] });
    expect(scene.variation).toEqual({ tilt: 30, yaw: 180, spin: 2, throw: 0.3, size: 0.15 });
  });

  it('reads contact and the set: "settle" and none where absent', () => {
    const input = sceneInput();
    input.contact = 'stop';
    input.set = { mesh: 'yard/table.obj', scale: 0.01, up: 'z' };
    const { scene, ignored } = parseScene(input, files);
    expect(ignored).toEqual([]);
    expect(scene.contact).toBe('stop');
    expect(scene.set).toEqual({ mesh: 'yard/table.obj', scale: 0.01, up: 'z' });
    input.set = { mesh: 'table.glb' };
    expect(parseScene(input, files).scene.set).toEqual({ mesh: 'table.glb', scale: 1, up: 'y' });
  });

  it('gives the defaults of a minimal scene', () => {
    const { scene } = parseScene({
      designs: [{ design: JSON.parse(designText) }],
      emitter: { shape: 'point', center: [0, 3, 0] },
      count: 1,
    });
    expect(scene).toMatchObject({
      name: 'scene',
      release: [0, 0],
      seed: 0,
      ground: 0,
      duration: 10,
      fps: 60,
      variation: { tilt: 0, yaw: 0, spin: 0, throw: 0, size: 0 },
      air: { density: 1.225, wind: [0, 0, 0], gust: { intensity: [0, 0] } },
      contact: 'settle',
      set: null,
    });
    expect(scene.designs[0].weight).toBe(1);
  });

  it('lists keys it does not know, with their paths, and ignores them', () => {
    const input = sceneInput();
    input.cout = 3;
    input.emitter.radius = 2; // not a key of a box
    input.variation.wobble = 1;
    input.designs[0].colour = 'red';
    expect(parseScene(input, files).ignored.sort()).toEqual(
      ['cout', 'designs[0].colour', 'emitter.radius', 'variation.wobble'].sort(),
    );
  });

  it('reads disks (horizontal by default) and points', () => {
    const input = sceneInput();
    input.emitter = { shape: 'disk', center: [0, 5, 0], radius: 2 };
    expect(parseScene(input, files).scene.emitter).toEqual({
      shape: 'disk',
      center: [0, 5, 0],
      radius: 2,
      horizontal: true,
    });
  });
});

/** [what, change to the example scene, the message must contain]. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases poke at raw JSON
export const BAD_SCENES: [string, (s: any) => void, string][] = [
  [
    'not an object',
    (s) => Object.assign(s, { designs: 'leaf.json' }),
    'designs: expected an array',
  ],
  ['wrong format', (s) => (s.format = 'hedgehog-design'), 'format: expected "hedgehog-scene"'],
  ['unknown version', (s) => (s.version = 2), 'version: unsupported version 2'],
  ['count missing', (s) => delete s.count, 'count: missing'],
  ['count zero', (s) => (s.count = 0), 'count: 0'],
  ['count fractional', (s) => (s.count = 2.5), 'count: 2.5'],
  [
    'count over 5000',
    (s) => (s.count = MAX_SCENE_COUNT + 1),
    `count: 5001 objects, more than 5000`,
  ],
  ['count a string', (s) => (s.count = '20'), 'count: expected a number'],
  ['no designs', (s) => (s.designs = []), 'designs: expected at least one design'],
  ['designs missing', (s) => delete s.designs, 'designs: missing'],
  ['design missing', (s) => delete s.designs[1].design, 'designs[1].design: missing'],
  [
    'design file missing',
    (s) => (s.designs[0].design = 'nowhere.json'),
    'designs[0].design: nowhere.json: no such file',
  ],
  [
    'design file invalid',
    (s) => (s.designs[0].design = 'broken.json'),
    'designs[0].design: broken.json: body.mass',
  ],
  [
    'design file not JSON',
    (s) => (s.designs[0].design = 'garbage.json'),
    'designs[0].design: garbage.json:',
  ],
  [
    'inline design invalid',
    (s) => (s.designs[1].design.body.mass = 0),
    'designs[1].design.body.mass:',
  ],
  [
    'inline design bad tensor',
    (s) =>
      (s.designs[1].design.body.inertia = [
        [1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    'designs[1].design.body.inertia: not positive definite',
  ],
  ['weight zero', (s) => (s.designs[0].weight = 0), 'designs[0].weight: 0 must be in (0, 1e6]'],
  [
    'weight a string',
    (s) => (s.designs[0].weight = 'a lot'),
    'designs[0].weight: expected a number',
  ],
  [
    'material unknown',
    (s) => (s.designs[0].material = 'wood'),
    'designs[0].material: expected "thin" or "solid"',
  ],
  ['emitter missing', (s) => delete s.emitter, 'emitter: missing'],
  [
    'emitter shape unknown',
    (s) => (s.emitter.shape = 'cone'),
    'emitter.shape: expected "box", "disk" or "point"',
  ],
  [
    'emitter centre short',
    (s) => (s.emitter.center = [0, 4]),
    'emitter.center: expected 3 numbers',
  ],
  [
    'emitter centre NaN',
    (s) => (s.emitter.center = [0, 'x', 0]),
    'emitter.center[1]: expected a number',
  ],
  ['box size negative', (s) => (s.emitter.size = [1, -1, 1]), 'emitter.size[1]: -1'],
  ['box size missing', (s) => delete s.emitter.size, 'emitter.size: missing'],
  [
    'disk radius missing',
    (s) => (s.emitter = { shape: 'disk', center: [0, 4, 0] }),
    'emitter.radius: missing',
  ],
  [
    'disk radius negative',
    (s) => (s.emitter = { shape: 'disk', center: [0, 4, 0], radius: -2 }),
    'emitter.radius: -2 is out of range',
  ],
  [
    'disk horizontal not boolean',
    (s) => (s.emitter = { shape: 'disk', center: [0, 4, 0], radius: 1, horizontal: 'yes' }),
    'emitter.horizontal: expected true or false',
  ],
  [
    'box under the ground',
    (s) => (s.emitter.size = [3, 9, 3]),
    'emitter: reaches down to y = -0.5 m, at or under the ground',
  ],
  [
    'point on the ground',
    (s) => (s.emitter = { shape: 'point', center: [0, 0, 0] }),
    'emitter: reaches down to y = 0 m',
  ],
  [
    'vertical disk under the ground',
    (s) => (s.emitter = { shape: 'disk', center: [0, 1, 0], radius: 2, horizontal: false }),
    'emitter: reaches down to y = -1 m',
  ],
  [
    'emitter under a raised ground',
    (s) => (s.ground = 5),
    'emitter: reaches down to y = 3.75 m, at or under the ground (y = 5 m)',
  ],
  [
    'release reversed',
    (s) => (s.release = [3, 1]),
    'release[1]: 1 is before the first release time 3 s',
  ],
  ['release negative', (s) => (s.release = [-1, 1]), 'release[0]: -1 must be at least 0 s'],
  [
    'release after the end',
    (s) => (s.release = [0, 12]),
    'release[1]: 12 must be before the end of the scene',
  ],
  ['release one number', (s) => (s.release = [1]), 'release: expected 2 numbers'],
  ['seed fractional', (s) => (s.seed = 1.5), 'seed: 1.5 is not an integer'],
  ['seed negative', (s) => (s.seed = -1), 'seed: -1 is out of range'],
  ['seed too large', (s) => (s.seed = 2 ** 32), 'seed: 4294967296 is out of range'],
  [
    'tilt over 180',
    (s) => (s.variation.tilt = 181),
    'variation.tilt: 181 is out of range, must be in [0, 180]',
  ],
  ['yaw negative', (s) => (s.variation.yaw = -5), 'variation.yaw: -5 is out of range'],
  ['spin negative', (s) => (s.variation.spin = -1), 'variation.spin: -1'],
  ['throw too fast', (s) => (s.variation.throw = 1000), 'variation.throw: 1000'],
  [
    'size too large',
    (s) => (s.variation.size = 0.95),
    'variation.size: 0.95 is out of range, must be in [0, 0.9]',
  ],
  ['size a string', (s) => (s.variation.size = '10%'), 'variation.size: expected a number'],
  ['variation not an object', (s) => (s.variation = [1, 2]), 'variation: expected an object'],
  ['density negative', (s) => (s.air.density = -1), 'air.density: -1 is out of range'],
  ['wind short', (s) => (s.air.wind = [1, 0]), 'air.wind: expected 3 numbers'],
  [
    'wind too fast',
    (s) => (s.air.wind = [200, 0, 0]),
    'air.wind: [200, 0, 0] (length 200) is out of range',
  ],
  ['gust seed fractional', (s) => (s.air.gust.seed = 0.5), 'air.gust.seed: 0.5 is not an integer'],
  [
    'gust intensity negative',
    (s) => (s.air.gust.intensity = [-1, 0]),
    'air.gust.intensity[0]: -1 is out of range',
  ],
  [
    'gust band reversed',
    (s) => (s.air.gust.band = [2, 1]),
    'air.gust.band: [2, 1] is out of range',
  ],
  ['duration zero', (s) => (s.duration = 0), 'duration: 0 is out of range'],
  ['fps zero', (s) => (s.fps = 0), 'fps: 0 is out of range'],
  ['ground a string', (s) => (s.ground = 'low'), 'ground: expected a number'],
  ['name not a string', (s) => (s.name = 3), 'name: expected a string'],
  ['contact unknown', (s) => (s.contact = 'bounce'), 'contact: expected "stop" or "settle"'],
  ['set without a mesh', (s) => (s.set = { scale: 1 }), 'set.mesh: missing'],
  ['set mesh empty', (s) => (s.set = { mesh: '' }), 'set.mesh: expected a file name'],
  ['set scale zero', (s) => (s.set = { mesh: 'a.obj', scale: 0 }), 'set.scale: 0 must be in'],
  ['set up x', (s) => (s.set = { mesh: 'a.obj', up: 'x' }), 'set.up: expected "y" or "z"'],
];

describe('bad scenes', () => {
  it.each(BAD_SCENES)('%s', (_what, change, message) => {
    const input = sceneInput();
    change(input);
    expect(() => parseScene(input, files)).toThrow(message);
  });

  it('a scene that is not an object', () => {
    expect(() => parseScene([1, 2], files)).toThrow('expected an object, got an array');
  });

  it('designs by file need a file reader', () => {
    expect(() => parseScene(sceneInput())).toThrow(
      'designs[0].design: leaf.json: design files cannot be read here',
    );
  });

  it('sizes whose scaled body leaves the design limits', () => {
    const input = sceneInput();
    input.designs[1].design.body.mass = 1.3e-7; // at s = 0.5 a thin body weighs 3.25e-8 kg < 1e-7
    input.variation.size = 0.5;
    const { scene } = parseScene(input, files);
    expect(() => checkSceneObjects(scene, ['thin', 'thin'])).toThrow(
      'variation.size: designs[1] as an object of size 0.5: body.mass: 3.25e-08 is out of range',
    );
    input.variation.size = 0.1;
    expect(() => checkSceneObjects(parseScene(input, files).scene, ['thin', 'thin'])).not.toThrow();
  });

  it('a run too long for the design step', () => {
    const input = sceneInput();
    input.designs[1].design.sim.dt = 1e-6;
    input.duration = 3000;
    input.fps = 1000;
    const { scene } = parseScene(input, files);
    expect(() => checkSceneObjects(scene, ['thin', 'thin'])).toThrow(
      /designs\[1\] as an object of size .*steps in a run/,
    );
  });
});

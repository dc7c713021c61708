// Reading a scene file (formats.md "Scene file", format version 1) from untrusted input: every
// key checked, missing keys given their defaults, and InputError naming the key path of the
// first bad value (`emitter.size[1]: …`, `designs[0].design.body.mass: …`). The air, ground,
// duration and fps are read with the design's own checks (the limits table, sim-layout.ts).
// Keys this version does not know are ignored and listed (the CLI warns of them).
import { InputError } from '../design/errors.js';
import { parseJsonText } from '../design/json-text.js';
import { readLayoutValue } from '../design/layout-values.js';
import {
  describe,
  fail,
  indexPath,
  keyPath,
  own,
  readArray,
  readNumber,
  readNumbers,
  readObject,
  readString,
  type JsonObject,
} from '../design/readers.js';
import { CONTACT_MODES, layoutField } from '../design/sim-layout.js';
import type { ContactMode } from '../design/sim-layout.js';
import type { Design, Vec3 } from '../design/types.js';
import { parseDesign } from '../design/validate.js';
import { emitterBottom } from './emitter.js';
import type { ObjectDraw } from './objects.js';
import { objectDesign } from './objects.js';
import type {
  BodyKind,
  Emitter,
  Scene,
  SceneAir,
  SceneDesign,
  SceneGust,
  SceneSet,
  Variation,
} from './scene.js';
import { MAX_SCENE_COUNT } from './scene.js';

const FORMAT = 'hedgehog-scene';
const VERSION = 1;

/** Largest tilt and yaw, degrees; spin, rad/s; throw, m/s; size (s stays ≥ 0.1). */
export const VARIATION_LIMITS: Readonly<Record<keyof Variation, number>> = Object.freeze({
  tilt: 180,
  yaw: 180,
  spin: 100,
  throw: 100,
  size: 0.9,
});

/** Most designs one scene draws from. */
export const MAX_SCENE_DESIGNS = 64;

/** The design files a scene names (paths relative to the scene file). */
export interface DesignFiles {
  /** The file's text; throws (any error, its message shown) where it cannot be read. */
  read(name: string): string;
}

export interface SceneReading {
  scene: Scene;
  /** Key paths of keys this version does not know (ignored). */
  ignored: string[];
}

type Get = (key: string) => unknown;

/** An object's reader that records which keys were asked for, to list the others. */
function section(value: unknown, path: string, ignored: string[], known: string[]): Get {
  const object: JsonObject = value === undefined ? {} : readObject(value, path);
  for (const key of Object.keys(object)) if (!known.includes(key)) ignored.push(keyPath(path, key));
  return (key) => own(object, key);
}

function layoutKey<T>(key: string, value: unknown, path: string, fallback?: T): T {
  const f = layoutField(key);
  if (!f) throw new Error(`sim-layout.ts has no field ${key}`);
  if (value === undefined) {
    if (fallback !== undefined) return structuredClone(fallback);
    const d = f.defaults;
    return (f.length === 1 ? d[0] : [...d]) as T;
  }
  return readLayoutValue(f, value, path) as T;
}

function inRange(value: unknown, path: string, min: number, max: number, fallback: number): number {
  if (value === undefined) return fallback;
  const x = readNumber(value, path);
  if (!(x >= min && x <= max)) fail(path, `${x} is out of range, must be in [${min}, ${max}]`);
  return x;
}

function integer(value: unknown, path: string, min: number, max: number, fallback: number): number {
  if (value === undefined) return fallback;
  const x = readNumber(value, path);
  if (!Number.isInteger(x)) fail(path, `${x} is not an integer`);
  if (x < min || x > max)
    fail(path, `${x} is out of range, must be an integer in [${min}, ${max}]`);
  return x;
}

/** A position: three finite numbers within the design's position range. */
function readPoint(value: unknown, path: string): Vec3 {
  if (value === undefined) fail(path, 'missing');
  return layoutKey<Vec3>('initial.position', value, path);
}

/** `designs[i].design` given inline or by file name, parsed as a design file. */
function readDesignRef(
  value: unknown,
  path: string,
  files: DesignFiles | undefined,
): [Design, string | null, unknown] {
  if (typeof value === 'string') {
    if (value === '') fail(path, 'expected a file name or an inline design');
    if (!files) fail(path, `${value}: design files cannot be read here; give the design inline`);
    let text: string;
    try {
      text = files.read(value);
    } catch (error) {
      fail(path, `${value}: ${(error as Error).message}`);
    }
    try {
      const input = parseJsonText(text, 'design');
      return [parseDesign(input), value, input];
    } catch (error) {
      if (!(error instanceof InputError)) throw error;
      fail(path, `${value}: ${error.message}`);
    }
  }
  if (value === undefined) fail(path, 'missing (a design file name or an inline design)');
  const object = readObject(value, path);
  try {
    return [parseDesign(object), null, object];
  } catch (error) {
    if (!(error instanceof InputError)) throw error;
    const inner = error.path === '' ? path : keyPath(path, error.path);
    const detail = error.path === '' ? error.message : error.message.slice(error.path.length + 2);
    throw InputError.at(inner, detail);
  }
}

function readDesigns(
  value: unknown,
  files: DesignFiles | undefined,
  ignored: string[],
): SceneDesign[] {
  if (value === undefined) fail('designs', 'missing (at least one design)');
  const list = readArray(value, 'designs');
  if (list.length === 0) fail('designs', 'expected at least one design');
  if (list.length > MAX_SCENE_DESIGNS) {
    fail('designs', `${list.length} designs, at most ${MAX_SCENE_DESIGNS}`);
  }
  return list.map((entry, i) => {
    const path = indexPath('designs', i);
    const get = section(entry, path, ignored, ['design', 'weight', 'material']);
    const [design, source, input] = readDesignRef(get('design'), keyPath(path, 'design'), files);
    const weightPath = keyPath(path, 'weight');
    const weight = get('weight') === undefined ? 1 : readNumber(get('weight'), weightPath);
    if (!(weight > 0 && weight <= 1e6)) fail(weightPath, `${weight} must be in (0, 1e6]`);
    const material = get('material');
    const out: SceneDesign = { source, design, input, weight };
    if (material !== undefined) {
      if (material !== 'thin' && material !== 'solid') {
        fail(keyPath(path, 'material'), `expected "thin" or "solid", got ${describe(material)}`);
      }
      out.material = material;
    }
    return out;
  });
}

function readEmitter(value: unknown, ignored: string[]): Emitter {
  if (value === undefined) fail('emitter', 'missing');
  const object = readObject(value, 'emitter');
  const shape = own(object, 'shape');
  const known: Record<string, string[]> = {
    box: ['shape', 'center', 'size'],
    disk: ['shape', 'center', 'radius', 'horizontal'],
    point: ['shape', 'center'],
  };
  if (typeof shape !== 'string' || !Object.hasOwn(known, shape)) {
    fail('emitter.shape', `expected "box", "disk" or "point", got ${describe(shape)}`);
  }
  const get = section(object, 'emitter', ignored, known[shape]);
  const center = readPoint(get('center'), 'emitter.center');
  if (shape === 'point') return { shape, center };
  if (shape === 'box') {
    if (get('size') === undefined) fail('emitter.size', 'missing');
    const size = readNumbers(get('size'), 'emitter.size', 3) as Vec3;
    size.forEach((x, i) => {
      if (!(x >= 0 && x <= 1e4)) fail(indexPath('emitter.size', i), `${x} must be in [0, 10000] m`);
    });
    return { shape, center, size };
  }
  if (get('radius') === undefined) fail('emitter.radius', 'missing');
  const radius = inRange(get('radius'), 'emitter.radius', 0, 1e4, 0);
  const flag = get('horizontal');
  if (flag !== undefined && typeof flag !== 'boolean') {
    fail('emitter.horizontal', `expected true or false, got ${describe(flag)}`);
  }
  return { shape: 'disk', center, radius, horizontal: flag ?? true };
}

function readVariation(value: unknown, ignored: string[]): Variation {
  const keys = Object.keys(VARIATION_LIMITS) as (keyof Variation)[];
  const get = section(value, 'variation', ignored, keys);
  const variation = {} as Variation;
  for (const key of keys) {
    variation[key] = inRange(get(key), `variation.${key}`, 0, VARIATION_LIMITS[key], 0);
  }
  return variation;
}

function readAir(value: unknown, ignored: string[]): SceneAir {
  const get = section(value, 'air', ignored, ['density', 'wind', 'gust']);
  const getGust = section(get('gust'), 'air.gust', ignored, ['seed', 'intensity', 'band']);
  const gust: SceneGust = {
    seed: layoutKey('air.gust.seed', getGust('seed'), 'air.gust.seed'),
    intensity: layoutKey('air.gust.intensity', getGust('intensity'), 'air.gust.intensity'),
    band: layoutKey('air.gust.band', getGust('band'), 'air.gust.band'),
  };
  return {
    density: layoutKey('air.density', get('density'), 'air.density'),
    wind: layoutKey('air.wind', get('wind'), 'air.wind'),
    gust,
  };
}

function readRelease(value: unknown, duration: number): [number, number] {
  if (value === undefined) return [0, 0];
  const [first, last] = readNumbers(value, 'release', 2);
  if (first < 0) fail('release[0]', `${first} must be at least 0 s`);
  if (last < first) fail('release[1]', `${last} is before the first release time ${first} s`);
  if (last >= duration) {
    fail('release[1]', `${last} must be before the end of the scene (duration ${duration} s)`);
  }
  return [first, last];
}

const TOP_KEYS = [
  'format',
  'version',
  'name',
  'designs',
  'emitter',
  'count',
  'release',
  'seed',
  'variation',
  'air',
  'ground',
  'duration',
  'fps',
  'contact',
  'set',
];

/** Largest scale of a set's file units to metres. */
export const MAX_SET_SCALE = 1e4;

/** `contact`: "settle" where absent (formats.md: the default of a scene). */
function readContact(value: unknown): ContactMode {
  if (value === undefined) return 'settle';
  if (typeof value !== 'string' || !(CONTACT_MODES as readonly string[]).includes(value)) {
    fail('contact', `expected "stop" or "settle", got ${describe(value)}`);
  }
  return value as ContactMode;
}

/** `set`: {"mesh": file, "scale": 1, "up": "y"}, or null where absent. */
function readSet(value: unknown, ignored: string[]): SceneSet | null {
  if (value === undefined || value === null) return null;
  const get = section(value, 'set', ignored, ['mesh', 'scale', 'up']);
  const mesh = get('mesh');
  if (mesh === undefined) fail('set.mesh', 'missing (the set mesh file, relative to the scene)');
  const name = readString(mesh, 'set.mesh');
  if (name === '') fail('set.mesh', 'expected a file name');
  const scale = get('scale') === undefined ? 1 : readNumber(get('scale'), 'set.scale');
  if (!(scale > 0 && scale <= MAX_SET_SCALE)) {
    fail('set.scale', `${scale} must be in (0, ${MAX_SET_SCALE}]`);
  }
  const up = get('up') ?? 'y';
  if (up !== 'y' && up !== 'z') fail('set.up', `expected "y" or "z", got ${describe(up)}`);
  return { mesh: name, scale, up };
}

/**
 * A checked scene from a parsed JSON value. `files` reads the designs named by file (absent:
 * only inline designs are accepted). Throws InputError naming the key path.
 */
export function parseScene(input: unknown, files?: DesignFiles): SceneReading {
  const ignored: string[] = [];
  const get = section(readObject(input, ''), '', ignored, TOP_KEYS);
  const format = get('format');
  if (format !== undefined && format !== FORMAT) fail('format', `expected "${FORMAT}"`);
  const version = get('version');
  if (version !== undefined && version !== VERSION) {
    fail(
      'version',
      `unsupported version ${String(version)} (this Hedgehog reads version ${VERSION})`,
    );
  }
  const name = get('name') === undefined ? 'scene' : readString(get('name'), 'name');
  const count = get('count');
  if (count === undefined) fail('count', 'missing (the number of objects)');
  const n = readNumber(count, 'count');
  if (!Number.isInteger(n) || n < 1)
    fail('count', `${n} must be a whole number of objects, at least 1`);
  if (n > MAX_SCENE_COUNT) fail('count', `${n} objects, more than ${MAX_SCENE_COUNT}`);
  const duration = layoutKey<number>('sim.duration', get('duration'), 'duration');
  const fps = layoutKey<number>('sim.fps', get('fps'), 'fps');
  const ground = layoutKey<number>('sim.ground', get('ground'), 'ground');
  const emitter = readEmitter(get('emitter'), ignored);
  const bottom = emitterBottom(emitter);
  if (!(bottom > ground)) {
    fail('emitter', `reaches down to y = ${bottom} m, at or under the ground (y = ${ground} m)`);
  }
  const scene: Scene = {
    format: FORMAT,
    version: VERSION,
    name,
    designs: readDesigns(get('designs'), files, ignored),
    emitter,
    count: n,
    release: readRelease(get('release'), duration),
    seed: integer(get('seed'), 'seed', 0, 2 ** 32 - 1, 0),
    variation: readVariation(get('variation'), ignored),
    air: readAir(get('air'), ignored),
    ground,
    duration,
    fps,
    contact: readContact(get('contact')),
    set: readSet(get('set'), ignored),
  };
  return { scene, ignored };
}

/** parseScene of JSON text (too large, too deep or malformed text refused, path ''). */
export function parseSceneText(text: string, files?: DesignFiles): SceneReading {
  return parseScene(parseJsonText(text, 'scene'), files);
}

/**
 * Checks that every design makes valid objects at the extremes of the scene's sizes (the
 * scaled mass, inertia, added mass and mesh scale within the design limits; the longest run's
 * step count): the object design at s = 1 ± size, released at the first release time, is
 * read back through parseDesign. InputError at `designs[j]` (or `variation.size`).
 */
export function checkSceneObjects(scene: Scene, kinds: readonly BodyKind[]): void {
  const sizes = [...new Set([1 - scene.variation.size, 1 + scene.variation.size])];
  scene.designs.forEach((entry, j) => {
    for (const size of sizes) {
      const draw: ObjectDraw = {
        index: 0,
        design: j,
        size,
        release: scene.release[0],
        initial: { ...entry.design.initial, position: [...scene.emitter.center] },
      };
      try {
        parseDesign(objectDesign(scene, draw, kinds[j]));
      } catch (error) {
        if (!(error instanceof InputError)) throw error;
        const path = size === 1 ? indexPath('designs', j) : 'variation.size';
        const named = entry.source ? ` (${entry.source})` : '';
        fail(path, `designs[${j}]${named} as an object of size ${size}: ${error.message}`);
      }
    }
  });
}

// A scene as a USD stage in text form (.usda; formats.md "Contact, sets, USD, shards"), written
// as a sequence of chunks (one per prototype, one per object) so that a caller can stream it to
// disk: one `Xform` per object under /Scene/Objects (obj_0001 …: object index + 1), instanceable,
// referencing its design's prototype under /Scene/Prototypes (an Xform holding the design's
// mesh before body.meshScale); per object time-sampled xformOp:translate (double3),
// xformOp:orient (quatf) and xformOp:scale (its meshScale), one sample per usable frame at time
// code (release + t)·fps, held before the first sample and after the last, and its visibility
// "invisible" from 0 until its release; the set (where given) as a mesh at /Scene/Set. Stage
// metadata: timeCodesPerSecond = framesPerSecond = fps, startTimeCode 0, endTimeCode
// duration·fps, metersPerUnit 1, upAxis "Y", defaultPrim "Scene". Knows nothing of three.js.
import type { Trajectory } from '../design/trajectory.js';
import type { ExportMesh } from './gltf-binary.js';
import { placeholderMesh } from './gltf-binary.js';
import { isKeyFrame } from './gltf-export.js';
import { DESIGN_COLOURS } from './scene-gltf.js';

export interface SceneUsdDesign {
  name: string;
  /** The design's mesh before body.meshScale (body frame, m); null: a placeholder. */
  mesh: ExportMesh | null;
}

export interface SceneUsdObject {
  /** The object's number in the scene, 0 … count − 1 (its prim is obj_<index + 1>). */
  index: number;
  /** Index into the designs. */
  design: number;
  /** Its body.meshScale. */
  scale: number;
  /** Scene time of its release (its first frame), s. */
  release: number;
  /** Frames in the object's own time (0 at release). */
  trajectory: Trajectory;
}

/** customLayerData entries: strings and integers. */
export type LayerData = Readonly<Record<string, string | number>>;

/** The stage's metadata, shared by a scene's layer and a root layer over shards. */
export interface StageMetadata {
  name: string;
  fps: number;
  /** s. */
  duration: number;
  /** Written as the layer's customLayerData (identifiers as keys). */
  layerData?: LayerData;
}

export interface SceneUsdStage extends StageMetadata {
  designs: readonly SceneUsdDesign[];
  objects: Iterable<SceneUsdObject>;
  /** The static set in scene coordinates (m); absent or null: none (no /Scene/Set). */
  set?: ExportMesh | null;
}

/** A USD string literal. */
export function usdString(text: string): string {
  const escaped = text
    .replace(/[\\"]/g, (c) => `\\${c}`)
    .replace(/\n/g, '\\n')
    .replace(/\t/g, '\\t')
    // eslint-disable-next-line no-control-regex -- other control characters are dropped
    .replace(/[\u0000-\u001f\u007f]/g, '');
  return `"${escaped}"`;
}

/** A double as USD reads it back exactly (shortest round-trip digits). */
function double(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

/** A float as USD reads it back to the same float32: the fewest digits that do. */
function float(x: number): string {
  const f = Math.fround(x);
  if (Object.is(f, -0)) return '-0';
  for (let p = 6; p < 9; p++) {
    const text = String(Number(f.toPrecision(p)));
    if (Math.fround(Number(text)) === f) return text;
  }
  return String(Number(f.toPrecision(9)));
}

/** The prim name of object `index` (0-based): obj_0001 … */
export function objectPrimName(index: number): string {
  return `obj_${String(index + 1).padStart(4, '0')}`;
}

/** The prim name of design j: design_<j + 1>_<its name as an identifier>. */
export function prototypePrimName(j: number, name: string): string {
  const word = name.replace(/[^A-Za-z0-9_]+/g, '_').replace(/^_+|_+$/g, '');
  return word ? `design_${j + 1}_${word}` : `design_${j + 1}`;
}

/** The stage metadata lines of a scene's layer (without its customLayerData). */
function metadataLines(stage: StageMetadata): string[] {
  return [
    `defaultPrim = "Scene"`,
    `doc = ${usdString(`Hedgehog scene "${stage.name}"`)}`,
    `endTimeCode = ${double(stage.duration * stage.fps)}`,
    `framesPerSecond = ${double(stage.fps)}`,
    `metersPerUnit = 1`,
    `startTimeCode = 0`,
    `timeCodesPerSecond = ${double(stage.fps)}`,
    `upAxis = "Y"`,
  ];
}

/** `#usda 1.0` and the layer's metadata: its customLayerData, then `lines` sorted. */
function composeHeader(lines: readonly string[], data: LayerData | undefined): string {
  const all = [...lines].sort();
  const entries = Object.entries(data ?? {});
  if (entries.length > 0) {
    const items = entries.map(([key, value]) => {
      if (!/^[A-Za-z_][A-Za-z0-9_]*$/.test(key)) throw new Error(`USD: layer data key ${key}`);
      return typeof value === 'string'
        ? `        string ${key} = ${usdString(value)}\n`
        : `        int ${key} = ${value}\n`;
    });
    all.unshift(`customLayerData = {\n${items.join('')}    }`);
  }
  return `#usda 1.0\n(\n${all.map((l) => `    ${l}\n`).join('')})\n\n`;
}

/** The layer's opening: `#usda 1.0` and its metadata. */
export function layerHeader(stage: StageMetadata): string {
  return composeHeader(metadataLines(stage), stage.layerData);
}

/** A layer's metadata as layerHeader writes it: its lines, and its customLayerData. */
export interface LayerHeader {
  lines: string[];
  data: Record<string, string | number>;
}

/** The metadata at the start of a layer written by layerHeader; null where there is none. */
export function parseLayerHeader(text: string): LayerHeader | null {
  const block = /^#usda 1\.0\n\(\n([\s\S]*?)\n\)\n/.exec(text);
  if (!block) return null;
  const lines: string[] = [];
  const data: Record<string, string | number> = {};
  const body = block[1].split('\n');
  for (let i = 0; i < body.length; i++) {
    const line = body[i];
    if (line === '    customLayerData = {') {
      for (i++; i < body.length && body[i] !== '    }'; i++) {
        const item = /^ {8}(string|int) ([A-Za-z_][A-Za-z0-9_]*) = (.*)$/.exec(body[i]);
        if (!item) return null;
        data[item[2]] = item[1] === 'int' ? Number(item[3]) : JSON.parse(item[3]);
      }
    } else if (/^ {4}\S/.test(line)) {
      lines.push(line.slice(4));
    } else {
      return null;
    }
  }
  return { lines, data };
}

/** A Mesh prim's body (points, faces, extent, colour), at `indent`. */
function meshBody(mesh: ExportMesh, colour: readonly number[], indent: string): string {
  const vertexCount = mesh.vertices.length / 3;
  const points: string[] = [];
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < vertexCount; v++) {
    const p = [0, 1, 2].map((a) => Math.fround(mesh.vertices[3 * v + a]));
    p.forEach((x, a) => {
      min[a] = Math.min(min[a], x);
      max[a] = Math.max(max[a], x);
    });
    points.push(`(${p.map(float).join(', ')})`);
  }
  const indices: number[] = [];
  for (let i = 0; i < mesh.triangles.length; i++) {
    const index = mesh.triangles[i];
    if (!(index >= 0 && index < vertexCount))
      throw new Error('USD: a triangle refers to no vertex');
    indices.push(index);
  }
  const triangles = mesh.triangles.length / 3;
  const extent =
    vertexCount > 0 ? `(${min.map(float).join(', ')}), (${max.map(float).join(', ')})` : '';
  return [
    `float3[] extent = [${extent}]`,
    `int[] faceVertexCounts = [${new Array(triangles).fill(3).join(', ')}]`,
    `int[] faceVertexIndices = [${indices.join(', ')}]`,
    `point3f[] points = [${points.join(', ')}]`,
    `color3f[] primvars:displayColor = [(${colour.slice(0, 3).map(float).join(', ')})] (`,
    `    interpolation = "constant"`,
    `)`,
    `uniform bool doubleSided = true`,
    `uniform token orientation = "rightHanded"`,
    `uniform token subdivisionScheme = "none"`,
  ]
    .map((line) => `${indent}${line}\n`)
    .join('');
}

/** A design's prototype: an Xform holding its mesh. */
function prototypePrim(design: SceneUsdDesign, j: number): string {
  const colour = DESIGN_COLOURS[j % DESIGN_COLOURS.length];
  return (
    `        def Xform "${prototypePrimName(j, design.name)}" (\n` +
    `            doc = ${usdString(design.name)}\n` +
    `        )\n        {\n` +
    `            def Mesh "mesh"\n            {\n` +
    meshBody(design.mesh ?? placeholderMesh(), colour, '                ') +
    `            }\n        }\n`
  );
}

/** An object's samples: usable frames, time codes strictly increasing (a later frame at the
 *  same code replaces the one before it, so that the landing stays the last sample). */
function objectSamples(object: SceneUsdObject, fps: number) {
  const codes: number[] = [];
  const frames: Trajectory['frames'] = [];
  for (const frame of object.trajectory.frames) {
    if (!isKeyFrame(frame)) continue;
    const code = (object.release + frame.t) * fps;
    if (codes.length > 0 && code <= codes[codes.length - 1]) {
      codes.pop();
      frames.pop();
    }
    codes.push(code);
    frames.push(frame);
  }
  if (frames.length === 0) throw new Error(`USD: object ${object.index} has no finite frame`);
  return { codes, frames };
}

/** An object's Xform prim. */
function objectPrim(object: SceneUsdObject, stage: SceneUsdStage, prototypes: string[]): string {
  const { codes, frames } = objectSamples(object, stage.fps);
  const prototype = prototypes[object.design];
  if (prototype === undefined) throw new Error(`USD: object ${object.index} has no design`);
  const at = '                ';
  const translate = frames.map(
    (f, k) => `${at}${double(codes[k])}: (${f.position.map(double).join(', ')}),\n`,
  );
  const orient = frames.map((f, k) => {
    const [x, y, z, w] = f.orientation;
    // The JSON's digits (USD rounds them to float): a third of the time of the shortest
    // float digits, for a fifth more text.
    return `${at}${double(codes[k])}: (${double(w)}, ${double(x)}, ${double(y)}, ${double(z)}),\n`;
  });
  const s = float(object.scale);
  const first = double(codes[0]);
  const last = double(codes[codes.length - 1]);
  const scaleKeys = codes.length > 1 ? [first, last] : [first];
  const visibility =
    codes[0] > 0
      ? `            token visibility.timeSamples = {\n${at}0: "invisible",\n${at}${first}: "inherited",\n            }\n`
      : `            token visibility = "inherited"\n`;
  return (
    `        def Xform "${objectPrimName(object.index)}" (\n` +
    `            instanceable = true\n` +
    `            prepend references = </Scene/Prototypes/${prototype}>\n` +
    `        )\n        {\n` +
    visibility +
    `            double3 xformOp:translate.timeSamples = {\n${translate.join('')}            }\n` +
    `            quatf xformOp:orient.timeSamples = {\n${orient.join('')}            }\n` +
    `            float3 xformOp:scale.timeSamples = {\n` +
    scaleKeys.map((code) => `${at}${code}: (${s}, ${s}, ${s}),\n`).join('') +
    `            }\n` +
    `            uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:orient", "xformOp:scale"]\n` +
    `        }\n`
  );
}

/** The .usda text of the scene, chunk by chunk (join them, or write each as it comes). */
export function* sceneUsdaChunks(stage: SceneUsdStage): Generator<string> {
  yield layerHeader(stage);
  yield `def Xform "Scene"\n{\n`;
  const prototypes = stage.designs.map((d, j) => prototypePrimName(j, d.name));
  yield `    def Scope "Prototypes"\n    {\n        token visibility = "invisible"\n\n`;
  for (const [j, design] of stage.designs.entries()) yield prototypePrim(design, j);
  yield `    }\n\n`;
  if (stage.set) {
    yield `    def Mesh "Set"\n    {\n${meshBody(stage.set, [0.5, 0.5, 0.5], '        ')}    }\n\n`;
  }
  yield `    def Scope "Objects"\n    {\n`;
  for (const object of stage.objects) yield objectPrim(object, stage, prototypes);
  yield `    }\n}\n`;
}

/**
 * A root layer over other layers (the shards of a scene): `lines` (a shard's metadata, as
 * parseLayerHeader reads it), `data` as its customLayerData and the sublayers by asset path
 * (relative to the root layer's folder), strongest first.
 */
export function rootLayer(
  lines: readonly string[],
  data: LayerData,
  sublayers: readonly string[],
): string {
  const paths = sublayers.map((path) => {
    if (path.includes('@')) throw new Error(`USD: a sublayer path with "@": ${path}`);
    return `        @${path}@`;
  });
  const own = lines.filter((line) => !line.startsWith('subLayers'));
  return composeHeader([...own, `subLayers = [\n${paths.join(',\n')}\n    ]`], data);
}

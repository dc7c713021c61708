// Mesh import (docs/sharing.md, "Mesh import"): a dropped OBJ, STL or glTF file checked before
// anything is computed (format and extension, size, empty, non-finite, degenerate, too many
// triangles, absurd size, open or non-manifold), then turned into a design as a preset is
// (mass and inertia from the geometry, the mesh centred on its centre of mass, both fields
// sampled by the per-face model and fitted from A = 0). The design records the file name in
// `body.mesh` and the body-frame mesh itself in `body.meshData` (an unknown key to older
// readers, kept by the format), so that design files and exports carry it.
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import type { Design, Vec3 } from '../design/types.js';
import { isGlb, isBinaryStl, leadingText, parseGlb, parseGltf, parseStl } from './mesh-parsers.js';
import { tooManyTriangles, weldVertices } from './mesh-parsers.js';
import { MeshError, parseObj } from './obj-mesh.js';
import type { PresetSpec } from './preset.js';
import { presetBody, presetDesign } from './preset.js';
import { symmetricEigen } from './symmetric-eigen.js';

export { symmetricEigen };

export { MeshError } from './obj-mesh.js';

/** The per-face sampler's limit (docs/presets.md): more triangles are refused up front. */
export const MAX_IMPORT_TRIANGLES = 200_000;
/** Files larger than this are refused before they are read. */
export const MAX_IMPORT_BYTES = 300 * 1024 * 1024;
/** The largest dimension of the (scaled) mesh must lie in [MIN_EXTENT, MAX_EXTENT] metres. */
export const MAX_EXTENT = 100;
export const MIN_EXTENT = 1e-3;
/** Defaults of the material: a leaf's areal density (model.md) and polystyrene foam. */
export const DEFAULT_AREAL_DENSITY = 0.15;
export const DEFAULT_DENSITY = 30;
/** A triangle whose area is at most this times the squared bounding-box diagonal is dropped. */
const ZERO_AREA = 1e-14;

export type MeshFormat = 'obj' | 'stl' | 'glb' | 'gltf';
const FORMAT_NAMES: Record<MeshFormat, string> = {
  obj: 'an OBJ file',
  stl: 'an STL file',
  glb: 'a binary glTF (.glb)',
  gltf: 'a glTF JSON file (.gltf)',
};

/** A mesh file read and checked, in the file's own coordinates. */
export interface ReadMesh {
  /** The file name as the design records it (a plain local name, link-safe). */
  fileName: string;
  format: MeshFormat;
  /** Welded, zero-area triangles dropped, unused vertices dropped. */
  mesh: TriangleMesh;
  /** Every edge in exactly two triangles, wound consistently: a solid can be made of it. */
  closed: boolean;
  openEdges: number;
  nonManifoldEdges: number;
  /** Bounding-box size, file units. */
  extent: Vec3;
  /** What was changed or noticed, for the user. */
  notes: string[];
}

export interface ImportOptions {
  /** Uniform scale from file units to metres (1: the file is in metres). */
  scale?: number;
  /** The file's up axis; body +y is up (the usual wind direction of a falling body). */
  upAxis?: 'y' | 'z';
  /** auto: a closed mesh is a solid, any other a thin shell. */
  material?: 'auto' | 'thin' | 'solid';
  /** The surface panels of the rotation coupling (default true; docs/physics.md). */
  surfacePanels?: boolean;
  /** kg/m², for a thin shell. */
  arealDensity?: number;
  /** kg/m³, for a solid. */
  density?: number;
}

export interface MeshImport {
  design: Design;
  /** The mesh in the body frame (centred on the centre of mass), as drawn and exported. */
  mesh: TriangleMesh;
  notes: string[];
}

/** `body.meshData` of a design: the body-frame mesh as flat arrays. */
export interface MeshData {
  vertices: number[];
  triangles: number[];
}

/** The format an extension names, or a MeshError naming the ones that are read. */
export function formatOfName(fileName: string): MeshFormat {
  const ext = /\.([^./\\]+)$/.exec(fileName)?.[1]?.toLowerCase() ?? '';
  if (ext === 'obj' || ext === 'stl' || ext === 'glb' || ext === 'gltf') return ext;
  throw new MeshError(
    `${ext ? `.${ext} files are` : 'a file without an extension is'} not read as meshes: ` +
      'import an OBJ, STL, glTF (.gltf with embedded buffers) or .glb file',
  );
}

/** What the bytes look like: a format, binary data of no known format, or text. */
function sniff(bytes: Uint8Array): MeshFormat | 'binary' | 'text' {
  if (isGlb(bytes)) return 'glb';
  if (isBinaryStl(bytes)) return 'stl';
  const lead = leadingText(bytes, 5);
  let odd = 0;
  const n = Math.min(bytes.length, 4096);
  for (let i = 0; i < n; i++) {
    const b = bytes[i];
    if (b === 0) odd += 10;
    else if (b < 9 || (b > 13 && b < 32) || b === 127) odd += 1;
  }
  if (odd > n * 0.02) return 'binary';
  if (lead.startsWith('{')) return 'gltf';
  if (lead === 'solid') return 'stl';
  return 'text';
}

/** A plain local file name for `body.mesh` (links accept no paths, URLs or markup). */
export function safeFileName(fileName: string): string {
  const base = fileName.split(/[/\\]/).pop() ?? '';
  let name = base.replace(/[^\w .()-]+/gu, '_').slice(-120);
  if (!/^\w/u.test(name)) name = `mesh${name}`;
  return name;
}

/** Reads and checks a mesh file; MeshError (with the file's name) for anything refused. */
export function readMeshFile(fileName: string, bytes: Uint8Array): ReadMesh {
  const shown = safeFileName(fileName);
  try {
    return readChecked(shown, bytes);
  } catch (error) {
    if (error instanceof MeshError) throw new MeshError(`${shown}: ${error.message}`);
    if (error instanceof RangeError) {
      throw new MeshError(`${shown}: the file is too large to read (${error.message})`);
    }
    throw error;
  }
}

function readChecked(fileName: string, bytes: Uint8Array): ReadMesh {
  const format = formatOfName(fileName);
  if (bytes.length === 0) throw new MeshError('the file is empty');
  if (bytes.length > MAX_IMPORT_BYTES) {
    throw new MeshError(`the file is larger than ${MAX_IMPORT_BYTES / 2 ** 20} MB`);
  }
  const looks = sniff(bytes);
  if (looks !== format) {
    const fits = format === 'obj' && looks === 'text';
    if (!fits) {
      if (looks === 'binary' || looks === 'text') {
        throw new MeshError(
          `not ${FORMAT_NAMES[format]}: it holds ${looks === 'binary' ? 'binary data of no known mesh format' : 'text that is not ' + FORMAT_NAMES[format]}`,
        );
      }
      throw new MeshError(
        `the file holds ${FORMAT_NAMES[looks]}, not ${FORMAT_NAMES[format]}: rename it to .${looks}`,
      );
    }
  }
  const limit = MAX_IMPORT_TRIANGLES;
  let raw: TriangleMesh;
  if (format === 'stl') raw = parseStl(bytes, limit);
  else if (format === 'glb') raw = parseGlb(bytes, limit);
  else {
    const text = new TextDecoder().decode(bytes);
    raw = format === 'gltf' ? parseGltf(text, limit) : parseObj(text, limit);
  }
  if (raw.triangles.length === 0) throw new MeshError('the mesh has no triangles');
  if (raw.triangles.length / 3 > limit) throw tooManyTriangles(raw.triangles.length / 3, limit);
  for (let i = 0; i < raw.vertices.length; i++) {
    if (!Number.isFinite(raw.vertices[i])) {
      throw new MeshError(`vertex ${Math.floor(i / 3)} has a coordinate that is not finite`);
    }
  }
  const notes: string[] = [];
  const welded = weldVertices(raw);
  const { mesh, dropped } = dropZeroArea(welded);
  if (mesh.triangles.length === 0) {
    throw new MeshError('the mesh is degenerate: every triangle has zero area');
  }
  if (dropped > 0) notes.push(`${dropped} zero-area triangle${dropped > 1 ? 's' : ''} dropped`);
  const edges = edgeCounts(mesh);
  const closed = edges.open === 0 && edges.nonManifold === 0 && edges.misWound === 0;
  if (edges.nonManifold > 0) {
    notes.push(
      `${edges.nonManifold} edge${edges.nonManifold > 1 ? 's are' : ' is'} shared by more ` +
        'than two triangles (non-manifold): read as a thin shell',
    );
  } else if (edges.open === 0 && edges.misWound > 0) {
    notes.push('the surface is closed but its faces are not wound consistently: a thin shell');
  }
  return {
    fileName,
    format,
    mesh,
    closed,
    openEdges: edges.open,
    nonManifoldEdges: edges.nonManifold,
    extent: extentOf(mesh.vertices),
    notes,
  };
}

function extentOf(vertices: ArrayLike<number>): Vec3 {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertices.length; i++) {
    min[i % 3] = Math.min(min[i % 3], vertices[i]);
    max[i % 3] = Math.max(max[i % 3], vertices[i]);
  }
  return [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
}

/** Drops zero-area triangles (relative to the bounding box) and the vertices left unused. */
function dropZeroArea(mesh: TriangleMesh): { mesh: TriangleMesh; dropped: number } {
  const v = mesh.vertices;
  const [ex, ey, ez] = extentOf(v);
  const tiny = ZERO_AREA * (ex * ex + ey * ey + ez * ez);
  const kept: number[] = [];
  let dropped = 0;
  const t = mesh.triangles;
  for (let i = 0; i < t.length; i += 3) {
    const a = 3 * t[i];
    const b = 3 * t[i + 1];
    const c = 3 * t[i + 2];
    const ux = v[b] - v[a];
    const uy = v[b + 1] - v[a + 1];
    const uz = v[b + 2] - v[a + 2];
    const wx = v[c] - v[a];
    const wy = v[c + 1] - v[a + 1];
    const wz = v[c + 2] - v[a + 2];
    const area = 0.5 * Math.hypot(uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx);
    if (area > tiny && a !== b && b !== c && a !== c) kept.push(t[i], t[i + 1], t[i + 2]);
    else dropped += 1;
  }
  if (dropped === 0) return { mesh, dropped };
  // Renumber the vertices still used.
  const remap = new Int32Array(v.length / 3).fill(-1);
  const vertices: number[] = [];
  const triangles = new Int32Array(kept.length);
  kept.forEach((id, k) => {
    if (remap[id] < 0) {
      remap[id] = vertices.length / 3;
      vertices.push(v[3 * id], v[3 * id + 1], v[3 * id + 2]);
    }
    triangles[k] = remap[id];
  });
  return { mesh: { vertices: Float64Array.from(vertices), triangles }, dropped };
}

/**
 * Edges in one triangle (open), in more than two (non-manifold), and edges in two triangles
 * that run the same way in both (inconsistent winding), by sorting edge keys.
 */
function edgeCounts(mesh: TriangleMesh): { open: number; nonManifold: number; misWound: number } {
  const n = mesh.vertices.length / 3;
  const t = mesh.triangles;
  const undirected = new Float64Array(t.length);
  const directed = new Float64Array(t.length);
  for (let i = 0; i < t.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const a = t[i + k];
      const b = t[i + ((k + 1) % 3)];
      undirected[i + k] = Math.min(a, b) * n + Math.max(a, b);
      directed[i + k] = a * n + b;
    }
  }
  undirected.sort();
  directed.sort();
  let open = 0;
  let nonManifold = 0;
  for (let i = 0; i < undirected.length;) {
    let j = i + 1;
    while (j < undirected.length && undirected[j] === undirected[i]) j++;
    if (j - i === 1) open += 1;
    else if (j - i > 2) nonManifold += 1;
    i = j;
  }
  let misWound = 0;
  for (let i = 1; i < directed.length; i++) if (directed[i] === directed[i - 1]) misWound += 1;
  return { open, nonManifold, misWound };
}

/** A scale that brings an absurd size to a plausible one (mm or cm files), else null. */
export function suggestedScale(extent: Vec3): number | null {
  const size = Math.max(...extent);
  if (size > MAX_EXTENT) return size / 1000 <= MAX_EXTENT ? 0.001 : null;
  if (size < MIN_EXTENT) return size * 1000 >= MIN_EXTENT ? 1000 : null;
  return null;
}

/** The design of a checked mesh; MeshError for a refused size, scale or material. */
export function importDesign(
  core: HedgehogCore,
  read: ReadMesh,
  options: ImportOptions = {},
): MeshImport {
  const scale = options.scale ?? 1;
  if (!Number.isFinite(scale) || scale <= 0) {
    throw new MeshError(`${read.fileName}: the scale must be a positive number`);
  }
  const size = Math.max(...read.extent) * scale;
  if (size > MAX_EXTENT || size < MIN_EXTENT) {
    const suggestion = suggestedScale(read.extent.map((x) => x * scale) as Vec3);
    throw new MeshError(
      `${read.fileName}: the object is ${formatLength(size)} across, outside ` +
        `${MIN_EXTENT * 1000} mm … ${MAX_EXTENT} m: set the scale option` +
        (suggestion
          ? ` (×${suggestion * scale} if the file is in ${suggestion < 1 ? 'millimetres' : 'kilometres'})`
          : ''),
    );
  }
  const notes = [...read.notes];
  const material = options.material ?? 'auto';
  const solid = material === 'solid' || (material === 'auto' && read.closed);
  if (solid && !read.closed) {
    throw new MeshError(
      `${read.fileName}: a solid needs a closed mesh, this one has ` +
        (read.nonManifoldEdges > 0
          ? `${read.nonManifoldEdges} non-manifold edges`
          : read.openEdges > 0
            ? `${read.openEdges} open edges`
            : 'inconsistently wound faces') +
        ': import it as a thin shell',
    );
  }
  const arealDensity = options.arealDensity ?? DEFAULT_AREAL_DENSITY;
  const density = options.density ?? DEFAULT_DENSITY;
  const value = solid ? density : arealDensity;
  if (!Number.isFinite(value) || value <= 0 || value > 1e5) {
    throw new MeshError(`${read.fileName}: the density must be a positive number`);
  }

  const vertices = new Float64Array(read.mesh.vertices.length);
  const zUp = options.upAxis === 'z';
  for (let i = 0; i < vertices.length; i += 3) {
    const [x, y, z] = [read.mesh.vertices[i], read.mesh.vertices[i + 1], read.mesh.vertices[i + 2]];
    // Z up → y up: a rotation of −90° about x, (x, y, z) → (x, z, −y).
    vertices[i] = x * scale;
    vertices[i + 1] = (zUp ? z : y) * scale;
    vertices[i + 2] = (zUp ? -y : z) * scale;
  }
  const mesh: TriangleMesh = { vertices, triangles: read.mesh.triangles };
  const stem = read.fileName.replace(/\.[^.]*$/, '') || 'mesh';
  const spec: PresetSpec = {
    name: 'import',
    title: stem,
    mesh: read.fileName,
    material: solid ? { kind: 'solid', density } : { kind: 'thin', arealDensity },
    // Every estimate as it is (no per-shape factor): the added mass of the equivalent
    // ellipsoid, c_R of the finite body at its aerodynamic centre (thin or solid: a thick
    // body's factor makes it small), c_rot and the surface panels of the rotation coupling
    // (presetDesign; docs/physics.md, "Rotation-dependent loads of a finite body").
    rotationalDragScale: 1,
    rotationalLiftScale: 1,
    rotationalLiftModel: 'finite',
    surfaceScale: options.surfacePanels === false ? 0 : 1,
    smoothing: null,
    initial: {
      position: [0, Math.max(2, 3 * size), 0],
      // 8° off level about (1, 0, 0.5), as the leaf starts: a level start would fall symmetrically.
      orientation: [0.062392, 0, 0.031196, 0.997564],
    },
  };
  let design: Design;
  let body: TriangleMesh;
  try {
    body = presetBody(core, spec, mesh).mesh;
    design = presetDesign(core, spec, mesh);
  } catch (error) {
    const reason = error instanceof Error ? error.message : String(error);
    throw new MeshError(`${read.fileName}: no design can be made of this mesh: ${reason}`);
  }
  design.body.mesh = read.fileName;
  design.body.meshData = meshDataOf(body);
  notes.push(
    solid
      ? `a closed solid of ${density} kg/m³`
      : `a thin shell of ${arealDensity} kg/m²${read.closed ? '' : ' (the mesh is open)'}`,
  );
  notes.push(`${formatMass(design.body.mass)}, ${formatLength(size)} across`);
  return { design, mesh: body, notes };
}

/** readMeshFile then importDesign. */
export function importMeshFile(
  core: HedgehogCore,
  fileName: string,
  bytes: Uint8Array,
  options: ImportOptions = {},
): MeshImport {
  return importDesign(core, readMeshFile(fileName, bytes), options);
}

export function meshDataOf(mesh: TriangleMesh): MeshData {
  return { vertices: Array.from(mesh.vertices), triangles: Array.from(mesh.triangles) };
}

/** The mesh of a design's `body.meshData`, checked (it comes from a file); MeshError if bad. */
export function meshFromData(value: unknown): TriangleMesh {
  const bad = (why: string) => new MeshError(`body.meshData: ${why}`);
  if (typeof value !== 'object' || value === null) throw bad('expected an object');
  const { vertices, triangles } = value as Partial<Record<string, unknown>>;
  if (!Array.isArray(vertices) || !Array.isArray(triangles)) {
    throw bad('expected arrays "vertices" and "triangles"');
  }
  if (vertices.length % 3 !== 0 || triangles.length % 3 !== 0 || triangles.length === 0) {
    throw bad('expected x y z per vertex and three indices per triangle');
  }
  if (triangles.length / 3 > MAX_IMPORT_TRIANGLES) {
    throw tooManyTriangles(triangles.length / 3, MAX_IMPORT_TRIANGLES);
  }
  const v = new Float64Array(vertices.length);
  for (let i = 0; i < vertices.length; i++) {
    const x: unknown = vertices[i];
    if (typeof x !== 'number' || !Number.isFinite(x)) throw bad(`vertices[${i}] is not finite`);
    v[i] = x;
  }
  const count = vertices.length / 3;
  const t = new Int32Array(triangles.length);
  for (let i = 0; i < triangles.length; i++) {
    const k: unknown = triangles[i];
    if (typeof k !== 'number' || !Number.isInteger(k) || k < 0 || k >= count) {
      throw bad(`triangles[${i}] is not a vertex index`);
    }
    t[i] = k;
  }
  return { vertices: v, triangles: t };
}

/** The mesh a design without a preset carries: its meshData, a stand-in box, or none. */
export function localBodyMesh(
  design: Pick<Design, 'body'>,
): { mesh: TriangleMesh; placeholder: boolean } | null {
  const body = design.body;
  if (body.meshData !== undefined) return { mesh: meshFromData(body.meshData), placeholder: false };
  if (typeof body.mesh !== 'string' || body.mesh.startsWith('preset:')) return null;
  return { mesh: inertiaBox(body.mass, body.inertia), placeholder: true };
}

/**
 * The box of uniform density with the body's mass and inertia tensor (its principal axes and
 * moments), centred on the centre of mass: what a design whose mesh file is not at hand is
 * drawn and touches the ground with. Sides too thin to see are widened to 2% of the longest.
 */
export function inertiaBox(mass: number, inertia: number[][]): TriangleMesh {
  const { values, vectors } = symmetricEigen(inertia);
  // I_1 = m (b² + c²) / 12 for the sides a b c along the principal axes: a² = 6 (I_2 + I_3 − I_1) / m.
  const sides = [0, 1, 2].map((i) => {
    const s = (6 * (values[(i + 1) % 3] + values[(i + 2) % 3] - values[i])) / mass;
    return Math.sqrt(Math.max(0, s));
  });
  const longest = Math.max(...sides, 1e-3);
  const half = sides.map((s) => Math.max(s, 0.02 * longest) / 2);
  const vertices = new Float64Array(24);
  for (let c = 0; c < 8; c++) {
    const local = [
      c & 1 ? half[0] : -half[0],
      c & 2 ? half[1] : -half[1],
      c & 4 ? half[2] : -half[2],
    ];
    for (let r = 0; r < 3; r++) {
      vertices[3 * c + r] =
        vectors[r][0] * local[0] + vectors[r][1] * local[1] + vectors[r][2] * local[2];
    }
  }
  // Outward-wound faces of the cube whose corner c has bits (x, y, z).
  const faces = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
  ];
  const triangles = new Int32Array(36);
  faces.forEach(([a, b, c, d], f) => triangles.set([a, b, c, a, c, d], 6 * f));
  if (det3(vectors) < 0) {
    for (let i = 0; i < 36; i += 3)
      [triangles[i + 1], triangles[i + 2]] = [triangles[i + 2], triangles[i + 1]];
  }
  return { vertices, triangles };
}

function det3(m: number[][]): number {
  return (
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
  );
}

function formatLength(metres: number): string {
  if (metres >= 1) return `${+metres.toPrecision(3)} m`;
  if (metres >= 0.01) return `${+(metres * 100).toPrecision(3)} cm`;
  return `${+(metres * 1000).toPrecision(3)} mm`;
}

function formatMass(kg: number): string {
  return kg >= 1 ? `${+kg.toPrecision(3)} kg` : `${+(kg * 1000).toPrecision(3)} g`;
}

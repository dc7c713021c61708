// hedgehog import: a mesh file (OBJ, STL, glTF/GLB) turned into a design as the editor's
// import does (same checks, mass, inertia and fields from the geometry), for batch work.
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';

import type { HedgehogCore } from '../core/core.js';
import { designToJson } from '../design/serialize.js';
import { importMeshFile, MAX_IMPORT_BYTES } from '../engine/mesh-import.js';
import type { ImportOptions } from '../engine/mesh-import.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { writeOutput } from './io.js';

const USAGE =
  'usage: hedgehog import MESH [--scale S] [--up y|z (default y)] [--material auto|thin|solid] ' +
  '[--density D] [--no-surface-panels] [-o design.json]';

function numberOption(value: string | undefined, name: string): number | undefined {
  if (value === undefined) return undefined;
  const x = Number(value);
  if (!Number.isFinite(x) || x <= 0) throw new UsageError(`${name}: expected a positive number`);
  return x;
}

function readMesh(path: string): Uint8Array {
  let size: number;
  try {
    size = statSync(path).size;
  } catch {
    throw new UsageError(`mesh ${path}: no such file`);
  }
  if (size > MAX_IMPORT_BYTES) throw new UsageError(`mesh ${path}: larger than 300 MB`);
  return readFileSync(path);
}

export async function importCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(
    argv,
    ['--scale', '--up', '--material', '--density', '-o'],
    ['--no-surface-panels'],
  );
  const [path] = args.positionals;
  if (!path) throw new UsageError(USAGE);
  const up = stringOption(args, '--up');
  if (up !== undefined && up !== 'y' && up !== 'z') throw new UsageError('--up: y or z');
  const material = stringOption(args, '--material');
  if (material !== undefined && !['auto', 'thin', 'solid'].includes(material)) {
    throw new UsageError('--material: auto, thin or solid');
  }
  const density = numberOption(stringOption(args, '--density'), '--density');
  const options: ImportOptions = {
    scale: numberOption(stringOption(args, '--scale'), '--scale'),
    upAxis: up as ImportOptions['upAxis'],
    material: material as ImportOptions['material'],
    surfacePanels: args.options.get('--no-surface-panels') !== true,
    // One density flag: areal (kg/m²) for a thin shell, volume (kg/m³) for a solid.
    arealDensity: density,
    density,
  };
  const made = importMeshFile(core, basename(path), readMesh(path), options);
  for (const note of made.notes) process.stderr.write(`hedgehog import: ${note}\n`);
  writeOutput(stringOption(args, '-o'), designToJson(made.design));
}

// The hedgehog subcommands of formats.md: preset, eval, edit, simulate. Each reads and checks
// all of its input, computes, and only then writes.
import type { HedgehogCore } from '../core/core.js';
import { InputError } from '../design/errors.js';
import { designToJson } from '../design/serialize.js';
import { trajectoryToCsv, trajectoryToJson } from '../design/trajectory.js';
import { parseJsonText } from '../design/json-text.js';
import type { Design } from '../design/types.js';
import { parseDesignText } from '../design/validate.js';
import type { OpenedDocument } from '../engine/design-document.js';
import { DesignDocument } from '../engine/design-document.js';
import { rows } from '../engine/fields.js';
import { buildPreset, PRESET_NAMES } from '../engine/preset-library.js';
import { motionToGlb } from '../share/gltf-export.js';
import { toTrajectory } from '../engine/simulation.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { publicAssets, readInput, writeOutput } from './io.js';

function readDesign(path: string | undefined): Design {
  if (!path) throw new UsageError('a design file is needed');
  return parseDesignText(readInput(path, 'design'));
}

/**
 * A design file opened as the editor opens it (engine/design-document.ts): checked, its
 * preset's values where it lacks them, its mesh, its history replayed. Notes go to stderr.
 */
export async function readDocument(
  core: HedgehogCore,
  path: string | undefined,
  command: string,
): Promise<DesignDocument> {
  if (!path) throw new UsageError('a design file is needed');
  const opened: OpenedDocument = await DesignDocument.read(
    core,
    publicAssets,
    parseJsonText(readInput(path, 'design'), 'design'),
  );
  for (const note of opened.notes) process.stderr.write(`hedgehog ${command}: ${note}\n`);
  return opened.document;
}

export async function presetCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o'], ['--list']);
  if (args.options.has('--list')) {
    writeOutput(stringOption(args, '-o'), PRESET_NAMES.join('\n') + '\n');
    return;
  }
  const [name] = args.positionals;
  if (!name)
    throw new UsageError(
      `usage: hedgehog preset NAME [-o design.json] (${PRESET_NAMES.join(', ')})`,
    );
  const design = await buildPreset(core, publicAssets, name);
  writeOutput(stringOption(args, '-o'), designToJson(design));
}

function parseDirections(text: string): number[] {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    throw new InputError(`dirs: not JSON (${(error as Error).message})`, 'dirs');
  }
  if (!Array.isArray(value)) throw new InputError('dirs: expected an array of [x, y, z]', 'dirs');
  const out: number[] = [];
  value.forEach((d, i) => {
    const ok =
      Array.isArray(d) &&
      d.length === 3 &&
      d.every((c) => typeof c === 'number' && Number.isFinite(c));
    if (!ok) throw new InputError(`dirs[${i}]: expected [x, y, z] of finite numbers`, `dirs[${i}]`);
    const [x, y, z] = d as number[];
    if (x === 0 && y === 0 && z === 0)
      throw new InputError(`dirs[${i}]: zero direction`, `dirs[${i}]`);
    out.push(x, y, z);
  });
  return out;
}

export async function evalCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--dirs', '-o']);
  const design = readDesign(args.positionals[0]);
  const dirsPath = stringOption(args, '--dirs');
  if (!dirsPath) throw new UsageError('usage: hedgehog eval design.json --dirs dirs.json');
  const dirs = parseDirections(readInput(dirsPath, 'directions'));
  const field = (c: number[][]) => rows(core.fieldEval(design.degree, c.flat(), dirs));
  const result = {
    force: field(design.force.coefficients),
    torque: field(design.torque.coefficients),
  };
  writeOutput(stringOption(args, '-o'), JSON.stringify(result) + '\n');
}

export async function editCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--op', '-o']);
  const opPath = stringOption(args, '--op');
  if (!args.positionals[0] || !opPath) {
    throw new UsageError('usage: hedgehog edit design.json --op edit.json [-o out.json]');
  }
  const document = await readDocument(core, args.positionals[0], 'edit');
  // One history entry: a field edit or a params entry, checked as the design's own keys.
  const entry = parseJsonText(readInput(opPath, 'edit'), 'edit');
  if (document.commit([entry]).length === 0) {
    process.stderr.write('hedgehog edit: the entry changes nothing; no history entry added\n');
  }
  writeOutput(stringOption(args, '-o'), designToJson(document.designAt()));
}

export async function simulateCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o'], ['--exact']);
  const out = stringOption(args, '-o');
  const format = out?.toLowerCase().match(/\.(json|csv|glb)$/)?.[1] ?? (out ? undefined : 'json');
  if (!format) throw new UsageError(`-o ${out}: the output must end in .json, .csv or .glb`);
  const document = await readDocument(core, args.positionals[0], 'simulate');
  const design = document.designAt();
  const result = args.options.has('--exact')
    ? document.simulate(document.fieldsAt(), document.paramsAt(), true)
    : document.fallAt();
  const trajectory = toTrajectory(design, result);
  // A diverged run is still a result: its frames up to the divergence, and why, on stderr.
  if (result.end === 'diverged') {
    const why = result.note || `diverged at t = ${lastTime(trajectory)} s (not finite)`;
    process.stderr.write(`hedgehog simulate: the run ${why}\n`);
  }
  if (format === 'glb') {
    writeOutput(out, motionToGlb(document.mesh, trajectory, { name: design.name }));
    return;
  }
  writeOutput(out, format === 'csv' ? trajectoryToCsv(trajectory) : trajectoryToJson(trajectory));
}

function lastTime(trajectory: { frames: { t: number }[] }): number {
  return trajectory.frames.length ? trajectory.frames[trajectory.frames.length - 1].t : 0;
}

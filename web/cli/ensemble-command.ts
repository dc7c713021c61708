// `hedgehog ensemble design.json [--count 32] [--seed 1] [--tilt 10] [--spin 0] [--throw 0]
// [-o out.json]`: the many-worlds falls of formats.md "New commands" (engine/ensemble-run.ts).
import type { HedgehogCore } from '../core/core.js';
import { writeJson } from '../design/json-writer.js';
import { runEnsemble } from '../engine/ensemble-run.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import type { ParsedArgs } from './args.js';
import { readDocument } from './commands.js';
import { writeOutput } from './io.js';

const USAGE =
  'usage: hedgehog ensemble design.json [--count 32] [--seed 1] [--tilt 10] [--spin 0] ' +
  '[--throw 0] [-o out.json]';

/** Most members one run computes (each is a full fall). */
export const MAX_ENSEMBLE_COUNT = 4096;

/** A numeric option within [min, max] (integer where asked), or its default when absent. */
function numberOption(
  args: ParsedArgs,
  name: string,
  fallback: number,
  range: { min: number; max: number; integer?: boolean },
): number {
  const text = stringOption(args, name);
  if (text === undefined) return fallback;
  const x = text.trim() === '' ? NaN : Number(text);
  const kind = range.integer ? 'an integer' : 'a number';
  if (
    !Number.isFinite(x) ||
    (range.integer && !Number.isInteger(x)) ||
    x < range.min ||
    x > range.max
  ) {
    throw new UsageError(`${name} ${text}: expected ${kind} in [${range.min}, ${range.max}]`);
  }
  return x;
}

export async function ensembleCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--count', '--seed', '--tilt', '--spin', '--throw', '-o']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const count = numberOption(args, '--count', 32, {
    min: 1,
    max: MAX_ENSEMBLE_COUNT,
    integer: true,
  });
  const seed = numberOption(args, '--seed', 1, { min: 0, max: 2 ** 32 - 1, integer: true });
  const spread = {
    tilt: numberOption(args, '--tilt', 10, { min: 0, max: 180 }),
    spin: numberOption(args, '--spin', 0, { min: 0, max: 1000 }),
    throw: numberOption(args, '--throw', 0, { min: 0, max: 100 }),
  };
  const document = await readDocument(core, path, 'ensemble');
  const result = runEnsemble(core, document.designAt(), {
    count,
    seed,
    spread,
    simulate: { contactVertices: document.mesh?.vertices },
  });
  writeOutput(stringOption(args, '-o'), writeJson(result) + '\n');
}

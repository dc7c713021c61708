// `hedgehog land design.json --at X,Z [--time T] [--free tilt,spin,throw,wind-seed]
// [--tol 0.02] [-o out.json]` (formats.md "New commands"): a start whose fall lands at (X, Z)
// through the free quantities only (web/steer/land.ts), written as one `params` history
// entry. Prints the landing, the miss and the evaluations (JSON: on stdout with -o, on stderr
// where the design goes to stdout). Exit 1 with the closest landing where none is within
// tol; nothing written then.
import type { HedgehogCore } from '../core/core.js';
import { designToJson } from '../design/serialize.js';
import { writeJson } from '../design/json-writer.js';
import { landedDesign, solveLanding, TIME_TOLERANCE } from '../steer/land.js';
import type { LandResult } from '../steer/land.js';
import { FREE_QUANTITIES, isFreeQuantity } from '../steer/start-space.js';
import type { FreeQuantity } from '../steer/start-space.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { readDocument } from './commands.js';
import { writeOutput } from './io.js';

const USAGE =
  'usage: hedgehog land design.json --at X,Z [--time T] [--free tilt,spin,throw,wind-seed] ' +
  '[--tol 0.02] [-o out.json]';

/** A finite number from an option's text, or a UsageError naming the option. */
function finite(text: string, what: string): number {
  const x = text.trim() === '' ? NaN : Number(text);
  if (!Number.isFinite(x)) throw new UsageError(`${what}: "${text}" is not a finite number`);
  return x;
}

function parseAt(text: string | undefined): { x: number; z: number } {
  if (text === undefined) throw new UsageError(`--at X,Z is needed\n${USAGE}`);
  const parts = text.split(',');
  if (parts.length !== 2) throw new UsageError(`--at ${text}: expected X,Z (two numbers, m)`);
  return { x: finite(parts[0], '--at X'), z: finite(parts[1], '--at Z') };
}

function parseFree(text: string | undefined): FreeQuantity[] {
  if (text === undefined) return [...FREE_QUANTITIES];
  const names = text.split(',').map((s) => s.trim());
  const out: FreeQuantity[] = [];
  for (const name of names) {
    if (!isFreeQuantity(name)) {
      throw new UsageError(
        `--free ${text}: unknown quantity "${name}" (free quantities: ${FREE_QUANTITIES.join(', ')})`,
      );
    }
    if (out.includes(name)) throw new UsageError(`--free ${text}: "${name}" given twice`);
    out.push(name);
  }
  return out;
}

function report(result: LandResult, tol: number, ms: number) {
  return {
    reached: result.reached,
    landing: result.landing,
    miss: result.miss,
    time_miss: result.timeMiss,
    tol,
    time_tol: TIME_TOLERANCE,
    evaluations: result.evaluations,
    land_ms: Math.round(ms),
    entry: result.entry,
    notes: result.notes,
  };
}

export async function landCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--at', '--time', '--free', '--tol', '-o']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const at = parseAt(stringOption(args, '--at'));
  const timeText = stringOption(args, '--time');
  const time = timeText === undefined ? undefined : finite(timeText, '--time');
  if (time !== undefined && !(time > 0)) throw new UsageError(`--time ${timeText}: must be > 0 s`);
  const tolText = stringOption(args, '--tol');
  const tol = tolText === undefined ? 0.02 : finite(tolText, '--tol');
  if (!(tol > 0)) throw new UsageError(`--tol ${tolText}: must be > 0 m`);
  const free = parseFree(stringOption(args, '--free'));
  const document = await readDocument(core, path, 'land');
  const design = document.designAt();

  const started = performance.now();
  const result = solveLanding(
    core,
    design,
    { ...at, time },
    {
      free,
      tol,
      contactVertices: document.mesh?.vertices,
    },
  );
  const ms = performance.now() - started;
  if (!result.reached) {
    const l = result.landing;
    const closest = l
      ? `closest landing (${l.x.toFixed(4)}, ${l.z.toFixed(4)}) at ${l.t.toFixed(3)} s, ` +
        `miss ${result.miss.toFixed(4)} m` +
        (result.timeMiss !== null ? `, ${result.timeMiss.toFixed(3)} s off the time` : '')
      : 'no fall found touches the ground';
    const when = time !== undefined ? ` at ${time} s (within ${TIME_TOLERANCE} s)` : '';
    throw new Error(
      `no start of the free quantities (${free.join(', ')}) lands within ${tol} m of ` +
        `(${at.x}, ${at.z})${when}: ${closest}; ${result.evaluations} evaluations; ` +
        'nothing written',
    );
  }
  const text = designToJson(landedDesign(core, design, result));
  const summary = writeJson(report(result, tol, ms)) + '\n';
  const out = stringOption(args, '-o');
  writeOutput(out, text);
  if (out === undefined) process.stderr.write(summary);
  else process.stdout.write(summary);
}

// `hedgehog follow design.json --path target.csv [-o out.json]` (formats.md "New commands"):
// the design fitted to a target motion (web/steer/follow.ts), the fit appended to its history
// as ordinary entries (field edits and at most one params entry). Prints the RMS position
// error before and after (JSON: on stdout with -o, on stderr where the design goes to
// stdout). A bad CSV exits 2 naming the row and column; nothing written then.
import type { HedgehogCore } from '../core/core.js';
import { writeJson } from '../design/json-writer.js';
import { designToJson } from '../design/serialize.js';
import { linkOfDesign } from '../share/restore.js';
import { followPath } from '../steer/follow.js';
import { parseTargetPath } from '../steer/path-csv.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { readDocument } from './commands.js';
import { publicAssets, readInput, writeOutput } from './io.js';

const USAGE = 'usage: hedgehog follow design.json --path target.csv [-o out.json]';

export async function followCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--path', '-o']);
  const [path] = args.positionals;
  const csvPath = stringOption(args, '--path');
  if (!path || args.positionals.length > 1 || !csvPath) throw new UsageError(USAGE);
  const document = await readDocument(core, path, 'follow');
  const target = parseTargetPath(readInput(csvPath, 'path'), csvPath);
  const started = performance.now();
  const result = followPath(core, document.designAt(), target, {
    contactVertices: document.mesh?.vertices,
  });
  const ms = performance.now() - started;
  const summary = {
    rms_before: result.rmsBefore,
    rms_after: result.rmsAfter,
    rows: target.rows,
    edits: result.edits.length,
    params: result.params !== null,
    evaluations: result.evaluations,
    follow_ms: Math.round(ms),
    link_bytes: (await linkOfDesign(core, publicAssets, result.design)).length,
  };
  const out = stringOption(args, '-o');
  writeOutput(out, designToJson(result.design));
  const text = writeJson(summary) + '\n';
  if (out === undefined) process.stderr.write(text);
  else process.stdout.write(text);
}

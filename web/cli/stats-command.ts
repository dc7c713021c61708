// `hedgehog stats design.json [-o stats.json]`: the motion statistics of the design's fall
// (formats.md "Motion statistics"; definitions in docs/stats.md), as JSON.
import type { HedgehogCore } from '../core/core.js';
import { writeJson } from '../design/json-writer.js';
import { motionStats } from '../design/stats.js';
import { toTrajectory } from '../engine/simulation.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { readDocument } from './commands.js';
import { writeOutput } from './io.js';

const USAGE = 'usage: hedgehog stats design.json [-o stats.json]';

export async function statsCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  // The design opened and its fall simulated as `hedgehog simulate design.json` does.
  const document = await readDocument(core, path, 'stats');
  const design = document.designAt();
  const trajectory = toTrajectory(design, document.fallAt());
  writeOutput(stringOption(args, '-o'), writeJson(motionStats(trajectory, design)) + '\n');
}

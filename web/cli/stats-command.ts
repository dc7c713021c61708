// `hedgehog stats design.json [-o stats.json]`: the motion statistics of the design's fall
// (formats.md "Motion statistics"; definitions in docs/stats.md), as JSON.
import type { HedgehogCore } from '../core/core.js';
import { writeJson } from '../design/json-writer.js';
import { motionStats } from '../design/stats.js';
import { parseDesignText } from '../design/validate.js';
import { contactVertices } from '../engine/body-mesh.js';
import { simulateDesign } from '../engine/simulation.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { publicAssets, readInput, writeOutput } from './io.js';

const USAGE = 'usage: hedgehog stats design.json [-o stats.json]';

export async function statsCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const design = parseDesignText(readInput(path, 'design'));
  // The same fall as `hedgehog simulate design.json` (its default, fast path).
  const trajectory = simulateDesign(core, design, {
    contactVertices: await contactVertices(core, publicAssets, design),
  });
  writeOutput(stringOption(args, '-o'), writeJson(motionStats(trajectory, design)) + '\n');
}

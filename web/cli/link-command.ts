// `hedgehog link`: the share link of a design file, or (--decode) the design file a link
// holds, with the same codec as the app (web/share/link.ts); a bad link is bad input.
import type { HedgehogCore } from '../core/core.js';
import { InputError } from '../design/errors.js';
import { designToJson } from '../design/serialize.js';
import { parseDesignText } from '../design/validate.js';
import { decodeLink, linkUrl } from '../share/link.js';
import { linkOfDesign, restoreLink } from '../share/restore.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { publicAssets, readInput, writeOutput } from './io.js';

const USAGE =
  'usage: hedgehog link design.json [--base URL] | hedgehog link --decode LINK [-o design.json]';

export async function linkCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['--base', '--decode', '-o']);
  const encoded = stringOption(args, '--decode');
  if (encoded !== undefined) {
    if (args.positionals.length > 0 || args.options.has('--base')) throw new UsageError(USAGE);
    const result = decodeLink(encoded);
    if (!result.ok) throw new InputError(result.message);
    const restored = await restoreLink(core, publicAssets, result.content);
    if (restored.warning) process.stderr.write(`hedgehog link: ${restored.warning}\n`);
    const undone = restored.entries.length - restored.cursor;
    if (undone > 0) {
      process.stderr.write(
        `hedgehog link: ${undone} undone edit(s) of the link are not in the design file\n`,
      );
    }
    writeOutput(stringOption(args, '-o'), designToJson(restored.design));
    return;
  }
  if (args.options.has('-o')) throw new UsageError(USAGE);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const design = parseDesignText(readInput(path, 'design'));
  const link = await linkOfDesign(core, publicAssets, design);
  const base = stringOption(args, '--base');
  process.stdout.write((base === undefined ? `#d=${link}` : linkUrl(base, link)) + '\n');
}

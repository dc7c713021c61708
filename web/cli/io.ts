// Files for the CLI: inputs read with a clear message when missing, outputs written only
// once everything is computed (to a temporary file renamed into place), so bad input never
// leaves a half-written file.
import { readFileSync, renameSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import type { AssetSource } from '../engine/preset-library.js';
import { packageRoot } from '../core/load-node.js';
import { UsageError } from './args.js';

export function readInput(path: string, what: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (error) {
    const reason =
      (error as NodeJS.ErrnoException).code === 'ENOENT' ? 'no such file' : String(error);
    throw new UsageError(`${what} ${path}: ${reason}`);
  }
}

/** The output's format from its extension (the first of `formats` where there is no -o). */
export function outputFormat<F extends string>(out: string | undefined, formats: readonly F[]): F {
  if (out === undefined) return formats[0];
  const ext = /\.([A-Za-z]+)$/.exec(out)?.[1]?.toLowerCase();
  const format = formats.find((f) => f === ext);
  if (!format) {
    const names = formats.map((f) => `.${f}`);
    const list = `${names.slice(0, -1).join(', ')} or ${names[names.length - 1]}`;
    throw new UsageError(`-o ${out}: the output must end in ${list}`);
  }
  return format;
}

/** Writes to `path`, or to stdout where path is undefined. */
export function writeOutput(path: string | undefined, data: string | Uint8Array): void {
  if (path === undefined) {
    process.stdout.write(data);
    return;
  }
  const temporary = `${path}.tmp-${process.pid}`;
  writeFileSync(temporary, data);
  renameSync(temporary, path);
}

/** The shipped assets under public/. */
export const publicAssets: AssetSource = {
  async readText(path: string) {
    return readFileSync(join(packageRoot(), 'public', path), 'utf8');
  },
};

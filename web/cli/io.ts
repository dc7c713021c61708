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

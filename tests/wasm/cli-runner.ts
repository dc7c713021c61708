// Runs the hedgehog command as a user would (a child process in a scratch folder) for the
// CLI tests: exit status, stdout and stderr.
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { packageRoot } from '../../web/core/load-node.js';

export interface CliRun {
  status: number | null;
  stdout: string;
  stderr: string;
}

/** A scratch folder, a path maker inside it, and the command run there. */
export function cliSandbox(prefix: string) {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  const file = (name: string) => join(dir, name);
  const hedgehog = (...args: string[]): CliRun => {
    const run = spawnSync(process.execPath, [join(packageRoot(), 'bin', 'hedgehog.js'), ...args], {
      encoding: 'utf8',
      cwd: dir,
    });
    return { status: run.status, stdout: run.stdout, stderr: run.stderr };
  };
  return { dir, file, hedgehog };
}

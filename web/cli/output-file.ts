// An output written as it is made (a scene's JSON or USD can be larger than is wise to hold
// whole): opened before the work starts, so that a path that cannot be written is bad input
// found at once; written chunk by chunk to a temporary file beside it; renamed into place
// only when everything is written (commit), removed otherwise (discard), so a failed or
// refused run leaves nothing. Without a path the chunks go to stdout.
import { closeSync, openSync, renameSync, statSync, unlinkSync, writeSync } from 'node:fs';
import { dirname } from 'node:path';

import { UsageError } from './args.js';

/** Text gathered before a write, bytes. */
const BATCH = 1 << 20;

function reason(error: unknown): string {
  switch ((error as NodeJS.ErrnoException).code) {
    case 'ENOENT':
    case 'ENOTDIR':
      return 'no such folder';
    case 'EACCES':
    case 'EPERM':
      return 'permission denied';
    case 'EROFS':
      return 'a read-only file system';
    case 'ENOSPC':
      return 'no space left on the device';
    default:
      return String((error as Error).message ?? error);
  }
}

export class OutputFile {
  private pending: string[] = [];
  private pendingLength = 0;
  private closed = false;
  /** Bytes written so far. */
  length = 0;

  private constructor(
    /** Where the output goes; undefined: stdout. */
    readonly path: string | undefined,
    private readonly fd: number | undefined,
    private readonly temporary: string | undefined,
  ) {}

  /** The output at `path` (or stdout); a path that cannot be written is a UsageError naming it. */
  static open(path: string | undefined, option = '-o'): OutputFile {
    if (path === undefined) return new OutputFile(undefined, undefined, undefined);
    let isFolder = false;
    try {
      isFolder = statSync(path).isDirectory();
    } catch {
      // absent: to be made
    }
    if (isFolder) throw new UsageError(`${option} ${path}: cannot write there (a folder)`);
    const temporary = `${path}.tmp-${process.pid}`;
    try {
      return new OutputFile(path, openSync(temporary, 'w'), temporary);
    } catch (error) {
      const where = dirname(path);
      throw new UsageError(`${option} ${path}: cannot write there (${where}: ${reason(error)})`);
    }
  }

  /** Appends a chunk (text is gathered and written in batches). */
  write(chunk: string | Uint8Array): void {
    if (typeof chunk === 'string') {
      this.pending.push(chunk);
      this.pendingLength += chunk.length;
      if (this.pendingLength >= BATCH) this.flush();
      return;
    }
    this.flush();
    this.put(chunk);
  }

  /** Writes text now (its UTF-8 bytes): the bytes, for a caller that checksums them. */
  writeText(text: string): Uint8Array {
    this.flush();
    const bytes = Buffer.from(text, 'utf8');
    this.put(bytes);
    return bytes;
  }

  /** Overwrites bytes already written at `position` (a header rewritten at the end). */
  writeAt(bytes: Uint8Array, position: number): void {
    if (this.fd === undefined) throw new Error('output: stdout cannot be rewritten');
    this.flush();
    writeSync(this.fd, bytes, 0, bytes.length, position);
  }

  private flush(): void {
    if (this.pending.length === 0) return;
    const text = this.pending.join('');
    this.pending = [];
    this.pendingLength = 0;
    this.put(Buffer.from(text, 'utf8'));
  }

  private put(bytes: Uint8Array): void {
    if (this.fd === undefined) {
      process.stdout.write(bytes);
    } else {
      let at = 0;
      while (at < bytes.length) at += writeSync(this.fd, bytes, at, bytes.length - at);
    }
    this.length += bytes.length;
  }

  /** Everything written: the file renamed into place. */
  commit(): void {
    this.flush();
    if (this.closed || this.fd === undefined) return;
    this.closed = true;
    closeSync(this.fd);
    renameSync(this.temporary!, this.path!);
  }

  /** The work failed or was refused: the temporary file removed, nothing left. */
  discard(): void {
    if (this.closed || this.fd === undefined) return;
    this.closed = true;
    closeSync(this.fd);
    try {
      unlinkSync(this.temporary!);
    } catch {
      // already gone
    }
  }
}

/** Runs `work` on the output opened at `path`: committed when it returns, discarded if it throws. */
export async function withOutput(
  path: string | undefined,
  work: (output: OutputFile) => void | Promise<void>,
): Promise<void> {
  const output = OutputFile.open(path);
  try {
    await work(output);
    output.commit();
  } catch (error) {
    output.discard();
    throw error;
  }
}

// A file read line by line in chunks (a shard's JSON may be larger than is wise to hold whole):
// the file is opened for each chunk and closed again, so that a merge of many shards holds no
// file open between reads.
import { closeSync, openSync, readSync } from 'node:fs';
import { StringDecoder } from 'node:string_decoder';

const CHUNK = 1 << 20;

export class LineReader {
  private position = 0;
  private buffered = '';
  private lines: string[] = [];
  private at = 0;
  private ended = false;
  private readonly decoder = new StringDecoder('utf8');
  /** 1-based number of the line last returned. */
  lineNumber = 0;

  constructor(readonly path: string) {}

  /** The next line without its "\n"; undefined at the end of the file. */
  next(): string | undefined {
    while (this.at === this.lines.length) {
      if (this.ended) return undefined;
      this.lines = [];
      this.at = 0;
      this.fill();
    }
    this.lineNumber++;
    return this.lines[this.at++];
  }

  private fill(): void {
    const bytes = Buffer.alloc(CHUNK);
    const fd = openSync(this.path, 'r');
    let read: number;
    try {
      read = readSync(fd, bytes, 0, CHUNK, this.position);
    } finally {
      closeSync(fd);
    }
    this.position += read;
    let text = this.buffered + this.decoder.write(bytes.subarray(0, read));
    if (read === 0) {
      this.ended = true;
      text += this.decoder.end();
      if (text !== '') this.lines.push(text);
      this.buffered = '';
      return;
    }
    const parts = text.split('\n');
    this.buffered = parts.pop()!;
    this.lines.push(...parts);
  }
}

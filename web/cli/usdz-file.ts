// A .usdz written to disk as it is made (share/usdz.ts): the entry's local header (its size
// and CRC not yet known), the layer's text streamed after it with its CRC and length counted,
// the central directory, and the local header written again with the true values.
import { crc32, usdzLocalHeader, usdzTrailer } from '../share/usdz.js';
import type { OutputFile } from './output-file.js';

/** Text gathered before it is written and checksummed, characters. */
const BATCH = 1 << 20;

export function writeUsdz(output: OutputFile, name: string, chunks: Iterable<string>): void {
  const header = usdzLocalHeader(name, 0, 0);
  output.write(header);
  let crc = 0;
  let size = 0;
  let pending: string[] = [];
  let pendingLength = 0;
  const flush = () => {
    const bytes = output.writeText(pending.join(''));
    crc = crc32(bytes, crc);
    size += bytes.length;
    pending = [];
    pendingLength = 0;
  };
  for (const chunk of chunks) {
    pending.push(chunk);
    pendingLength += chunk.length;
    if (pendingLength >= BATCH) flush();
  }
  flush();
  output.write(usdzTrailer(name, size, crc, header.length));
  output.writeAt(usdzLocalHeader(name, size, crc), 0);
}

// The .usdz package (the USDZ specification): a zip archive of one file, the scene's .usda as
// its first and only entry, stored (no compression, no encryption, no data descriptor) with its
// data starting at a multiple of 64 bytes (padding in the local header's extra field). The
// pieces are separate so that a writer on disk can stream the data between a local header it
// rewrites once the size and CRC are known and the central directory it appends at the end.

/** The data's alignment in the package, bytes. */
export const USDZ_ALIGNMENT = 64;

/** The extra field's header id of the padding (any id readers skip; Pixar's tools use this). */
const PADDING_ID = 0x1986;

/** Most bytes of one entry (a zip without zip64). */
export const USDZ_MAX_SIZE = 0xffffffff;

/** 1980-01-01 00:00 in MS-DOS form: fixed, so that a package is the same bytes every time. */
const DOS_TIME = 0;
const DOS_DATE = (0 << 9) | (1 << 5) | 1;

let table: Uint32Array | null = null;

/** The CRC-32 of `bytes` continuing from `crc` (0 to start), as zip uses it. */
export function crc32(bytes: Uint8Array, crc = 0): number {
  if (!table) {
    table = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      table[n] = c >>> 0;
    }
  }
  let c = ~crc >>> 0;
  for (let i = 0; i < bytes.length; i++) c = table[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return ~c >>> 0;
}

/** The entry's name in the package: the layer's name in plain ASCII. */
export function usdzEntryName(stem: string): string {
  const word = stem.replace(/[^A-Za-z0-9._-]+/g, '_').replace(/^[._]+/, '');
  return `${word || 'scene'}.usda`;
}

function checkSize(size: number): void {
  if (size > USDZ_MAX_SIZE) {
    throw new Error(`the scene's USD layer is ${size} bytes, more than a .usdz holds (4 GiB)`);
  }
}

/**
 * The local header of the package's entry at offset 0: its length is a multiple of 64, so the
 * data after it is aligned. The same length for any size and CRC (a writer rewrites it).
 */
export function usdzLocalHeader(name: string, size: number, crc: number): Uint8Array {
  checkSize(size);
  const nameBytes = new TextEncoder().encode(name);
  let pad = (USDZ_ALIGNMENT - ((30 + nameBytes.length) % USDZ_ALIGNMENT)) % USDZ_ALIGNMENT;
  if (pad > 0 && pad < 4) pad += USDZ_ALIGNMENT; // an extra field is at least its 4-byte header
  const out = new Uint8Array(30 + nameBytes.length + pad);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x04034b50, true);
  view.setUint16(4, 20, true); // version needed
  view.setUint16(6, 0, true); // flags
  view.setUint16(8, 0, true); // stored
  view.setUint16(10, DOS_TIME, true);
  view.setUint16(12, DOS_DATE, true);
  view.setUint32(14, crc, true);
  view.setUint32(18, size, true);
  view.setUint32(22, size, true);
  view.setUint16(26, nameBytes.length, true);
  view.setUint16(28, pad, true);
  out.set(nameBytes, 30);
  if (pad > 0) {
    view.setUint16(30 + nameBytes.length, PADDING_ID, true);
    view.setUint16(32 + nameBytes.length, pad - 4, true);
  }
  return out;
}

/** The central directory and its end record, after the entry's data. */
export function usdzTrailer(
  name: string,
  size: number,
  crc: number,
  headerLength: number,
): Uint8Array {
  checkSize(size);
  const nameBytes = new TextEncoder().encode(name);
  const central = 46 + nameBytes.length;
  const out = new Uint8Array(central + 22);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x02014b50, true);
  view.setUint16(4, 20, true); // version made by
  view.setUint16(6, 20, true); // version needed
  view.setUint16(8, 0, true);
  view.setUint16(10, 0, true);
  view.setUint16(12, DOS_TIME, true);
  view.setUint16(14, DOS_DATE, true);
  view.setUint32(16, crc, true);
  view.setUint32(20, size, true);
  view.setUint32(24, size, true);
  view.setUint16(28, nameBytes.length, true);
  // extra, comment, disk, internal and external attributes: 0; the local header at 0.
  out.set(nameBytes, 46);
  const directoryOffset = headerLength + size;
  if (directoryOffset > USDZ_MAX_SIZE) checkSize(directoryOffset);
  view.setUint32(central, 0x06054b50, true);
  view.setUint16(central + 8, 1, true);
  view.setUint16(central + 10, 1, true);
  view.setUint32(central + 12, central, true);
  view.setUint32(central + 16, directoryOffset, true);
  return out;
}

/** The .usdz bytes holding the layer `data` under `name` (in memory: the editor's export). */
export function usdzPackage(name: string, data: Uint8Array): Uint8Array {
  const crc = crc32(data);
  const header = usdzLocalHeader(name, data.length, crc);
  const trailer = usdzTrailer(name, data.length, crc, header.length);
  const out = new Uint8Array(header.length + data.length + trailer.length);
  out.set(header, 0);
  out.set(data, header.length);
  out.set(trailer, header.length + data.length);
  return out;
}

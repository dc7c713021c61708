// The .usdz package (web/share/usdz.ts): zip's CRC-32, one stored entry whose data starts at a
// multiple of 64 bytes whatever its name's length, read back by a zip reader (fflate's) as the
// same bytes.
import { unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';

import { crc32, usdzEntryName, usdzLocalHeader, usdzPackage } from '../../web/share/usdz.js';

describe('usdz', () => {
  it('CRC-32 is zip’s (the check value of "123456789"), also in pieces', () => {
    const bytes = new TextEncoder().encode('123456789');
    expect(crc32(bytes)).toBe(0xcbf43926);
    expect(crc32(bytes.subarray(4), crc32(bytes.subarray(0, 4)))).toBe(0xcbf43926);
  });

  it('the data starts at a multiple of 64 for every name length', () => {
    for (let n = 1; n <= 130; n++) {
      const header = usdzLocalHeader('a'.repeat(n), 10, 0);
      expect(header.length % 64).toBe(0);
      const view = new DataView(header.buffer);
      expect(30 + view.getUint16(26, true) + view.getUint16(28, true)).toBe(header.length);
    }
  });

  it('a zip reader reads the one stored entry back', () => {
    const layer = new TextEncoder().encode('#usda 1.0\n(\n    upAxis = "Y"\n)\n');
    const bytes = usdzPackage('shot.usda', layer);
    const files = unzipSync(bytes);
    expect(Object.keys(files)).toEqual(['shot.usda']);
    expect(files['shot.usda']).toEqual(layer);
    const view = new DataView(bytes.buffer);
    expect(view.getUint16(8, true)).toBe(0); // stored
    expect(view.getUint16(6, true)).toBe(0); // no data descriptor
    expect(bytes.subarray(64, 64 + 9)).toEqual(layer.subarray(0, 9));
  });

  it('entry names are plain ASCII layer names', () => {
    expect(usdzEntryName('autumn shot')).toBe('autumn_shot.usda');
    expect(usdzEntryName('été')).toBe('t_.usda');
    expect(usdzEntryName('')).toBe('scene.usda');
  });
});

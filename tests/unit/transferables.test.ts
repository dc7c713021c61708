// transferablesOf, the transfer list the workers post their replies with: every buffer a reply
// reaches, at any depth and inside arrays, once; never the buffer behind a partial view.
// tests/wasm/worker-transfers.test.ts checks it against the replies the workers really make.
import { describe, expect, it } from 'vitest';

import { transferablesOf } from '../../web/worker/protocol.js';

describe('transferablesOf', () => {
  it('finds typed arrays in arrays and nested deeper than a snapshot is today', () => {
    const deep = new Float64Array(4);
    const inArray = new Uint32Array(3);
    const bytes = new ArrayBuffer(8);
    const reply = {
      a: { b: { c: { d: { e: { frames: deep } } } } },
      worlds: [{ frames: inArray }, 3, 'text', null],
      raw: bytes,
    };
    expect(new Set(transferablesOf(reply))).toEqual(new Set([deep.buffer, inArray.buffer, bytes]));
  });

  it('lists a buffer once however many arrays view it', () => {
    const buffer = new ArrayBuffer(24);
    const reply = { f: new Float64Array(buffer), b: new Uint8Array(buffer), again: buffer };
    expect(transferablesOf(reply)).toEqual([buffer]);
  });

  it('leaves out a view on part of a larger buffer (it is copied, the buffer kept)', () => {
    const whole = new Float64Array(10);
    expect(transferablesOf({ part: whole.subarray(2, 5) })).toEqual([]);
    expect(transferablesOf({ part: whole.subarray(0, 5) })).toEqual([]);
  });

  it('has nothing to move in plain data, and survives a cycle', () => {
    const cyclic: { self?: unknown; n: number[] } = { n: [1, 2, 3] };
    cyclic.self = cyclic;
    expect(transferablesOf(cyclic)).toEqual([]);
    expect(transferablesOf(null)).toEqual([]);
    expect(transferablesOf(7)).toEqual([]);
  });
});

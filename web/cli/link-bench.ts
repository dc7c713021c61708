// Share-link figures of `hedgehog bench` (targets.md, Reliability: "no hang over 100 ms" for
// any link): decoding 10 000 randomly mutated links of the leaf, beside the valid links they
// came from; refusing a link of 3 MB and a compression bomb (20 MB of JSON in < 100 KB),
// beside inflating that bomb whole. tests/unit/link.test.ts checks the same links end in a
// design or a message; the times are here.
import { deflateSync, inflateSync } from 'fflate';

import type { Design, HistoryEntry } from '../design/types.js';
import { toBase64Url } from '../share/base64url.js';
import { decodeLink, encodeLink, originFingerprint } from '../share/link.js';
import { median, round, samples } from './bench-timing.js';

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_=+/.%#<"\u00e9';

/**
 * `count` mutations of the `sources` links (taken in turn), each 1–4 bit flips (7-bit),
 * truncations (either end) or insertions of 1–8 characters; the same for the same `seed`.
 */
export function mutatedLinks(sources: readonly string[], count: number, seed: number): string[] {
  let state = seed >>> 0;
  const next = () => (state = (Math.imul(state ^ (state >>> 13), 0x5bd1e995) + 1) >>> 0) / 2 ** 32;
  const pick = (n: number) => Math.floor(next() * n);
  const out: string[] = [];
  for (let n = 0; n < count; n++) {
    let text = sources[n % sources.length];
    const mutations = 1 + pick(4);
    for (let m = 0; m < mutations; m++) {
      const at = pick(text.length);
      const kind = pick(3);
      if (kind === 0) {
        const c = text.charCodeAt(at) ^ (1 << pick(7));
        text = text.slice(0, at) + String.fromCharCode(c) + text.slice(at + 1);
      } else if (kind === 1) {
        text = next() < 0.5 ? text.slice(0, at) : text.slice(at);
      } else {
        const inserted = Array.from({ length: 1 + pick(8) }, () => ALPHABET[pick(ALPHABET.length)]);
        text = text.slice(0, at) + inserted.join('') + text.slice(at);
      }
    }
    out.push(text);
  }
  return out;
}

/** A link of any payload (hostile links the encoder would never make). */
function rawLink(payload: string): string {
  return 'h1.' + toBase64Url(deflateSync(new TextEncoder().encode(payload)));
}

/** The leaf as the editor links it, and the same with 50 scale strokes of 14 arrows each. */
function leafLinks(leaf: Design): string[] {
  const presetOrigin = { name: 'leaf', fingerprint: originFingerprint(leaf.origin) };
  const history: HistoryEntry[] = Array.from({ length: 50 }, (_, n) => ({
    field: n % 3 ? 'force' : 'torque',
    op: 'scale',
    indices: Array.from({ length: 14 }, (_, i) => (37 * n + i) % 500),
    weights: Array.from({ length: 14 }, (_, i) => 1 - i / 16),
    factor: 1 + ((n % 7) - 3) / 20,
  }));
  return [encodeLink(leaf, { presetOrigin }), encodeLink({ ...leaf, history }, { presetOrigin })];
}

export function linkBenchFigures(leaf: Design): Record<string, unknown> {
  const sources = leafLinks(leaf);
  const valid = sources.flatMap((link) => samples(() => decodeLink(link)));
  const mutated = mutatedLinks(sources, 10_000, 987654321);
  const times = mutated.map((text) => {
    const start = performance.now();
    decodeLink(text);
    return performance.now() - start;
  });
  // The slowest mutation timed again: a pause of the machine is not the link's.
  const worst = times.indexOf(Math.max(...times));
  const slowest = Math.min(...samples(() => decodeLink(mutated[worst]), 5, 0));
  const long = 'h1.' + 'A'.repeat(3 * 1024 * 1024);
  const json = '{"design":{"name":"' + 'a'.repeat(20 * 1024 * 1024) + '"}}';
  const bomb = rawLink(json);
  const bombBytes = deflateSync(new TextEncoder().encode(json));
  return {
    link_decode_ms: round(median(valid)),
    link_mutated_decode_ms: round(median(times)),
    link_mutated_decode_max_ms: round(slowest),
    link_too_long_refused_ms: round(median(samples(() => decodeLink(long)))),
    link_bomb_refused_ms: round(median(samples(() => decodeLink(bomb)))),
    link_bomb_inflate_ms: round(median(samples(() => inflateSync(bombBytes)))),
    link_bomb_kb: round(bomb.length / 1024),
  };
}

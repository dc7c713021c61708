// Shards of a scene for a farm (docs/scenes.md "Shards and merge"): `--shard i/n` runs the
// objects whose index is ≡ i − 1 (mod n), and its output carries a record (shard i of n, the
// scene's fingerprint, its seed and object count) that `hedgehog merge` checks: shards of one
// scene and seed only, each shard once, none missing.
import { createHash } from 'node:crypto';

import type { ShardRecord } from '../share/scene-outputs.js';
import type { PreparedScene } from '../scene/run.js';
import { UsageError } from './args.js';

export interface ShardChoice {
  /** 1 … of. */
  index: number;
  of: number;
}

/** Most shards of one scene: one per object at most, and never more than this. */
export const MAX_SHARDS = 100000;

/** `--shard i/n`: two integers, 1 ≤ i ≤ n. */
export function parseShard(text: string | undefined): ShardChoice | undefined {
  if (text === undefined) return undefined;
  const match = /^\s*(\d+)\s*\/\s*(\d+)\s*$/.exec(text);
  const expected = 'expected i/n, shard i of n with 1 ≤ i ≤ n (e.g. 2/8)';
  if (!match) throw new UsageError(`--shard ${text}: ${expected}`);
  const index = Number(match[1]);
  const of = Number(match[2]);
  if (of < 1) throw new UsageError(`--shard ${text}: no shards (n = ${of}); ${expected}`);
  if (of > MAX_SHARDS) throw new UsageError(`--shard ${text}: more than ${MAX_SHARDS} shards`);
  if (index < 1 || index > of) {
    throw new UsageError(`--shard ${text}: there is no shard ${index} of ${of}; ${expected}`);
  }
  return { index, of };
}

/** The objects of shard i/n of a scene of `count` objects: index ≡ i − 1 (mod n), ascending. */
export function shardIndices(choice: ShardChoice, count: number): number[] {
  const indices: number[] = [];
  for (let k = choice.index - 1; k < count; k += choice.of) indices.push(k);
  return indices;
}

/** An array's bytes as they are in memory. */
function bytesOf(array: ArrayBufferView): Uint8Array {
  return new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
}

/**
 * The scene's fingerprint: SHA-256 (first 128 bits, hex) of the prepared scene (every setting
 * and every design as opened, with its history), its designs' materials and its set's
 * triangles in scene coordinates (the set file names a mesh whose bytes may change). Two runs
 * of one scene file, or of files that mean the same scene, have the same fingerprint.
 */
export function sceneFingerprint(prepared: PreparedScene): string {
  const text = JSON.stringify({ scene: prepared.scene, kinds: prepared.kinds });
  const hash = createHash('sha256').update(text);
  if (prepared.set) {
    hash.update(bytesOf(prepared.set.vertices)).update(bytesOf(prepared.set.triangles));
  }
  return hash.digest('hex').slice(0, 32);
}

/** The record a shard's output carries. */
export function shardRecord(prepared: PreparedScene, choice: ShardChoice): ShardRecord {
  return {
    index: choice.index,
    of: choice.of,
    scene: sceneFingerprint(prepared),
    seed: prepared.scene.seed,
    count: prepared.scene.count,
  };
}

/** A shard output given to merge: where it is and the record it carries. */
export interface ShardPart {
  path: string;
  record: ShardRecord;
}

const ONE_SCENE = 'merge joins the shards of one scene and seed';

/** Whether `value` is a shard's record (as the outputs write it). */
export function isShardRecord(value: unknown): value is ShardRecord {
  const r = value as Record<string, unknown> | null;
  const whole = (x: unknown) => typeof x === 'number' && Number.isInteger(x) && x >= 0;
  return (
    typeof r === 'object' &&
    r !== null &&
    whole(r.index) &&
    whole(r.of) &&
    whole(r.count) &&
    whole(r.seed) &&
    typeof r.scene === 'string' &&
    (r.index as number) >= 1 &&
    (r.index as number) <= (r.of as number) &&
    (r.of as number) <= (r.count as number)
  );
}

/**
 * The parts in shard order, 1 … n: refused (a UsageError naming the files) where they are of
 * different scenes, seeds or splits, where a shard is given twice or one is missing.
 */
export function orderShards(parts: readonly ShardPart[]): ShardPart[] {
  const [first] = parts;
  const a = first.record;
  for (const part of parts.slice(1)) {
    const b = part.record;
    if (b.seed !== a.seed) {
      throw new UsageError(
        `${part.path}: a shard of seed ${b.seed}, but ${first.path} is of seed ${a.seed}; ${ONE_SCENE}`,
      );
    }
    if (b.scene !== a.scene || b.count !== a.count) {
      throw new UsageError(
        `${part.path}: a shard of another scene than ${first.path} (scene ${b.scene}, not ${a.scene}); ${ONE_SCENE}`,
      );
    }
    if (b.of !== a.of) {
      throw new UsageError(
        `${part.path}: shard ${b.index}/${b.of}, but ${first.path} is shard ${a.index}/${a.of}; merge joins the shards of one split`,
      );
    }
  }
  const byIndex = new Map<number, ShardPart>();
  for (const part of parts) {
    const seen = byIndex.get(part.record.index);
    if (seen) {
      throw new UsageError(
        `${seen.path} and ${part.path} are both shard ${part.record.index}/${a.of}`,
      );
    }
    byIndex.set(part.record.index, part);
  }
  const missing: string[] = [];
  for (let i = 1; i <= a.of; i++) if (!byIndex.has(i)) missing.push(`${i}/${a.of}`);
  if (missing.length > 0) {
    const given = [...byIndex.keys()].sort((x, y) => x - y).map((i) => `${i}/${a.of}`);
    const shown = missing.length > 10 ? [...missing.slice(0, 10), '…'] : missing;
    throw new UsageError(
      `shard${missing.length > 1 ? 's' : ''} ${shown.join(', ')} missing (given: ${given.join(', ')})`,
    );
  }
  return Array.from({ length: a.of }, (_, i) => byIndex.get(i + 1)!);
}

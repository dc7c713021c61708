// `hedgehog merge PART… -o out.json|out.usda|out.glb` (formats.md "Contact, sets, USD,
// shards"; docs/scenes.md "Shards and merge"): the outputs of `hedgehog scene --shard i/n`
// joined into the whole scene's. Every part is read and checked first (each a shard of the
// output's kind, of one scene, seed and split, each shard once, none missing: shard.ts), and
// only then is the output written:
// - .json: the shards' objects interleaved back into object order, streamed line by line;
//   the text equals the whole scene's `hedgehog scene -o all.json` byte for byte;
// - .usda: a root layer with the stage's metadata that sublayers the shards (by paths relative
//   to it: keep them beside it);
// - .glb: one file, the same bytes as the whole scene's .glb (share/scene-gltf-merge.ts).
import { readFileSync, realpathSync } from 'node:fs';
import { dirname, relative, resolve, sep } from 'node:path';

import type { HedgehogCore } from '../core/core.js';
import type { ShardRecord } from '../share/scene-outputs.js';
import { mergeSceneGlbs, readGlb, setNodes } from '../share/scene-gltf-merge.js';
import type { GlbFile } from '../share/scene-gltf-merge.js';
import { parseLayerHeader, rootLayer } from '../share/scene-usd.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { outputFormat } from './io.js';
import { LineReader } from './line-reader.js';
import { withOutput } from './output-file.js';
import type { ShardPart } from './shard.js';
import { isShardRecord, orderShards, shardIndices } from './shard.js';

const USAGE = 'usage: hedgehog merge PART… -o out.json|out.usda|out.glb';
const FORMATS = ['json', 'usda', 'glb'] as const;

function notAShard(path: string, why?: string): UsageError {
  const detail = why ? ` (${why})` : '';
  return new UsageError(`${path}: not a shard of hedgehog scene --shard i/n${detail}`);
}

function readBytes(path: string): Buffer {
  try {
    return readFileSync(path);
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    throw new UsageError(`${path}: ${code === 'ENOENT' ? 'no such file' : String(error)}`);
  }
}

// --- JSON -------------------------------------------------------------------------------------

const OBJECTS_LINE = '  "objects": [';
const SHARD_LINE = '  "shard": ';
const ENTRY_OPEN = '    {';

interface JsonPart extends ShardPart {
  /** The header's text without its shard line, through `"objects": [`. */
  header: string;
  reader: LineReader;
}

/** A shard's JSON opened: its header read and checked, its reader at its first object. */
function openJsonPart(path: string): JsonPart {
  readBytes(path); // a clear message where it is missing
  const reader = new LineReader(path);
  const lines: string[] = [];
  for (let line = reader.next(); line !== OBJECTS_LINE; line = reader.next()) {
    if (line === undefined || lines.length > 100000) throw notAShard(path, 'no "objects" list');
    lines.push(line);
  }
  let header: Record<string, unknown>;
  try {
    header = JSON.parse(`${lines.join('\n')}\n${OBJECTS_LINE}]}`);
  } catch {
    throw notAShard(path, 'not a scene result JSON');
  }
  if (header.format !== 'hedgehog-scene-result') throw notAShard(path, 'not a scene result');
  if (!isShardRecord(header.shard)) throw notAShard(path, 'a whole scene, or no shard record');
  const own = lines.filter((line) => !line.startsWith(SHARD_LINE));
  return { path, record: header.shard, header: [...own, OBJECTS_LINE].join('\n'), reader };
}

/** The next object's entry of a shard (its lines, without a trailing comma). */
function nextEntry(part: JsonPart): string {
  const { reader, path } = part;
  const broken = () =>
    notAShard(path, `an object's entry is broken or missing at line ${reader.lineNumber}`);
  const first = reader.next();
  if (first === undefined) throw broken();
  let lines: string[];
  if (first === ENTRY_OPEN) {
    lines = [first];
    for (;;) {
      const line = reader.next();
      if (line === undefined) throw broken();
      lines.push(line);
      if (line === '    }' || line === '    },') break;
    }
  } else if (first.startsWith(`${ENTRY_OPEN} `)) {
    lines = [first];
  } else {
    throw broken();
  }
  const text = lines.join('\n').replace(/,$/, '');
  try {
    JSON.parse(text);
  } catch {
    throw broken();
  }
  return text;
}

function mergeJson(paths: readonly string[], out: string): Promise<void> {
  const parts = orderShards(paths.map(openJsonPart)) as JsonPart[];
  for (const part of parts.slice(1)) {
    if (part.header !== parts[0].header) {
      throw new UsageError(
        `${part.path}: its header differs from ${parts[0].path}'s; merge joins the shards of one scene and seed`,
      );
    }
  }
  const { count, of } = parts[0].record;
  return withOutput(out, (output) => {
    output.write(parts[0].header);
    for (let g = 0; g < count; g++) {
      output.write(`${g === 0 ? '' : ','}\n${nextEntry(parts[g % of])}`);
    }
    for (const part of parts) {
      const rest = [part.reader.next(), part.reader.next(), part.reader.next()];
      const closed = rest[0] === '  ]' && rest[1] === '}' && (rest[2] ?? '') === '';
      if (!closed || part.reader.next() !== undefined) {
        const expected = shardIndices(part.record, count).length;
        throw notAShard(part.path, `more than its ${expected} objects, or a broken end`);
      }
    }
    output.write('\n  ]\n}\n');
  });
}

// --- USD --------------------------------------------------------------------------------------

/** A shard's record from its layer's customLayerData (share/scene-outputs.ts shardLayerData). */
function usdRecord(data: Record<string, string | number>): ShardRecord | null {
  const record = {
    index: data.hedgehogShard,
    of: data.hedgehogShards,
    scene: data.hedgehogScene,
    seed: data.hedgehogSeed,
    count: data.hedgehogCount,
  };
  return isShardRecord(record) ? record : null;
}

/** An asset path from the root layer's folder to `path`, `/`-separated, `./`-anchored. */
function assetPath(from: string, path: string): string {
  const rel = relative(from, resolve(path)).split(sep).join('/');
  return rel.startsWith('../') ? rel : `./${rel}`;
}

function mergeUsda(paths: readonly string[], out: string): Promise<void> {
  const read = paths.map((path) => {
    const text = readBytes(path)
      .subarray(0, 1 << 16)
      .toString('utf8');
    const header = parseLayerHeader(text);
    if (!header) throw notAShard(path, 'not a .usda written by hedgehog scene');
    const record = usdRecord(header.data);
    if (!record) throw notAShard(path, 'a whole scene, or no shard record');
    return { path, record, header };
  });
  const parts = orderShards(read) as typeof read;
  const lines = parts[0].header.lines;
  const { scene, seed, count, of } = parts[0].record;
  const folder = dirname(resolve(out));
  const sublayers = parts.map((part) => {
    const path = assetPath(folder, part.path);
    if (path.includes('@')) throw new UsageError(`${part.path}: a USD asset path cannot hold "@"`);
    return path;
  });
  const data = {
    hedgehogScene: scene,
    hedgehogSeed: seed,
    hedgehogCount: count,
    hedgehogShards: of,
  };
  return withOutput(out, (output) => output.write(rootLayer(lines, data, sublayers)));
}

// --- glTF -------------------------------------------------------------------------------------

function mergeGlb(paths: readonly string[], out: string): Promise<void> {
  const read = paths.map((path) => {
    let file: GlbFile;
    try {
      file = readGlb(readBytes(path));
    } catch (error) {
      if (error instanceof UsageError) throw error;
      throw notAShard(path, (error as Error).message);
    }
    const record: unknown = file.json.asset?.extras?.hedgehogShard;
    if (!isShardRecord(record)) throw notAShard(path, 'a whole scene, or no shard record');
    const expected = shardIndices(record, record.count).length;
    const objects = (file.json.nodes?.length ?? 0) - setNodes(file.json).length;
    if (objects !== expected) {
      throw notAShard(path, `${objects} object nodes, not its ${expected} objects`);
    }
    return { path, record, file };
  });
  const parts = orderShards(read) as typeof read;
  const bytes = mergeSceneGlbs(
    parts.map((p) => p.file),
    parts[0].record.count,
  );
  return withOutput(out, (output) => output.write(bytes));
}

// ----------------------------------------------------------------------------------------------

/** Whether two paths are the same file (where both exist). */
function sameFile(a: string, b: string): boolean {
  try {
    return realpathSync(a) === realpathSync(b);
  } catch {
    return resolve(a) === resolve(b);
  }
}

export async function mergeCommand(_core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o']);
  const out = stringOption(args, '-o');
  const paths = args.positionals;
  if (!out || paths.length === 0) throw new UsageError(USAGE);
  const format = outputFormat(out, FORMATS);
  for (const path of paths) {
    const ext = /\.([A-Za-z]+)$/.exec(path)?.[1]?.toLowerCase();
    if (ext !== format) {
      throw new UsageError(`${path}: merge -o ${out} joins .${format} shards, not this file`);
    }
    if (sameFile(path, out)) throw new UsageError(`-o ${out}: it is one of the parts`);
  }
  if (format === 'json') await mergeJson(paths, out);
  else if (format === 'usda') await mergeUsda(paths, out);
  else await mergeGlb(paths, out);
}

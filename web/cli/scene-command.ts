// `hedgehog scene scene.json [-o out.glb|out.json|out.csv|out.usda|out.usdz] [--threads N]
// [--shard i/n]` (formats.md "New commands", "Contact, sets, USD, shards"): the scene read and
// checked in full (designs named by file are read relative to the scene file, and so is its
// set mesh: scene/set-mesh.ts), the output opened (a path that cannot be written is bad input,
// found before any fall runs), its objects (a shard's: shard.ts) simulated on N worker threads
// (default: every core; 1: in this thread), and then the output written chunk by chunk to a
// temporary file renamed into place at the end (output-file.ts). A progress line goes to
// stderr when it is a terminal; keys the scene format does not know are reported there and
// ignored.
import { readFileSync, statSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { basename, dirname, resolve } from 'node:path';

import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import { fail } from '../design/readers.js';
import { MAX_IMPORT_BYTES } from '../engine/mesh-import.js';
import type { ShardRecord } from '../share/scene-outputs.js';
import {
  sceneResultCsvChunks,
  sceneResultGlb,
  sceneResultJsonChunks,
  sceneResultUsdaChunks,
} from '../share/scene-outputs.js';
import type { SceneRun } from '../scene/run.js';
import type { Scene } from '../scene/scene.js';
import { sceneSetMesh } from '../scene/set-mesh.js';
import { inThreadRunner, prepareScene, runScene } from '../scene/run.js';
import { parseSceneText } from '../scene/validate.js';
import type { DesignFiles } from '../scene/validate.js';
import { usdzEntryName } from '../share/usdz.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { outputFormat, publicAssets, readInput } from './io.js';
import type { OutputFile } from './output-file.js';
import { withOutput } from './output-file.js';
import { writeUsdz } from './usdz-file.js';
import { workerRunner } from './scene-pool.js';
import { parseShard, shardIndices, shardRecord } from './shard.js';

const USAGE =
  'usage: hedgehog scene scene.json [-o out.glb|out.json|out.csv|out.usda|out.usdz] [--threads N] [--shard i/n]';

/** The outputs by extension, and those a shard may write (the ones `hedgehog merge` joins). */
const FORMATS = ['json', 'csv', 'glb', 'usda', 'usdz'] as const;
type Format = (typeof FORMATS)[number];
const SHARD_FORMATS: readonly Format[] = ['json', 'usda', 'glb'];

/** Most worker threads one run starts. */
export const MAX_THREADS = 256;

function threadCount(text: string | undefined): number {
  if (text === undefined) return availableParallelism();
  const n = text.trim() === '' ? NaN : Number(text);
  if (!Number.isInteger(n) || n < 1 || n > MAX_THREADS) {
    throw new UsageError(`--threads ${text}: expected an integer in [1, ${MAX_THREADS}]`);
  }
  return n;
}

/** Design files relative to the scene file's folder. */
function filesBeside(scenePath: string): DesignFiles {
  const folder = dirname(resolve(scenePath));
  return {
    read(name: string) {
      try {
        return readFileSync(resolve(folder, name), 'utf8');
      } catch (error) {
        const code = (error as NodeJS.ErrnoException).code;
        const reason =
          code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'a folder' : String(error);
        throw new Error(reason, { cause: error });
      }
    },
  };
}

/** The scene's set mesh read from beside the scene file (null: it has none). */
function setBeside(scenePath: string, scene: Scene): TriangleMesh | null {
  if (!scene.set) return null;
  const file = resolve(dirname(resolve(scenePath)), scene.set.mesh);
  let bytes: Uint8Array;
  try {
    const size = statSync(file).size;
    if (size > MAX_IMPORT_BYTES) {
      fail(
        'set.mesh',
        `${scene.set.mesh}: the file is larger than ${MAX_IMPORT_BYTES / 2 ** 20} MB`,
      );
    }
    bytes = readFileSync(file);
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    if (!code) throw error;
    const reason = code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'a folder' : code;
    fail('set.mesh', `${scene.set.mesh}: ${reason} (${file})`);
  }
  return sceneSetMesh(scene, scene.set, bytes);
}

/** A progress line on stderr, rewritten in place (only where stderr is a terminal). */
function progressLine(): ((done: number, total: number) => void) | undefined {
  if (!process.stderr.isTTY) return undefined;
  return (done, total) => {
    process.stderr.write(`\rscene: ${done}/${total} objects`);
    if (done === total) process.stderr.write('\n');
  };
}

/** The run written as `format` (a shard's record in it where there is one). */
function writeRun(
  output: OutputFile,
  format: Format,
  run: SceneRun,
  shard: ShardRecord | undefined,
): void {
  const set = run.prepared.set; // in scene coordinates (scene/set-mesh.ts)
  switch (format) {
    case 'json':
      for (const chunk of sceneResultJsonChunks(run, shard)) output.write(chunk);
      return;
    case 'csv':
      for (const chunk of sceneResultCsvChunks(run)) output.write(chunk);
      return;
    case 'glb':
      output.write(sceneResultGlb(run, shard));
      return;
    case 'usda':
      for (const chunk of sceneResultUsdaChunks(run, { shard, set })) output.write(chunk);
      return;
    case 'usdz': {
      const stem = basename(output.path ?? 'scene').replace(/\.usdz$/i, '');
      writeUsdz(output, usdzEntryName(stem), sceneResultUsdaChunks(run, { shard, set }));
      return;
    }
  }
}

export async function sceneCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o', '--threads', '--shard']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const out = stringOption(args, '-o');
  const format = outputFormat(out, FORMATS);
  const threads = threadCount(stringOption(args, '--threads'));
  const choice = parseShard(stringOption(args, '--shard'));
  if (choice && !SHARD_FORMATS.includes(format)) {
    throw new UsageError(
      `--shard ${choice.index}/${choice.of}: a shard writes .json, .usda or .glb (the outputs hedgehog merge joins), not .${format}`,
    );
  }

  const { scene, ignored } = parseSceneText(readInput(path, 'scene'), filesBeside(path));
  if (choice && choice.of > scene.count) {
    throw new UsageError(
      `--shard ${choice.index}/${choice.of}: the scene has ${scene.count} objects, so at most ${scene.count} shards`,
    );
  }
  for (const key of ignored) process.stderr.write(`hedgehog scene: ${key}: unknown key, ignored\n`);
  const set = setBeside(path, scene);
  await withOutput(out, async (output) => {
    const prepared = await prepareScene(core, publicAssets, scene, set);
    for (const note of prepared.notes) process.stderr.write(`hedgehog scene: ${note}\n`);
    const runner = threads === 1 ? inThreadRunner(core, prepared) : workerRunner(prepared, threads);
    const indices = choice ? shardIndices(choice, scene.count) : undefined;
    const run = await runScene(prepared, runner, { onProgress: progressLine(), indices });
    writeRun(output, format, run, choice ? shardRecord(prepared, choice) : undefined);
  });
}

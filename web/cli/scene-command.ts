// `hedgehog scene scene.json [-o out.glb|out.json|out.csv] [--threads N]` (formats.md "New
// commands"): the scene read and checked in full (designs named by file are read relative to
// the scene file), its objects simulated on N worker threads (default: every core; 1: in this
// thread), and only then the output written. A scene's set mesh is read beside the scene file
// too (scene/set-mesh.ts). A progress line goes to stderr when it is a
// terminal; keys the scene format does not know are reported there and ignored.
import { readFileSync, statSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { dirname, resolve } from 'node:path';

import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import { fail } from '../design/readers.js';
import { MAX_IMPORT_BYTES } from '../engine/mesh-import.js';
import type { Scene } from '../scene/scene.js';
import { sceneSetMesh } from '../scene/set-mesh.js';
import { sceneResultCsv, sceneResultGlb, sceneResultJson } from '../scene/outputs.js';
import { inThreadRunner, prepareScene, runScene } from '../scene/run.js';
import { parseSceneText } from '../scene/validate.js';
import type { DesignFiles } from '../scene/validate.js';
import { parseArgs, stringOption, UsageError } from './args.js';
import { publicAssets, readInput, writeOutput } from './io.js';
import { workerRunner } from './scene-pool.js';

const USAGE = 'usage: hedgehog scene scene.json [-o out.glb|out.json|out.csv] [--threads N]';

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

export async function sceneCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, ['-o', '--threads']);
  const [path] = args.positionals;
  if (!path || args.positionals.length > 1) throw new UsageError(USAGE);
  const out = stringOption(args, '-o');
  const format = out?.toLowerCase().match(/\.(json|csv|glb)$/)?.[1] ?? (out ? undefined : 'json');
  if (!format) throw new UsageError(`-o ${out}: the output must end in .json, .csv or .glb`);
  const threads = threadCount(stringOption(args, '--threads'));

  const { scene, ignored } = parseSceneText(readInput(path, 'scene'), filesBeside(path));
  for (const key of ignored) process.stderr.write(`hedgehog scene: ${key}: unknown key, ignored\n`);
  const set = setBeside(path, scene);
  const prepared = await prepareScene(core, publicAssets, scene, set);
  for (const note of prepared.notes) process.stderr.write(`hedgehog scene: ${note}\n`);
  const runner = threads === 1 ? inThreadRunner(core, prepared) : workerRunner(prepared, threads);
  const run = await runScene(prepared, runner, { onProgress: progressLine() });
  const data =
    format === 'glb'
      ? sceneResultGlb(run)
      : format === 'csv'
        ? sceneResultCsv(run)
        : sceneResultJson(run);
  writeOutput(out, data);
}

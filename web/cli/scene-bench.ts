// The scene figure of targets.md for `hedgehog bench`: `scene_ms`, a scene of 200 leaves over
// 12 s at 30 fps in gusty wind (the example scene of docs/scenes.md with the leaf preset)
// prepared and run on a pool of worker threads over every core, as `hedgehog scene` runs it
// (the workers' start and core load included, the output file not); beside it the baseline,
// the same 200 falls one after the other in this thread. Medians of SCENE_RUNS runs after one
// warm-up each (a run is seconds long).
import { availableParallelism } from 'node:os';

import type { HedgehogCore } from '../core/core.js';
import { buildPreset } from '../engine/preset-library.js';
import type { ObjectRunner, PreparedScene } from '../scene/run.js';
import { inThreadRunner, prepareScene, runScene } from '../scene/run.js';
import { parseScene } from '../scene/validate.js';
import { publicAssets } from './io.js';
import { workerRunner } from './scene-pool.js';

export const SCENE_RUNS = 5;

/** The benchmark's scene: the example of docs/scenes.md, 200 leaves. */
export async function benchScene(core: HedgehogCore) {
  const leaf = await buildPreset(core, publicAssets, 'leaf');
  return parseScene({
    name: 'bench: 200 leaves',
    designs: [{ design: leaf }],
    emitter: { shape: 'box', center: [0, 4, 0], size: [3, 0.5, 3] },
    count: 200,
    release: [0, 6],
    seed: 7,
    variation: { tilt: 30, yaw: 180, spin: 2, throw: 0.3, size: 0.15 },
    air: { density: 1.225, wind: [1.5, 0, 0], gust: { seed: 3, intensity: [0.8, 0.3] } },
    ground: 0,
    duration: 12,
    fps: 30,
  }).scene;
}

async function medianMs(work: () => Promise<unknown>, runs: number): Promise<number> {
  await work();
  const samples: number[] = [];
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    await work();
    samples.push(performance.now() - start);
  }
  samples.sort((a, b) => a - b);
  const mid = samples.length >> 1;
  return samples.length % 2 ? samples[mid] : (samples[mid - 1] + samples[mid]) / 2;
}

export async function sceneBenchFigures(core: HedgehogCore): Promise<Record<string, number>> {
  const scene = await benchScene(core);
  const threads = availableParallelism();
  const timed = (runner: (prepared: PreparedScene) => ObjectRunner) =>
    medianMs(async () => {
      const prepared = await prepareScene(core, publicAssets, scene);
      return runScene(prepared, runner(prepared));
    }, SCENE_RUNS);
  const round = (x: number) => Number(x.toPrecision(4));
  return {
    scene_ms: round(await timed((prepared) => workerRunner(prepared, threads))),
    scene_baseline_ms: round(await timed((prepared) => inThreadRunner(core, prepared))),
    scene_threads: threads,
  };
}

// The non-browser figures of targets.md, each the median of at least 20 runs after a warm-up,
// each beside its baseline measured in the same process: one JSON object on stdout.
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

import type { EditRequest, HedgehogCore } from '../core/core.js';
import type { Design } from '../design/types.js';
import { packageRoot } from '../core/load-node.js';
import { designFields } from '../engine/editing.js';
import { buildPreset } from '../engine/preset-library.js';
import { bodyMesh, contactVertices } from '../engine/body-mesh.js';
import { runEnsemble } from '../engine/ensemble-run.js';
import { ensembleWorlds } from '../explore/ensemble-worlds.js';
import { simulateRaw } from '../engine/simulation.js';
import { parseArgs } from './args.js';
import { publicAssets, writeOutput } from './io.js';
import { median, round, time } from './bench-timing.js';
import { linkBenchFigures } from './link-bench.js';
import { meshBenchFigures } from './mesh-bench.js';
import { sceneBenchFigures } from './scene-bench.js';
import { steerBenchFigures } from '../steer/steer-bench.js';

/** Like time(), with fresh input made (untimed) before every run. */
function timeEach<T>(make: () => T, work: (input: T) => void, runs = 20, warmup = 2): number {
  for (let i = 0; i < warmup; i++) work(make());
  const samples: number[] = [];
  for (let i = 0; i < runs; i++) {
    const input = make();
    const start = performance.now();
    work(input);
    samples.push(performance.now() - start);
  }
  return median(samples);
}

/**
 * ns for all K basis functions at one direction: `count` directions, one core call each on
 * buffers allocated once, so the figure is the kernel's and not the copying's.
 */
function shEvalNs(core: HedgehogCore, degree: number, count: number, definition: boolean): number {
  const wasm = core.wasm;
  const dirs = core.samples(count);
  const dirPtr = wasm._malloc(dirs.length * 8);
  const outPtr = wasm._malloc(core.shCount(degree) * 8);
  try {
    wasm.HEAPF64.set(dirs, dirPtr >> 3);
    const evaluate = definition ? wasm._hh_sh_eval_definition : wasm._hh_sh_eval;
    const ms = time(
      () => {
        for (let i = 0; i < count; i++) evaluate.call(wasm, degree, dirPtr + 24 * i, 1, outPtr);
      },
      20,
      3,
    );
    return (ms * 1e6) / count;
  } finally {
    wasm._free(dirPtr);
    wasm._free(outPtr);
  }
}

/**
 * The leaf with every term beyond OmniAD (targets.md simulate_full_ms): added mass and
 * rotational lift estimated from its mesh, a wind of (1, 0, 0.3) m/s with gusts (seed 5,
 * σ = [0.6, 0.2] m/s, band [0.1, 3] Hz, as vectors/full_model_fall.json), dropped from 30 m
 * so that its 10 s fall does not land.
 */
export async function fullModelLeaf(core: HedgehogCore, leaf: Design): Promise<Design> {
  const mesh = await bodyMesh(core, publicAssets, leaf);
  if (!mesh) throw new Error('bench: the leaf preset has no mesh');
  const design = structuredClone(leaf);
  const added = core.addedMass(mesh, 'thin', design.air.density);
  design.body.addedMass = { translational: added.translational, rotational: added.rotational };
  design.air.rotationalLift = core.rotationalLift(mesh);
  design.air.wind = [1, 0, 0.3];
  design.air.gust = { seed: 5, intensity: [0.6, 0.2], band: [0.1, 3] };
  design.initial.position = [0, 30, 0];
  design.sim.duration = 10;
  return design;
}

/**
 * The full-model leaf with the loads of rotation of a finite body an import gets
 * (docs/physics.md): c_R with its finite-span and thickness factors at its aerodynamic
 * centre, and the 16 surface panels of the rotation coupling.
 */
export async function finiteBodyLeaf(core: HedgehogCore, full: Design): Promise<Design> {
  const mesh = await bodyMesh(core, publicAssets, full);
  if (!mesh) throw new Error('bench: the leaf preset has no mesh');
  const design = structuredClone(full);
  const { lift, arm } = core.bodyRotationalLift(mesh, 'thin');
  design.air.rotationalLift = lift;
  design.air.rotationalLiftArm = arm;
  design.air.surface = { panels: core.surfacePanels(mesh, 'thin'), oneSided: 0 };
  return design;
}

export async function benchFigures(core: HedgehogCore): Promise<Record<string, unknown>> {
  const leaf = await buildPreset(core, publicAssets, 'leaf');
  const fields = designFields(core, leaf);
  const fitter = core.fitter(leaf.samples, leaf.degree, 1);
  // One edit of 40 arrows: the 40 samples nearest the wind of a straight fall.
  const indices = Array.from({ length: 40 }, (_, i) => 100 + i);
  const request: EditRequest = {
    op: 'scale',
    params: [1.5],
    indices,
    weights: indices.map((_, i) => 1 - i / 80),
    coefficients: fields.force.coefficients,
    arrows: fields.force.arrows,
  };
  const fitMs = time(() => fitter.edit(request), 200, 20);
  // The paper's form as the paper uses it: (Y^T Y + λI) factored and solved for every edit;
  // and the same dense form with its factor kept between edits.
  const fitDirectMs = time(
    () => {
      fitter.dropDenseFactor();
      fitter.editDense(request);
    },
    20,
    1,
  );
  const fitDirectCachedMs = time(() => fitter.editDense(request), 20, 2);

  const shNs = shEvalNs(core, leaf.degree, 1000, false);
  const shNaiveNs = shEvalNs(core, leaf.degree, 50, true);

  const vertices = await contactVertices(core, publicAssets, leaf);
  // Every run on fields never simulated before, as after an edit (the fast path's table of
  // directions starts empty); then the same fields again (an ensemble or a replay).
  let run = 0;
  const freshLeaf = () => {
    const design = structuredClone(leaf);
    design.force.coefficients[0][0] += 1e-12 * ++run;
    return design;
  };
  const simulateMs = timeEach(freshLeaf, (d) =>
    simulateRaw(core, d, { contactVertices: vertices }),
  );
  const simulateWarmMs = time(() => simulateRaw(core, leaf, { contactVertices: vertices }), 20, 2);
  const simulateExactMs = time(
    () => simulateRaw(core, leaf, { contactVertices: vertices, exact: true }),
    20,
    1,
  );
  const full = await fullModelLeaf(core, leaf);
  let fullRun = 0;
  const freshFull = () => {
    const design = structuredClone(full);
    design.force.coefficients[0][0] += 1e-12 * ++fullRun;
    return design;
  };
  const fullEnd = simulateRaw(core, full, { contactVertices: vertices }).end;
  if (fullEnd !== 'duration') throw new Error(`bench: the full-model leaf ended "${fullEnd}"`);
  const simulateFullMs = timeEach(freshFull, (d) =>
    simulateRaw(core, d, { contactVertices: vertices }),
  );
  const simulateFullExactMs = time(
    () => simulateRaw(core, full, { contactVertices: vertices, exact: true }),
    20,
    1,
  );
  const finite = await finiteBodyLeaf(core, full);
  let finiteRun = 0;
  const simulateFiniteMs = timeEach(
    () => {
      const design = structuredClone(finite);
      design.force.coefficients[0][0] += 1e-12 * ++finiteRun;
      return design;
    },
    (d) => simulateRaw(core, d, { contactVertices: vertices }),
  );
  // `hedgehog ensemble leaf.json` with its defaults: 32 starts tilted by up to 10°.
  const ensembleMs = timeEach(freshLeaf, (design) =>
    runEnsemble(core, design, {
      count: 32,
      seed: 1,
      spread: { tilt: 10, spin: 0, throw: 0 },
      simulate: { contactVertices: vertices },
    }),
  );

  // The editor's Variations view (web/explore/ensemble-worlds.ts, one FallRunner): 32 worlds
  // of new fields with the view's default spreads (tilt 15°, spin 1 rad/s, throw 0.3 m/s).
  const ensembleEditorMs = timeEach(freshLeaf, (design) =>
    ensembleWorlds(
      core,
      { design, contactVertices: vertices ?? null },
      { count: 32, seed: 1, spread: { tilt: 15, spin: 1, throw: 0.3, gusts: true } },
    ),
  );

  // The two side by side on the same fresh fields and the same spreads, interleaved so that a
  // busy machine slows both alike: the worlds cost no more than runEnsemble's falls.
  const pair = { mine: [] as number[], cli: [] as number[] };
  const spread = { tilt: 15, spin: 1, throw: 0.3 };
  for (let k = 0; k < 22; k++) {
    const design = freshLeaf();
    let start = performance.now();
    ensembleWorlds(
      core,
      { design, contactVertices: vertices ?? null },
      { count: 32, seed: 1, spread: { ...spread, gusts: true } },
    );
    if (k >= 2) pair.mine.push(performance.now() - start);
    start = performance.now();
    runEnsemble(core, design, {
      count: 32,
      seed: 1,
      spread,
      simulate: { contactVertices: vertices },
    });
    if (k >= 2) pair.cli.push(performance.now() - start);
  }

  const sceneFigures = await sceneBenchFigures(core);
  const steerFigures = await steerBenchFigures(core, publicAssets);

  const wasmPath = join(packageRoot(), 'build', 'wasm', 'hedgehog-core.wasm');
  const wasm = readFileSync(wasmPath);
  let flags: string;
  try {
    flags = readFileSync(join(packageRoot(), 'build', 'wasm', 'build-flags.txt'), 'utf8').trim();
  } catch {
    flags = 'unknown';
  }
  return {
    fit_ms: round(fitMs),
    fit_direct_ms: round(fitDirectMs),
    fit_direct_cached_ms: round(fitDirectCachedMs),
    sh_eval_ns: round(shNs),
    sh_eval_naive_ns: round(shNaiveNs),
    simulate_ms: round(simulateMs),
    simulate_warm_ms: round(simulateWarmMs),
    simulate_exact_ms: round(simulateExactMs),
    simulate_full_ms: round(simulateFullMs),
    simulate_full_exact_ms: round(simulateFullExactMs),
    simulate_finite_body_ms: round(simulateFiniteMs),
    ensemble_ms: round(ensembleMs),
    ensemble_baseline_ms: round(32 * simulateMs),
    ensemble_editor_ms: round(ensembleEditorMs),
    ensemble_editor_ratio: round(median(pair.mine) / median(pair.cli)),
    ...linkBenchFigures(leaf),
    ...meshBenchFigures(core),
    ...sceneFigures,
    ...steerFigures,
    wasm_kb_gz: round(gzipSync(wasm, { level: 9 }).length / 1024),
    runs: 'medians of >= 20 runs after warm-up, in one Node process',
    machine: { cores: cpus().length, cpu: cpus()[0]?.model ?? 'unknown', node: process.version },
    build_flags: flags,
  };
}

export async function benchCommand(core: HedgehogCore, argv: string[]): Promise<void> {
  const args = parseArgs(argv, [], ['--json']);
  const figures = await benchFigures(core);
  if (args.options.has('--json')) {
    writeOutput(undefined, JSON.stringify(figures, null, 2) + '\n');
    return;
  }
  const lines = Object.entries(figures).map(
    ([k, v]) => `${k.padEnd(22)} ${typeof v === 'object' ? JSON.stringify(v) : v}`,
  );
  writeOutput(undefined, lines.join('\n') + '\n');
}

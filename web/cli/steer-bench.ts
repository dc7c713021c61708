// The steering figures of `hedgehog bench` (issue 10): land_ms, one landing 0.3 m off the
// leaf's own landing (20 headings, the median), and follow_ms, a 2 s leaf path made from an
// edited leaf (20% less force near its wind direction, thrown at 0.3 m/s) followed from the
// leaf (5 runs, the median: each is a few thousand milliseconds).
import type { HedgehogCore } from '../core/core.js';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';
import type { Design } from '../design/types.js';
import { contactVertices } from '../engine/body-mesh.js';
import type { AssetSource } from '../engine/preset-library.js';
import { buildPreset } from '../engine/preset-library.js';
import { appendEntries, paramsEntryFor } from '../steer/append.js';
import { FallRunner, groundHit } from '../engine/fall-runner.js';
import { regionAround } from '../steer/field-regions.js';
import { followPath } from '../steer/follow.js';
import { solveLanding } from '../steer/land.js';
import type { TargetPath } from '../steer/path-csv.js';

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  const mid = s.length >> 1;
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

/** The first `seconds` of a design's fall as a target path. */
function pathOf(runner: FallRunner, design: Design, seconds: number): TargetPath {
  const fall = runner.run(design.initial, { duration: seconds });
  const rows = fall.frameCount;
  const t = new Float64Array(rows);
  const position = new Float64Array(3 * rows);
  for (let i = 0; i < rows; i++) {
    const o = i * FRAME_STRIDE;
    t[i] = fall.frames[o + FRAME_OFFSETS.t];
    const p = o + FRAME_OFFSETS.position;
    position.set(fall.frames.subarray(p, p + 3), 3 * i);
  }
  return { t, position, orientation: null, rows };
}

export async function steerBenchFigures(core: HedgehogCore, assets: AssetSource) {
  const leaf = await buildPreset(core, assets, 'leaf');
  const vertices = await contactVertices(core, assets, leaf);
  const own = groundHit(new FallRunner(core, leaf, vertices).run(leaf.initial));
  if (!own) throw new Error('steer bench: the leaf does not land');

  const landMs: number[] = [];
  const landEvaluations: number[] = [];
  let landMissed = 0;
  for (let k = 0; k < 20; k++) {
    const heading = (2 * Math.PI * k) / 20;
    const target = { x: own.x + 0.3 * Math.sin(heading), z: own.z + 0.3 * Math.cos(heading) };
    const start = performance.now();
    const result = solveLanding(core, leaf, target, { contactVertices: vertices });
    landMs.push(performance.now() - start);
    landEvaluations.push(result.evaluations);
    if (!result.reached) landMissed += 1;
  }

  const brush = regionAround(core.samples(leaf.samples), [0, 1, 0], 0.6);
  const edited = appendEntries(
    core,
    leaf,
    [{ field: 'force', op: 'scale', indices: brush.indices, weights: brush.weights, factor: 0.8 }],
    paramsEntryFor(leaf, { 'initial.velocity': [0.3, 0, -0.1] }),
  );
  const path = pathOf(new FallRunner(core, edited, vertices), edited, 2);
  const followMs: number[] = [];
  let followRms = { before: 0, after: 0, evaluations: 0 };
  for (let k = 0; k < 5; k++) {
    const start = performance.now();
    const result = followPath(core, leaf, path, { contactVertices: vertices });
    followMs.push(performance.now() - start);
    followRms = {
      before: result.rmsBefore,
      after: result.rmsAfter,
      evaluations: result.evaluations,
    };
  }
  const round = (x: number) => Number(x.toPrecision(4));
  return {
    land_ms: round(median(landMs)),
    land_max_ms: round(Math.max(...landMs)),
    land_evaluations: median(landEvaluations),
    land_missed: landMissed,
    follow_ms: round(median(followMs)),
    follow_rms_m: { before: round(followRms.before), after: round(followRms.after) },
    follow_evaluations: followRms.evaluations,
  };
}

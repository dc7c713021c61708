// The steering solvers as the editor will call them: progress after every fall, cancellation
// between falls (SolveCancelled, the design untouched), and the land solver's answer when the
// design already lands there (no entry) or a quantity is free but changes nothing.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Design } from '../../web/design/types.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { publicAssets } from '../../web/cli/io.js';
import { SolveCancelled } from '../../web/steer/budget.js';
import type { Progress } from '../../web/steer/budget.js';
import { followPath } from '../../web/steer/follow.js';
import { solveLanding } from '../../web/steer/land.js';
import { FallRunner, groundHit } from '../../web/engine/fall-runner.js';
import { parseTargetPath } from '../../web/steer/path-csv.js';

let core: HedgehogCore;
let leaf: Design;
let vertices: Float64Array | undefined;
beforeAll(async () => {
  core = await loadCore();
  leaf = await buildPreset(core, publicAssets, 'leaf');
  vertices = await contactVertices(core, publicAssets, leaf);
});

describe('land solver', () => {
  it('reports progress after every fall and stops when cancelled, the design untouched', () => {
    const before = structuredClone(leaf);
    const controller = new AbortController();
    const seen: Progress[] = [];
    const solve = () =>
      solveLanding(
        core,
        leaf,
        { x: 0.3, z: 0 },
        {
          contactVertices: vertices,
          signal: controller.signal,
          onProgress: (p) => {
            seen.push(p);
            if (p.evaluations === 5) controller.abort();
          },
        },
      );
    expect(solve).toThrow(SolveCancelled);
    expect(seen.map((p) => p.evaluations)).toEqual([1, 2, 3, 4, 5]);
    expect(seen.every((p, i) => i === 0 || p.best <= seen[i - 1].best)).toBe(true);
    expect(leaf).toEqual(before);
  });

  it('a target where the design already lands needs no entry', () => {
    const hit = groundHit(new FallRunner(core, leaf, vertices).run(leaf.initial));
    expect(hit).not.toBeNull();
    const result = solveLanding(
      core,
      leaf,
      { x: hit!.x + 0.005, z: hit!.z },
      {
        contactVertices: vertices,
      },
    );
    expect(result.reached).toBe(true);
    expect(result.evaluations).toBe(1);
    expect(result.entry).toBeNull();
  });

  it('says that the gust seed changes nothing without gusts, and nothing free is unreachable', () => {
    const result = solveLanding(
      core,
      leaf,
      { x: 0.3, z: 0 },
      {
        contactVertices: vertices,
        free: ['wind-seed'],
      },
    );
    expect(result.reached).toBe(false);
    expect(result.evaluations).toBe(1);
    expect(result.notes.join(' ')).toMatch(/no gusts/);
  });

  it('with gusts, the seed alone moves the landing (sampled seeds)', () => {
    const gusty = structuredClone(leaf);
    gusty.air.gust.intensity = [0.3, 0.1];
    const runner = new FallRunner(core, gusty, vertices);
    const a = groundHit(runner.run(gusty.initial, { seed: 1 }))!;
    const b = groundHit(runner.run(gusty.initial, { seed: 2 }))!;
    const target = { x: b.x, z: b.z };
    expect(Math.hypot(a.x - b.x, a.z - b.z)).toBeGreaterThan(0.02);
    const result = solveLanding(core, gusty, target, {
      contactVertices: vertices,
      free: ['wind-seed', 'throw'],
    });
    expect(result.reached).toBe(true);
    expect(result.miss).toBeLessThanOrEqual(0.02);
  });
});

describe('follow solver', () => {
  it('stops when cancelled, the design untouched', () => {
    const before = structuredClone(leaf);
    const rows = ['t,px,py,pz'];
    for (let i = 0; i <= 60; i++) rows.push(`${i / 60},0,${3 - 1.2 * (i / 60)},0`);
    const path = parseTargetPath(rows.join('\n'));
    const controller = new AbortController();
    let calls = 0;
    expect(() =>
      followPath(core, leaf, path, {
        contactVertices: vertices,
        signal: controller.signal,
        onProgress: () => {
          calls += 1;
          if (calls === 3) controller.abort();
        },
      }),
    ).toThrow(SolveCancelled);
    expect(calls).toBe(3);
    expect(leaf).toEqual(before);
  });
});

describe('target path CSV', () => {
  it('reads columns by name in any order, ignores others, normalises quaternions', () => {
    const path = parseTargetPath(
      'extra,pz,t,qw,py,qx,qy,qz,px\r\n9,0.5,0,2,3,0,0,0,1\r\n9,0.6,0.5,1,2.5,0,0,0,1.1\r\n\r\n',
    );
    expect(path.rows).toBe(2);
    expect(Array.from(path.t)).toEqual([0, 0.5]);
    expect(Array.from(path.position)).toEqual([1, 3, 0.5, 1.1, 2.5, 0.6]);
    expect(Array.from(path.orientation!)).toEqual([0, 0, 0, 1, 0, 0, 0, 1]);
  });
});

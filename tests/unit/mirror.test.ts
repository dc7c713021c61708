// The mirror option's geometry: the symmetry plane found in each preset's mesh, the mirror
// image of each sample, and mirrored edits with the right sign for polar and axial fields;
// and the undo steps that make a mirrored stroke's two entries one step.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  freshGroup,
  stepAfter,
  stepBefore,
  stepBoundaries,
} from '../../web/design/history-steps.js';
import type { HistoryEntry, Vec3 } from '../../web/design/types.js';
import {
  findSymmetryPlane,
  mirrorEntry,
  mirrorMap,
  reflect,
  reflectValue,
} from '../../web/editor/mirror.js';
import { parseObj } from '../../web/engine/obj-mesh.js';

/** A preset's mesh, centred on its vertices' bounding box (a stand-in for the centre of mass). */
function mesh(name: string): Float64Array {
  const { vertices } = parseObj(
    readFileSync(new URL(`../../public/meshes/${name}.obj`, import.meta.url), 'utf8'),
  );
  const v = Float64Array.from(vertices);
  for (let k = 0; k < 3; k++) {
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = k; i < v.length; i += 3) [lo, hi] = [Math.min(lo, v[i]), Math.max(hi, v[i])];
    for (let i = k; i < v.length; i += 3) v[i] -= (lo + hi) / 2;
  }
  return v;
}

/** Well-spread unit directions (a Fibonacci sphere, as the core's samples). */
function fibonacci(count: number): Float64Array {
  const out = new Float64Array(3 * count);
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let i = 0; i < count; i++) {
    const y = 1 - (2 * i + 1) / count;
    const r = Math.sqrt(1 - y * y);
    out.set([r * Math.cos(golden * i), y, r * Math.sin(golden * i)], 3 * i);
  }
  return out;
}

const near = (a: number[], b: number[], tol = 1e-12) =>
  a.forEach((x, i) => expect(Math.abs(x - b[i])).toBeLessThan(tol));

describe('the symmetry plane of a mesh', () => {
  it("is the leaf's midrib plane (z = 0), exactly", () => {
    const plane = findSymmetryPlane(mesh('leaf'))!;
    expect(plane.normal).toEqual([0, 0, 1]);
    expect(plane.error).toBeLessThan(1e-9);
  });

  it('is a plane of exact symmetry for every shipped mesh but the twisted maple seed', () => {
    for (const name of ['paper', 'card', 'hat', 'sphere']) {
      expect(findSymmetryPlane(mesh(name))!.error, name).toBeLessThan(1e-6);
    }
    // The umbrella's J handle leaves only z = 0 (its bounding box centre is off the shaft).
    expect(findSymmetryPlane(mesh('umbrella'))!.normal).toEqual([0, 0, 1]);
    const seed = findSymmetryPlane(mesh('maple-seed'))!;
    expect(seed.error).toBeGreaterThan(0.01);
    expect(seed.error).toBeLessThan(0.2);
  });

  it('is found when the body is turned off the coordinate planes (principal axes)', () => {
    const v = mesh('leaf');
    const c = Math.cos(0.5);
    const s = Math.sin(0.5);
    for (let i = 0; i < v.length; i += 3) {
      const [x, z] = [v[i], v[i + 2]];
      [v[i], v[i + 2]] = [c * x - s * z, s * x + c * z];
    }
    const plane = findSymmetryPlane(v)!;
    expect(plane.error).toBeLessThan(1e-6);
    const turnedZ = [-s, 0, c];
    const turnedX = [c, 0, s];
    const along = (a: number[]) => Math.abs(a[0] * plane.normal[0] + a[2] * plane.normal[2]);
    expect(Math.max(along(turnedZ), along(turnedX))).toBeGreaterThan(1 - 1e-9);
  });
});

describe('the mirror image of each sample', () => {
  const dirs = fibonacci(500);
  const map = mirrorMap(dirs, [0, 0, 1]);

  it('is the sample nearest the reflected direction', () => {
    for (let i = 0; i < 500; i++) {
      const r = reflect(dirs.subarray(3 * i, 3 * i + 3), [0, 0, 1]);
      const j = map[i];
      const cos = r[0] * dirs[3 * j] + r[1] * dirs[3 * j + 1] + r[2] * dirs[3 * j + 2];
      // Within about one sample spacing (4π / 500 sr per sample: about 9°).
      expect(Math.acos(Math.min(1, cos))).toBeLessThan((9 * Math.PI) / 180);
    }
  });

  it('mirrors a mirrored edit back onto its own samples (mostly)', () => {
    let back = 0;
    for (let i = 0; i < 500; i++) if (map[map[i]] === i) back++;
    expect(back).toBeGreaterThan(400);
  });
});

describe('a mirrored edit', () => {
  const n: Vec3 = [0, 0, 1];
  const map = Int32Array.from({ length: 10 }, (_, i) => 9 - i); // 0↔9, 1↔8, …, 4↔5

  it('edits the mirror images with the same weights and factor', () => {
    const e: HistoryEntry = {
      field: 'force',
      op: 'scale',
      indices: [0, 1],
      weights: [1, 0.5],
      factor: 2,
    };
    expect(mirrorEntry(e, n, map)).toEqual({ ...e, indices: [9, 8], weights: [1, 0.5] });
  });

  it('leaves out samples the edit already has, and is null when none is left', () => {
    const e: HistoryEntry = { field: 'force', op: 'smooth', indices: [4, 5, 3], strength: 0.5 };
    expect(mirrorEntry(e, n, map)!.indices).toEqual([6]);
    expect(mirrorEntry({ ...e, indices: [4, 5] }, n, map)).toBeNull();
  });

  it('reflects a rotation axis as −S a, for both fields', () => {
    const axis: Vec3 = [0.6, 0, 0.8];
    for (const field of ['force', 'torque'] as const) {
      const e: HistoryEntry = { field, op: 'rotate', indices: [0], axis, angle: 0.3 };
      const m = mirrorEntry(e, n, map)!;
      near(m.axis!, [-0.6, 0, 0.8]);
      expect(m.angle).toBe(0.3);
    }
  });

  it('reflects a set vector as S v for the force (polar) and −S v for the torque (axial)', () => {
    const v: Vec3 = [1, 2, 3];
    expect(
      mirrorEntry({ field: 'force', op: 'set', indices: [0], vector: v }, n, map)!.vector,
    ).toEqual([1, 2, -3]);
    expect(
      mirrorEntry({ field: 'torque', op: 'set', indices: [0], vector: v }, n, map)!.vector,
    ).toEqual([-1, -2, 3]);
  });

  it('turns the arrows as the mirrored arrows would turn (rotation conjugated by S)', () => {
    const rot = (a: Vec3, t: number, v: Vec3): Vec3 => {
      const c = Math.cos(t);
      const s = Math.sin(t);
      const d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
      const x: Vec3 = [
        a[1] * v[2] - a[2] * v[1],
        a[2] * v[0] - a[0] * v[2],
        a[0] * v[1] - a[1] * v[0],
      ];
      return [0, 1, 2].map((k) => v[k] * c + x[k] * s + a[k] * d * (1 - c)) as Vec3;
    };
    const axis: Vec3 = [0.48, 0.6, 0.64];
    const m = mirrorEntry(
      { field: 'torque', op: 'rotate', indices: [0], axis, angle: 0.7 },
      n,
      map,
    )!;
    const tau: Vec3 = [0.3, -1.2, 0.5];
    // The mirror image of the turned torque equals the mirrored torque turned by the mirrored edit.
    near(
      reflectValue('torque', rot(axis, 0.7, tau), n),
      rot(m.axis!, m.angle!, reflectValue('torque', tau, n)),
    );
  });
});

describe('undo steps over a history with groups', () => {
  const e = (group?: number): HistoryEntry => ({
    field: 'force',
    op: 'reset',
    indices: [1],
    ...(group ? { group } : {}),
  });
  const entries = [e(), e(3), e(3), e(), e(4), e(4)];

  it('count a group of consecutive entries as one step', () => {
    expect(stepBoundaries(entries)).toEqual([0, 1, 3, 4, 6]);
    expect(stepBefore(entries, 6)).toBe(4);
    expect(stepBefore(entries, 3)).toBe(1);
    expect(stepBefore(entries, 0)).toBe(0);
    expect(stepAfter(entries, 1)).toBe(3);
    expect(stepAfter(entries, 6)).toBe(6);
    expect(freshGroup(entries)).toBe(5);
  });
});

describe('the plane search’s nearest-vertex matching', () => {
  it('gives the error of the brute-force O(V²) search, exactly', () => {
    let seed = 7;
    const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    const v = Float64Array.from({ length: 3 * 700 }, random);
    const plane = findSymmetryPlane(v);
    expect(plane).not.toBeNull();
    const n = plane?.normal as Vec3;
    let radius = 0;
    let sum = 0;
    for (let i = 0; i < v.length; i += 3)
      radius = Math.max(radius, Math.hypot(v[i], v[i + 1], v[i + 2]));
    for (let i = 0; i < v.length; i += 3) {
      const r = reflect(v.subarray(i, i + 3), n);
      let best = Infinity;
      for (let j = 0; j < v.length; j += 3) {
        best = Math.min(best, (v[j] - r[0]) ** 2 + (v[j + 1] - r[1]) ** 2 + (v[j + 2] - r[2]) ** 2);
      }
      sum += Math.sqrt(best);
    }
    expect(plane?.error).toBe(sum / (v.length / 3) / radius);
  });
});

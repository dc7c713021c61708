// A coarser copy of a body's mesh for drawing many small bodies at once: vertex clustering
// (Rossignac & Borrel 1993) on a uniform grid of cubic cells, each cell's vertices merged into
// their mean, triangles that collapse dropped; the finest grid whose triangle count is within
// the budget. The scene view draws it where software rendering cannot afford the full mesh
// for every instance; exports always carry the full mesh.
import type { TriangleMesh } from '../core/core.js';

/** The mesh clustered on a grid of `cells` cells along its longest side. */
export function clustered(mesh: TriangleMesh, cells: number): TriangleMesh {
  const v = mesh.vertices;
  const n = v.length / 3;
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < 3; a++) {
      min[a] = Math.min(min[a], v[3 * i + a]);
      max[a] = Math.max(max[a], v[3 * i + a]);
    }
  }
  const size = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / cells || 1;
  const cellOf = new Map<string, number>();
  const sums: number[] = [];
  const counts: number[] = [];
  const remap = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    const key = [0, 1, 2]
      .map((a) => Math.min(cells, Math.floor((v[3 * i + a] - min[a]) / size)))
      .join(',');
    let c = cellOf.get(key);
    if (c === undefined) {
      c = counts.length;
      cellOf.set(key, c);
      counts.push(0);
      sums.push(0, 0, 0);
    }
    counts[c] += 1;
    for (let a = 0; a < 3; a++) sums[3 * c + a] += v[3 * i + a];
    remap[i] = c;
  }
  const vertices = new Float64Array(sums.length);
  for (let c = 0; c < counts.length; c++) {
    for (let a = 0; a < 3; a++) vertices[3 * c + a] = sums[3 * c + a] / counts[c];
  }
  const t = mesh.triangles;
  const kept: number[] = [];
  const seen = new Set<string>();
  for (let k = 0; k < t.length; k += 3) {
    const a = remap[t[k]];
    const b = remap[t[k + 1]];
    const c = remap[t[k + 2]];
    if (a === b || b === c || a === c) continue;
    const key = [a, b, c].sort((x, y) => x - y).join(',');
    if (seen.has(key)) continue;
    seen.add(key);
    kept.push(a, b, c);
  }
  return { vertices, triangles: Int32Array.from(kept) };
}

/** The mesh itself where it has at most `budget` triangles, else its finest clustering within. */
export function withinTriangles(mesh: TriangleMesh, budget: number): TriangleMesh {
  if (mesh.triangles.length / 3 <= budget) return mesh;
  let best: TriangleMesh | null = null;
  for (let cells = 2; cells <= 64; cells++) {
    const coarse = clustered(mesh, cells);
    if (coarse.triangles.length / 3 > budget) break;
    if (coarse.triangles.length > 0) best = coarse;
  }
  return best ?? clustered(mesh, 2);
}

// Mesh-refusal figures of `hedgehog bench` (targets.md, Reliability: a bad mesh gets a
// message; docs/benchmarks.md): how long the import takes to refuse garbage, an empty file, a
// non-manifold solid and a 1 M-triangle binary STL (from its header), beside one pass over
// that STL's 50 MB (the least any reading of it costs). tests/wasm/mesh-import.test.ts checks
// the messages and that nothing changes; the times are here.
import type { HedgehogCore } from '../core/core.js';
import { importMeshFile, MeshError } from '../engine/mesh-import.js';
import type { ImportOptions } from '../engine/mesh-import.js';
import { round, time } from './bench-timing.js';

const text = (s: string) => new TextEncoder().encode(s);

export function meshBenchFigures(core: HedgehogCore): Record<string, unknown> {
  const garbage = new Uint8Array(20_000).map((_, i) => (i * 7919 + 13) % 256);
  const fin = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n';
  const huge = new Uint8Array(84 + 50 * 1_000_000);
  new DataView(huge.buffer).setUint32(80, 1_000_000, true);
  const refuse =
    (name: string, bytes: Uint8Array, options: ImportOptions = {}) =>
    () => {
      try {
        importMeshFile(core, name, bytes, options);
      } catch (error) {
        if (error instanceof MeshError) return;
        throw error;
      }
      throw new Error(`bench: ${name} was not refused`);
    };
  const cases: Record<string, () => void> = {
    'garbage.stl': refuse('garbage.stl', garbage),
    'garbage.obj': refuse('garbage.obj', garbage),
    'empty.obj': refuse('empty.obj', new Uint8Array(0)),
    'fin.obj (non-manifold, as a solid)': refuse('fin.obj', text(fin), { material: 'solid' }),
  };
  const each = Object.fromEntries(Object.entries(cases).map(([k, work]) => [k, time(work)]));
  let sum = 0;
  const scan = () => {
    for (let i = 0; i < huge.length; i++) sum += huge[i];
  };
  const figures = {
    mesh_refused_ms: round(Math.max(...Object.values(each))),
    mesh_huge_refused_ms: round(time(refuse('huge.stl', huge))),
    mesh_huge_scan_ms: round(time(scan)),
    mesh_refused_each_ms: Object.fromEntries(Object.entries(each).map(([k, v]) => [k, round(v)])),
  };
  if (!(sum > 0)) throw new Error('bench: the scan of the huge STL read nothing');
  return figures;
}

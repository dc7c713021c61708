// Falls of shapes no preset tuned, for the published laws (tests/wasm/falls-any-shape.test.ts
// and the plots of docs/validation.md, scripts/validation.ts): the meshes (OBJ text), one
// drop through the CLI as a user runs it (import with its defaults, simulate, stats), and
// the broadside speed and power-law fit the laws are stated with.
import { readFileSync, writeFileSync } from 'node:fs';

import type { MotionStats } from '../../web/design/stats.js';

export const G = 9.81;
export const RHO_AIR = 1.225;
export const RHO_WATER = 1000;

/** An OBJ of a flat disk (y = 0) of diameter d, as a fan of `n` triangles. */
export function diskObj(d: number, n = 48): string {
  const lines = ['v 0 0 0'];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    lines.push(`v ${(d / 2) * Math.cos(a)} 0 ${(d / 2) * Math.sin(a)}`);
  }
  for (let i = 0; i < n; i++) lines.push(`f 1 ${2 + i} ${2 + ((i + 1) % n)}`);
  return lines.join('\n') + '\n';
}

/** An OBJ of a flat w × l rectangle (x across, z along), as a grid of nx × nz cells. */
export function rectangleObj(w: number, l: number, nx = 6, nz = 24): string {
  const lines: string[] = [];
  for (let i = 0; i <= nx; i++)
    for (let j = 0; j <= nz; j++)
      lines.push(`v ${-w / 2 + (w * i) / nx} 0 ${-l / 2 + (l * j) / nz}`);
  for (let i = 0; i < nx; i++)
    for (let j = 0; j < nz; j++) {
      const a = 1 + i * (nz + 1) + j;
      lines.push(`f ${a} ${a + nz + 1} ${a + 1}`, `f ${a + 1} ${a + nz + 1} ${a + nz + 2}`);
    }
  return lines.join('\n') + '\n';
}

/** An OBJ of a closed box lx × ly × lz, outward wound. */
export function boxObj(lx: number, ly: number, lz: number): string {
  const lines: string[] = [];
  for (const sx of [-1, 1])
    for (const sy of [-1, 1])
      for (const sz of [-1, 1]) lines.push(`v ${(sx * lx) / 2} ${(sy * ly) / 2} ${(sz * lz) / 2}`);
  const at = (sx: number, sy: number, sz: number) =>
    1 + (sx > 0 ? 4 : 0) + (sy > 0 ? 2 : 0) + (sz > 0 ? 1 : 0);
  const quads = [
    [at(-1, -1, -1), at(-1, -1, 1), at(-1, 1, 1), at(-1, 1, -1)],
    [at(1, -1, -1), at(1, 1, -1), at(1, 1, 1), at(1, -1, 1)],
    [at(-1, -1, -1), at(1, -1, -1), at(1, -1, 1), at(-1, -1, 1)],
    [at(-1, 1, -1), at(-1, 1, 1), at(1, 1, 1), at(1, 1, -1)],
    [at(-1, -1, -1), at(-1, 1, -1), at(1, 1, -1), at(1, -1, -1)],
    [at(-1, -1, 1), at(1, -1, 1), at(1, 1, 1), at(-1, 1, 1)],
  ];
  for (const [a, b, c, d] of quads) lines.push(`f ${a} ${b} ${c}`, `f ${a} ${c} ${d}`);
  return lines.join('\n') + '\n';
}

interface FrameMotion {
  t: number;
  position: number[];
  angularVelocity: number[];
}

export interface Fall {
  /** Mean speed along the path over the fall, m/s. */
  pathSpeed: number;
  descent: number;
  regime: string;
  turns: number;
  /** Mean |ω| about each body axis over the second half, rad/s. */
  rate: number[];
  mass: number;
  stats: MotionStats;
}

export interface Water {
  /** The body's density over water's. */
  ratio: number;
}

/**
 * Imports the mesh with the CLI's defaults, drops it from `height` tilted 5°, simulates. In
 * water (APW's tank): the air's density set to water's, the added mass (linear in the fluid's
 * density) scaled to it, gravity reduced by the buoyancy, g (1 − ρ_f / ρ_s).
 */
export interface CliRunner {
  /** A path in the runner's scratch folder. */
  file(name: string): string;
  /** The hedgehog command: status, stdout, stderr. */
  hedgehog(...args: string[]): { status: number | null; stdout: string; stderr: string };
}

function check(run: { status: number | null; stderr: string }, what: string): void {
  if (run.status !== 0) throw new Error(`hedgehog ${what}: exit ${run.status}: ${run.stderr}`);
}

export function drop(
  box: CliRunner,
  name: string,
  obj: string,
  density: number,
  height: number,
  water?: Water,
): Fall {
  const mesh = box.file(`${name}.obj`);
  writeFileSync(mesh, obj);
  const design = box.file(`${name}.json`);
  const material = water ? ['--material', 'solid'] : [];
  const imported = box.hedgehog(
    'import',
    mesh,
    '--density',
    String(density),
    ...material,
    '-o',
    design,
  );
  check(imported, 'import');
  const d = JSON.parse(readFileSync(design, 'utf8'));
  if (water) {
    const k = RHO_WATER / d.air.density;
    d.air.density = RHO_WATER;
    for (const key of ['translational', 'rotational']) {
      d.body.addedMass[key] = d.body.addedMass[key].map((row: number[]) => row.map((x) => x * k));
    }
    d.gravity = [0, -G * (1 - 1 / water.ratio), 0];
  }
  const tilt = (5 * Math.PI) / 180;
  d.initial.position = [0, height, 0];
  d.initial.orientation = [
    Math.sin(tilt / 2) * 0.8944,
    0,
    Math.sin(tilt / 2) * 0.4472,
    Math.cos(tilt / 2),
  ];
  d.sim.duration = 60;
  writeFileSync(design, JSON.stringify(d));
  const stats = box.hedgehog('stats', design);
  check(stats, 'stats');
  const st = JSON.parse(stats.stdout);
  const out = box.file(`${name}.fall.json`);
  const sim = box.hedgehog('simulate', design, '-o', out);
  check(sim, 'simulate');
  const frames: FrameMotion[] = JSON.parse(readFileSync(out, 'utf8')).frames;
  let path = 0;
  for (let i = 1; i < frames.length; i++) {
    path += Math.hypot(...frames[i].position.map((x, k) => x - frames[i - 1].position[k]));
  }
  const half = frames.slice(Math.floor(frames.length / 2));
  const rate = [0, 1, 2].map(
    (k) => half.reduce((s, f) => s + Math.abs(f.angularVelocity[k]), 0) / half.length,
  );
  return {
    pathSpeed: path / frames[frames.length - 1].t,
    descent: st.descent_speed,
    regime: st.regime,
    turns: st.turns,
    rate,
    mass: d.body.mass,
    stats: st,
  };
}

/** √(2mg / (ρ·1.17·A)): the broadside terminal speed of a flat plate (C_D ≈ 1.17). */
export function broadsideSpeed(mass: number, area: number): number {
  return Math.sqrt((2 * mass * G) / (RHO_AIR * 1.17 * area));
}

/** Least squares of log y on [1, log a, log b]: the exponents of y ∝ a^p b^q. */
export function powerLaw(rows: { a: number; b: number; y: number }[]): { p: number; q: number } {
  const x = rows.map((r) => [1, Math.log(r.a), Math.log(r.b)]);
  const y = rows.map((r) => Math.log(r.y));
  const m = [0, 1, 2].map((i) => [
    ...[0, 1, 2].map((j) => x.reduce((s, xi) => s + xi[i] * xi[j], 0)),
    x.reduce((s, xi, k) => s + xi[i] * y[k], 0),
  ]);
  for (let i = 0; i < 3; i++)
    for (let k = i + 1; k < 3; k++) {
      const f = m[k][i] / m[i][i];
      for (let j = i; j < 4; j++) m[k][j] -= f * m[i][j];
    }
  const b = [0, 0, 0];
  for (let i = 2; i >= 0; i--) {
    let s = m[i][3];
    for (let j = i + 1; j < 3; j++) s -= m[i][j] * b[j];
    b[i] = s / m[i][i];
  }
  return { p: b[1], q: b[2] };
}

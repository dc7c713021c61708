// Falls of shapes no preset tuned, checked against published laws (targets.md, "Falls of any
// shape"): flat meshes the test makes (disks, cards), imported with the CLI's defaults, dropped
// from rest with a small tilt, judged from `hedgehog simulate` and `hedgehog stats` as a user
// would. docs/validation.md has the same sweeps with plots (scripts/validation.mjs).
import { readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { cliSandbox } from './cli-runner.js';

const G = 9.81;
const RHO_AIR = 1.225;
const RHO_WATER = 1000;

/** An OBJ of a flat disk (y = 0) of diameter d, as a fan of `n` triangles. */
function diskObj(d: number, n = 48): string {
  const lines = ['v 0 0 0'];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    lines.push(`v ${(d / 2) * Math.cos(a)} 0 ${(d / 2) * Math.sin(a)}`);
  }
  for (let i = 0; i < n; i++) lines.push(`f 1 ${2 + i} ${2 + ((i + 1) % n)}`);
  return lines.join('\n') + '\n';
}

/** An OBJ of a flat w × l rectangle (x across, z along), as a grid of nx × nz cells. */
function rectangleObj(w: number, l: number, nx = 6, nz = 24): string {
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
function boxObj(lx: number, ly: number, lz: number): string {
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

interface Frame {
  t: number;
  position: number[];
  angularVelocity: number[];
}

interface Fall {
  /** Mean speed along the path over the fall, m/s. */
  pathSpeed: number;
  descent: number;
  regime: string;
  turns: number;
  /** Mean |ω| about each body axis over the second half, rad/s. */
  rate: number[];
  mass: number;
}

const box = cliSandbox('hh-laws-');

interface Water {
  /** The body's density over water's. */
  ratio: number;
}

/**
 * Imports the mesh with the CLI's defaults, drops it from `height` tilted 5°, simulates. In
 * water (APW's tank): the air's density set to water's, the added mass (linear in the fluid's
 * density) scaled to it, gravity reduced by the buoyancy, g (1 − ρ_f / ρ_s).
 */
function drop(name: string, obj: string, density: number, height: number, water?: Water): Fall {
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
  expect(imported.status, imported.stderr).toBe(0);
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
  expect(stats.status, stats.stderr).toBe(0);
  const st = JSON.parse(stats.stdout);
  const out = box.file(`${name}.fall.json`);
  const sim = box.hedgehog('simulate', design, '-o', out);
  expect(sim.status, sim.stderr).toBe(0);
  const frames: Frame[] = JSON.parse(readFileSync(out, 'utf8')).frames;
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
  };
}

/** √(2mg / (ρ·1.17·A)): the broadside terminal speed of a flat plate (C_D ≈ 1.17). */
function broadsideSpeed(mass: number, area: number): number {
  return Math.sqrt((2 * mass * G) / (RHO_AIR * 1.17 * area));
}

/** Least squares of log y on [1, log a, log b]: the exponents of y ∝ a^p b^q. */
function powerLaw(rows: { a: number; b: number; y: number }[]): { p: number; q: number } {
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

const DENSITIES = [0.005, 0.02, 0.05, 0.1, 0.3]; // kg/m²: tissue to card stock

describe('falls of any shape: published laws, import defaults', () => {
  const diskFalls = new Map<number, Fall[]>();
  for (const d of [0.02, 0.05]) {
    it(`${d * 100} cm disks: no hover, a heavier disk falls faster`, () => {
      const falls = DENSITIES.map((s) => drop(`disk${d}_${s}`, diskObj(d), s, 10));
      const area = Math.PI * (d / 2) ** 2;
      for (const [i, f] of falls.entries()) {
        const vt = broadsideSpeed(f.mass, area);
        expect(
          f.pathSpeed / vt,
          `σ ${DENSITIES[i]}: path speed over broadside speed`,
        ).toBeGreaterThanOrEqual(0.7);
        if (i > 0)
          expect(f.descent, `σ ${DENSITIES[i]} against ${DENSITIES[i - 1]}`).toBeGreaterThan(
            falls[i - 1].descent,
          );
      }
      // The heaviest, paper-like disks tumble (Tinklenberg et al. 2023: tumble or fall flat).
      expect(falls[falls.length - 1].regime).toBe('tumble');
      diskFalls.set(d, falls);
    }, 120_000);
  }

  // Open (docs/validation.md): Field et al. (1997) have flutter at small I* = πσ/(64 ρ d); the
  // lightest disks (I* 0.004–0.01) tumble in the model. `fails` keeps the gap measured: this
  // passes while the law is missed, and must become `it` once it holds.
  it.fails('disks: flutter at the smallest I* (Field et al. 1997): not met yet', () => {
    for (const falls of diskFalls.values()) expect(falls[0].regime).toBe('flutter');
    expect(diskFalls.size).toBe(2);
  });

  describe('tumbling cards (length 6 × width)', () => {
    const cards: { w: number; s: number; fall: Fall }[] = [];
    const sweep = () => {
      if (cards.length) return cards;
      for (const w of [0.01, 0.02, 0.04])
        for (const s of [0.2, 0.4, 0.8])
          cards.push({ w, s, fall: drop(`card${w}_${s}`, rectangleObj(w, 6 * w), s, 20) });
      return cards;
    };

    it('tumble about the long axis', () => {
      for (const { w, s, fall } of sweep()) {
        expect(fall.regime, `w ${w} σ ${s}`).toBe('tumble');
        // The long axis is z: its rate dominates the others.
        expect(fall.rate[2], `w ${w} σ ${s}`).toBeGreaterThan(
          5 * Math.max(fall.rate[0], fall.rate[1]),
        );
      }
    }, 180_000);

    it('Ω ∝ w^(−1 ± 0.25) (Mahadevan, Ryu & Samuel 1999)', () => {
      const { q } = powerLaw(sweep().map(({ w, s, fall }) => ({ a: s, b: w, y: fall.rate[2] })));
      expect(q).toBeGreaterThanOrEqual(-1.25);
      expect(q).toBeLessThanOrEqual(-0.75);
    }, 180_000);

    it('Ω ∝ d^(0.5 ± 0.15) (Mahadevan, Ryu & Samuel 1999)', () => {
      const { p } = powerLaw(sweep().map(({ w, s, fall }) => ({ a: s, b: w, y: fall.rate[2] })));
      expect(p).toBeGreaterThanOrEqual(0.35);
      expect(p).toBeLessThanOrEqual(0.65);
    }, 180_000);

    // Open (docs/validation.md): a tumbling card's lift of rotation carries too much of its
    // weight (tip-speed ratio Ωw/2U ≈ 1, measured ≈ 0.4): its path speed is 0.36–0.57 of the
    // broadside speed. Passes while missed; must become `it` once it holds.
    it.fails(
      'tumbling cards: no hover (path speed ≥ 0.7 × broadside): not met yet',
      () => {
        for (const { w, fall } of sweep()) {
          expect(fall.pathSpeed / broadsideSpeed(fall.mass, 6 * w * w)).toBeGreaterThanOrEqual(0.7);
        }
      },
      180_000,
    );
  });

  describe('plates in water (Andersen, Pesavento & Wang 2005): h/l = 1/8, Re ≈ 10³', () => {
    // A 1 cm chord, 1.25 mm thick, six chords long closed box.
    const plate = boxObj(0.01, 0.00125, 0.06);
    it('tumbles at ρ_s/ρ_f = 2.7', () => {
      const fall = drop('apw27', plate, 2700, 2, { ratio: 2.7 });
      expect(fall.regime).toBe('tumble');
      expect(fall.turns).toBeGreaterThanOrEqual(2);
    }, 60_000);
    // Open (docs/validation.md): at 1.35 the plate turns over now and then (chaotic) where
    // APW's flutters. Passes while missed; must become `it` once it holds.
    it.fails(
      'flutters at ρ_s/ρ_f = 1.35: not met yet',
      () => {
        expect(drop('apw135', plate, 1350, 2, { ratio: 1.35 }).regime).toBe('flutter');
      },
      60_000,
    );
  });
});

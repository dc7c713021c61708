// Falls of shapes no preset tuned, checked against published laws (targets.md, "Falls of any
// shape"): flat meshes the test makes (disks, cards), imported with the CLI's defaults, dropped
// from rest with a small tilt, judged from `hedgehog simulate` and `hedgehog stats` as a user
// would. docs/validation.md has the same sweeps with plots (scripts/validation.mjs).
import { describe, expect, it } from 'vitest';

import type { Fall, Water } from '../support/law-falls.js';
import {
  boxObj,
  broadsideSpeed,
  diskObj,
  drop as dropWith,
  powerLaw,
  rectangleObj,
} from '../support/law-falls.js';
import { cliSandbox } from './cli-runner.js';

const box = cliSandbox('hh-laws-');
const drop = (name: string, obj: string, density: number, height: number, water?: Water) =>
  dropWith(box, name, obj, density, height, water);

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
    // weight (tip-speed ratio Ωw/2U ≈ 1.2–1.9, autorotating plates ≈ 0.3–0.5): its path
    // speed is 0.36–0.57 of the broadside speed. Passes while missed; must become `it` once
    // it holds.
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

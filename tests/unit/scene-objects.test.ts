// A scene's objects: the splitmix64 generator against its reference outputs, the size law's
// exact factors, the draws (deterministic for a seed, independent of the count, within the
// emitter, the release window and the variation) and the object's design.
import { describe, expect, it } from 'vitest';

import { defaultDesign } from '../../web/design/defaults.js';
import { emitterPoint } from '../../web/scene/emitter.js';
import { drawObjects, objectDesign } from '../../web/scene/objects.js';
import { sceneRandom, splitmix64 } from '../../web/scene/random.js';
import { scaledDesign, sizeFactors } from '../../web/scene/scaling.js';
import type { Scene } from '../../web/scene/scene.js';
import { parseScene } from '../../web/scene/validate.js';

import { exampleScene } from '../support/example-scene.js';

function leafLike() {
  const d = defaultDesign(4, 50);
  d.name = 'leaf';
  d.body.mass = 0.002;
  d.body.inertia = [
    [1e-6, 2e-8, 0],
    [2e-8, 2e-6, 0],
    [0, 0, 1e-6],
  ];
  d.body.addedMass.translational = [
    [1e-4, 0, 0],
    [0, 3e-3, 0],
    [0, 0, 1e-4],
  ];
  d.body.addedMass.rotational = [
    [2e-8, 0, 0],
    [0, 1e-9, 0],
    [0, 0, 3e-8],
  ];
  d.air.rotationalDrag = [1e-7, 2e-7, 1e-7];
  d.air.rotationalLift = [3e-4, 0, 2e-4];
  d.force.coefficients = d.force.coefficients.map((_, k) => [k * 1e-3, 0.01 - k * 1e-4, 2e-4]);
  d.torque.coefficients = d.torque.coefficients.map((_, k) => [1e-5, k * 1e-6, -3e-6]);
  return d;
}

/** The example scene of docs/scenes.md with two leaves, 300 objects released over [1, 6] s. */
function scene(overrides: Record<string, unknown> = {}): Scene {
  const designs = [{ design: leafLike(), weight: 3 }, { design: { ...leafLike(), name: 'other' } }];
  return parseScene(
    exampleScene(designs, {
      emitter: { shape: 'box', center: [0, 4, 0], size: [3, 0.5, 2] },
      count: 300,
      release: [1, 6],
      ...overrides,
    }),
  ).scene;
}

describe('splitmix64', () => {
  it('gives the reference outputs for seed 0', () => {
    // The first outputs of Vigna's splitmix64.c with x = 0.
    let state = 0n;
    const outputs: bigint[] = [];
    for (let i = 0; i < 3; i++) {
      const step = splitmix64(state);
      state = step.state;
      outputs.push(step.value);
    }
    expect(outputs).toEqual([0xe220a8397b1dcdafn, 0x6e789e6aa1b965f4n, 0x06c45d188009454fn]);
  });

  it('maps outputs to [0, 1) by their top 53 bits; another seed, other numbers', () => {
    const u = sceneRandom(0)();
    expect(u).toBe(Number(0xe220a8397b1dcdafn >> 11n) / 2 ** 53);
    const a = Array.from({ length: 5 }, sceneRandom(7));
    expect(Array.from({ length: 5 }, sceneRandom(7))).toEqual(a);
    expect(Array.from({ length: 5 }, sceneRandom(8))).not.toEqual(a);
    expect(a.every((x) => x >= 0 && x < 1)).toBe(true);
  });
});

describe('the size law', () => {
  it('has the factors of formats.md, thin and solid', () => {
    expect(sizeFactors(2, 'thin')).toEqual({
      mesh: 2,
      mass: 4,
      inertia: 16,
      addedMass: 8,
      addedInertia: 32,
      force: 4,
      torque: 8,
      rotationalLift: 8,
      rotationalDrag: 32,
    });
    expect(sizeFactors(2, 'solid')).toMatchObject({ mass: 8, inertia: 32 });
  });

  it('scales exactly the design numbers it names, and nothing else', () => {
    const d = leafLike();
    d.body.meshScale = 1.5;
    const s = 1.1;
    const scaled = scaledDesign(d, s, 'thin');
    const k = sizeFactors(s, 'thin');
    expect(scaled.body.mass).toBe(d.body.mass * k.mass);
    expect(scaled.body.meshScale).toBe(1.5 * s);
    scaled.body.inertia.forEach((row, r) =>
      row.forEach((x, c) => expect(x).toBe(d.body.inertia[r][c] * k.inertia)),
    );
    expect(scaled.body.addedMass.translational[1][1]).toBe(3e-3 * k.addedMass);
    expect(scaled.body.addedMass.rotational[2][2]).toBe(3e-8 * k.addedInertia);
    expect(scaled.air.rotationalDrag).toEqual(d.air.rotationalDrag.map((x) => x * s ** 5));
    expect(scaled.air.rotationalDrag[1]).toBe(2e-7 * k.rotationalDrag);
    expect(scaled.air.rotationalLift[0]).toBe(3e-4 * k.rotationalLift);
    scaled.force.coefficients.forEach((row, i) =>
      row.forEach((x, c) => expect(x).toBe(d.force.coefficients[i][c] * k.force)),
    );
    expect(scaled.torque.coefficients[7][1]).toBe(d.torque.coefficients[7][1] * k.torque);
    expect(scaled.origin.force).toEqual(scaled.force.coefficients);
    expect(scaled.history).toEqual([]);
    expect(scaled.gravity).toEqual(d.gravity);
    expect(scaled.sim).toEqual(d.sim);
    // The design itself is unchanged.
    expect(d).toEqual({ ...leafLike(), body: { ...leafLike().body, meshScale: 1.5 } });
    // Size 1: every number as it was.
    const same = scaledDesign(d, 1, 'solid');
    expect(same.body).toEqual(d.body);
    expect(same.force).toEqual(d.force);
  });
});

describe('the objects of a scene', () => {
  it('are the same for a seed, other for another seed', () => {
    expect(drawObjects(scene())).toEqual(drawObjects(scene()));
    const other = drawObjects(scene({ seed: 8 }));
    expect(other[0].initial.position).not.toEqual(drawObjects(scene())[0].initial.position);
  });

  it('object i does not depend on the count, nor on the other spreads', () => {
    const all = drawObjects(scene());
    expect(drawObjects(scene({ count: 10 }))).toEqual(all.slice(0, 10));
    const noSpin = drawObjects(
      scene({ variation: { tilt: 30, yaw: 180, throw: 0.3, size: 0.15 } }),
    );
    noSpin.forEach((o, i) => {
      expect(o.initial.position).toEqual(all[i].initial.position);
      expect(o.size).toBe(all[i].size);
      expect(o.initial.angularVelocity).toEqual([0, 0, 0]);
    });
  });

  it('start in the emitter, in the release window, within the variation', () => {
    const objects = drawObjects(scene());
    const counts = [0, 0];
    for (const o of objects) {
      counts[o.design]++;
      const [x, y, z] = o.initial.position;
      expect(Math.abs(x)).toBeLessThanOrEqual(1.5);
      expect(Math.abs(y - 4)).toBeLessThanOrEqual(0.25);
      expect(Math.abs(z)).toBeLessThanOrEqual(1);
      expect(o.release).toBeGreaterThanOrEqual(1);
      expect(o.release).toBeLessThanOrEqual(6);
      expect(Math.abs(o.size - 1)).toBeLessThanOrEqual(0.15);
      // The body's y axis is within the tilt of the vertical (the design starts level).
      const [qx, , qz] = o.initial.orientation;
      const yy = 1 - 2 * (qx * qx + qz * qz);
      expect(Math.acos(Math.min(1, yy)) * (180 / Math.PI)).toBeLessThanOrEqual(30 + 1e-9);
      expect(Math.hypot(...o.initial.orientation)).toBeCloseTo(1, 14);
      o.initial.angularVelocity.forEach((w) => expect(Math.abs(w)).toBeLessThanOrEqual(2));
      const [vx, vy, vz] = o.initial.velocity;
      expect(vy).toBe(0);
      expect(Math.hypot(vx, vz)).toBeLessThanOrEqual(0.3);
    }
    // Weights 3 : 1.
    expect(counts[0] / objects.length).toBeGreaterThan(0.65);
    expect(counts[0] / objects.length).toBeLessThan(0.85);
    // The spread is used: sizes and releases cover their ranges.
    const sizes = objects.map((o) => o.size);
    expect(Math.max(...sizes) - Math.min(...sizes)).toBeGreaterThan(0.25);
  });

  it('sample disks and points', () => {
    const u = [0.999, 0.25, 0.5];
    expect(emitterPoint({ shape: 'point', center: [1, 2, 3] }, u, [0, 0, 0])).toEqual([1, 2, 3]);
    const flat = emitterPoint(
      { shape: 'disk', center: [0, 5, 0], radius: 2, horizontal: true },
      u,
      [0, 0, 0],
    );
    expect(flat[1]).toBe(5);
    expect(Math.hypot(flat[0], flat[2])).toBeCloseTo(2 * Math.sqrt(0.999), 12);
    // Vertical, facing a wind along +x: the disk lies in the plane x = 0.
    const up = emitterPoint(
      { shape: 'disk', center: [0, 5, 0], radius: 2, horizontal: false },
      u,
      [3, 0, 0],
    );
    expect(up[0]).toBeCloseTo(0, 12);
    expect(Math.hypot(up[1] - 5, up[2])).toBeCloseTo(2 * Math.sqrt(0.999), 12);
  });

  it('fall as designs in the scene air, from their release to the end of the scene', () => {
    const s = scene();
    const draw = drawObjects(s)[3];
    const d = objectDesign(s, draw, 'thin');
    const base = s.designs[draw.design].design;
    expect(d.name).toBe(`${base.name} #3`);
    expect(d.sim).toEqual({
      ...base.sim,
      duration: 12 - draw.release,
      fps: 30,
      ground: 0,
      start: draw.release,
      // A scene's contact for every object: "settle" where the scene does not say.
      contact: 'settle',
    });
    expect(d.air.wind).toEqual([1.5, 0, 0]);
    expect(d.air.gust).toEqual({ seed: 3, intensity: [0.8, 0.3], band: [0.05, 2] });
    expect(d.air.rotationalLift[0]).toBe(3e-4 * sizeFactors(draw.size, 'thin').rotationalLift);
    expect(d.body.mass).toBe(base.body.mass * draw.size * draw.size);
    expect(d.initial).toEqual(draw.initial);
  });
});

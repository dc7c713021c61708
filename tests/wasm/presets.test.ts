// Every shipped preset: a valid design built with the smooth prior, carrying the added mass
// and rotational lift estimated from its mesh (as an imported mesh does), whose fast
// simulation matches the definition integrated with a 1e-5 s step, and a sphere with
// isotropic drag whose terminal speed is a real ball's.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';
import { publicAssets } from '../../web/cli/io.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { importMeshFile } from '../../web/engine/mesh-import.js';
import { presetBody } from '../../web/engine/preset.js';
import { buildPreset, loadPresetSources, PRESET_NAMES } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';

let core: HedgehogCore;
const presets = new Map<string, Design>();
beforeAll(async () => {
  core = await loadCore();
  for (const name of PRESET_NAMES) presets.set(name, await buildPreset(core, publicAssets, name));
});

/** Quaternion distance 1 - |q1 . q2| (0 for the same rotation, either sign). */
const quaternionDistance = (a: number[], b: number[]) =>
  1 - Math.abs(a.reduce((s, x, i) => s + x * b[i], 0));

describe.each(PRESET_NAMES)('preset %s', (name) => {
  it('is a valid design that reads back unchanged', () => {
    const design = presets.get(name)!;
    expect(parseDesign(JSON.parse(JSON.stringify(design)))).toEqual(design);
    expect(design.body.mass).toBeGreaterThan(0);
    expect(design.history).toEqual([]);
  });

  it('falls, and its fast path matches a 1e-5 s exact run over the first second', async () => {
    const design = presets.get(name)!;
    const second: Design = { ...design, sim: { ...design.sim, duration: 1 } };
    const vertices = await contactVertices(core, publicAssets, design);
    const fast = simulateDesign(core, second, { contactVertices: vertices });
    const fine: Design = { ...second, sim: { ...second.sim, dt: 1e-5 } };
    const reference = simulateDesign(core, fine, { contactVertices: vertices, exact: true });
    expect(fast.end).not.toBe('diverged');
    expect(fast.frames.length).toBe(reference.frames.length);
    let worstPosition = 0;
    let worstOrientation = 0;
    fast.frames.forEach((frame, i) => {
      const ref = reference.frames[i];
      worstPosition = Math.max(
        worstPosition,
        Math.hypot(...frame.position.map((x, c) => x - ref.position[c])),
      );
      worstOrientation = Math.max(
        worstOrientation,
        quaternionDistance(frame.orientation, ref.orientation),
      );
    });
    expect(worstPosition).toBeLessThan(1e-3);
    expect(worstOrientation).toBeLessThan(1e-3);
    // It moves: after one second the body has fallen.
    const last = fast.frames[fast.frames.length - 1];
    expect(last.position[1]).toBeLessThan(design.initial.position[1]);
  });
});

/** n random unit directions (x y z rows) from a seeded generator. */
function randomDirections(n: number, seed: number): Float64Array {
  let state = seed >>> 0;
  const uniform = () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0; // LCG, enough for directions
    return (state + 0.5) / 2 ** 32;
  };
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const z = 2 * uniform() - 1;
    const phi = 2 * Math.PI * uniform();
    const r = Math.sqrt(1 - z * z);
    out.set([r * Math.cos(phi), r * Math.sin(phi), z], 3 * i);
  }
  return out;
}

describe.each(PRESET_NAMES)('preset %s fit', (name) => {
  it('is built with the smooth prior and says so in its design', () => {
    expect(presets.get(name)!.fit.prior).toBe('smooth');
  });
});

/** A scale of a preset file (one factor or per axis) as three factors. */
const perAxis = (given: number | number[] | undefined, absent: number): number[] =>
  given === undefined
    ? [absent, absent, absent]
    : typeof given === 'number'
      ? [given, given, given]
      : given;

describe.each(PRESET_NAMES)('preset %s defaults from the mesh', (name) => {
  it('writes the equivalent-ellipsoid added mass and the scaled strip c_R into its design', async () => {
    const { spec, mesh } = await loadPresetSources(publicAssets, name);
    const design = presets.get(name)!;
    const body = presetBody(core, spec, mesh).mesh;
    const kind = spec.material.kind;
    // Exactly the core's estimates of the body-frame mesh, in the air the design falls through.
    expect(design.body.addedMass).toEqual(core.addedMass(body, kind, design.air.density));
    const scale = perAxis(spec.rotationalLiftScale, kind === 'thin' ? 1 : 0);
    const strip = core.rotationalLift(body);
    expect(design.air.rotationalLift).toEqual(strip.map((c, i) => c * scale[i]));
    // The added mass is there: A along the plate's normal (body y) or, for the ball, half
    // the displaced air's mass on every axis.
    const a = design.body.addedMass.translational;
    expect(a[1][1]).toBeGreaterThan(0);
    if (name === 'sphere') {
      expect(spec.rotationalLiftScale ?? 0).toBe(0);
      expect(design.air.rotationalLift).toEqual([0, 0, 0]);
    }
  });
});

describe('imported meshes', () => {
  it('get the same defaults: c_R of the finite body (a thin shell the strip c_R times the finite-span factor, a ball none), both the added mass', async () => {
    const cells = 4;
    const vertices: string[] = [];
    const faces: string[] = [];
    for (let j = 0; j <= cells; j++) {
      for (let i = 0; i <= cells; i++)
        vertices.push(`v ${(i / cells - 0.5) * 0.08} 0 ${(j / cells - 0.5) * 0.04}`);
    }
    for (let j = 0; j < cells; j++) {
      for (let i = 0; i < cells; i++) {
        const v = j * (cells + 1) + i + 1;
        faces.push(`f ${v} ${v + 1} ${v + cells + 2}`, `f ${v} ${v + cells + 2} ${v + cells + 1}`);
      }
    }
    const obj = new TextEncoder().encode([...vertices, ...faces].join('\n') + '\n');
    const thin = importMeshFile(core, 'plate.obj', obj);
    expect(thin.design.air.rotationalLift).toEqual(core.bodyRotationalLift(thin.mesh, 'thin').lift);
    // An 8 x 4 cm rectangle, normal y: the strip c_R = pi (0.08 * 0.04^2, 0, 0.04 * 0.08^2) m^3
    // times Helmbold's kappa(AR) = AR / (2 + sqrt(AR^2 + 4)) with AR = span^2 / area: 2 about
    // x, 1/2 about z (docs/physics.md).
    const kappa = (ar: number) => ar / (2 + Math.sqrt(ar * ar + 4));
    const [sx, , sz] = core.rotationalLift(thin.mesh);
    expect(Math.abs(sx / (Math.PI * 0.08 * 0.04 ** 2) - 1)).toBeLessThan(1e-9);
    expect(Math.abs(sz / (Math.PI * 0.04 * 0.08 ** 2) - 1)).toBeLessThan(1e-9);
    const [cx, cy, cz] = thin.design.air.rotationalLift;
    expect(Math.abs(cx / (sx * kappa(2)) - 1)).toBeLessThan(1e-6);
    expect(Math.abs(cz / (sz * kappa(0.5)) - 1)).toBeLessThan(1e-6);
    expect(cy).toBe(0);
    // The lift's aerodynamic centre a quarter of the mean chord up: 4 cm across x, 8 cm across z.
    const [kx, ky, kz] = thin.design.air.rotationalLiftArm;
    expect(Math.abs(kx / 0.01 - 1)).toBeLessThan(1e-3);
    expect(Math.abs(kz / 0.02 - 1)).toBeLessThan(1e-3);
    expect(ky).toBe(0);
    // The 16 panels of the rotation coupling holding the plate's area, unless refused.
    const panels = thin.design.air.surface.panels;
    expect(panels).toHaveLength(16);
    const area = panels.reduce((s, row) => s + Math.hypot(row[3], row[4], row[5]), 0);
    expect(Math.abs(area / (0.08 * 0.04) - 1)).toBeLessThan(1e-12);
    const bare = importMeshFile(core, 'plate.obj', obj, { surfacePanels: false });
    expect(bare.design.air.surface.panels).toEqual([]);
    expect(thin.design.body.addedMass).toEqual(
      core.addedMass(thin.mesh, 'thin', thin.design.air.density),
    );
    expect(thin.design.body.addedMass.translational[1][1]).toBeGreaterThan(0);

    // The foam ball's closed mesh imports as a solid: the ellipsoid's A (a sphere: half the
    // displaced air's mass on each axis), no rotational lift (as thick as it is wide).
    const ball = new TextEncoder().encode(await publicAssets.readText('meshes/sphere.obj'));
    const solid = importMeshFile(core, 'ball.obj', ball);
    expect(solid.notes.some((n) => n.includes('closed solid'))).toBe(true);
    expect(solid.design.air.rotationalLift).toEqual([0, 0, 0]);
    expect(solid.design.body.addedMass).toEqual(
      core.addedMass(solid.mesh, 'solid', solid.design.air.density),
    );
    const a = solid.design.body.addedMass.translational;
    expect(Math.abs(a[0][0] - a[1][1]) / a[0][0]).toBeLessThan(0.01);
  });
});

describe('sphere preset', () => {
  it('has isotropic drag: |c_F| within 2% (max - min over mean) over 4000 random directions, along the wind', () => {
    const sphere = presets.get('sphere')!;
    const dirs = randomDirections(4000, 2024);
    const field = core.fieldEval(sphere.degree, sphere.force.coefficients.flat(), dirs);
    let lo = Infinity;
    let hi = 0;
    let sum = 0;
    let worstAngle = 0;
    for (let i = 0; i < 4000; i++) {
      const f = field.subarray(3 * i, 3 * i + 3);
      const m = Math.hypot(f[0], f[1], f[2]);
      lo = Math.min(lo, m);
      hi = Math.max(hi, m);
      sum += m;
      const along = (f[0] * dirs[3 * i] + f[1] * dirs[3 * i + 1] + f[2] * dirs[3 * i + 2]) / m;
      worstAngle = Math.max(worstAngle, Math.acos(Math.min(1, along)));
    }
    expect((hi - lo) / (sum / 4000)).toBeLessThan(0.02);
    expect(worstAngle).toBeLessThan(0.02); // rad: drag, no side force
  });

  it("falls at a real ball's terminal speed: within 5% of sqrt(2 m g / (rho 0.47 pi r^2)), within 1% of its own field's", async () => {
    const sphere = presets.get('sphere')!;
    const vertices = await contactVertices(core, publicAssets, sphere);
    if (!vertices) throw new Error('the sphere preset has a mesh');
    let radius = 0;
    for (let i = 0; i < vertices.length; i += 3) {
      radius = Math.max(radius, Math.hypot(vertices[i], vertices[i + 1], vertices[i + 2]));
    }
    const trajectory = simulateDesign(core, sphere, { contactVertices: vertices });
    expect(trajectory.end).toBe('ground');
    const last = trajectory.frames[trajectory.frames.length - 1];
    const speed = Math.hypot(...last.velocity);
    const g = Math.hypot(...sphere.gravity);
    const weight = 2 * sphere.body.mass * g;
    const real = Math.sqrt(weight / (sphere.air.density * 0.47 * Math.PI * radius * radius));
    expect(Math.abs(speed - real) / real).toBeLessThan(0.05);
    // The drag area of the sphere's own field, at the wind it falls through.
    const field = core.fieldEval(
      sphere.degree,
      sphere.force.coefficients.flat(),
      last.windDirection,
    );
    const own = Math.sqrt(weight / (sphere.air.density * Math.hypot(field[0], field[1], field[2])));
    expect(Math.abs(speed - own) / own).toBeLessThan(0.01);
    // Isotropic drag: the force is along the wind, so the fall stays vertical.
    const height = sphere.initial.position[1] - sphere.sim.ground;
    expect(Math.hypot(last.position[0], last.position[2])).toBeLessThan(0.002 * height);
  });
});

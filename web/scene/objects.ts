// A scene's objects: each one's draws from the scene's seeded generator (random.ts), and the
// ordinary design it falls as (formats.md "Scene file": every object is a design fall).
//
// Object i takes the next OBJECT_DRAWS uniform numbers u₁ … u₁₄ of splitmix64 seeded with
// the scene's seed, always all of them and in this order whatever the variation, so that
// object i is the same in a scene of any count and changing one spread does not move the
// others' draws:
//   u₁ design, by weight (the first j with u₁·Σw < w₁ + … + w_j);
//   u₂ release time r = first + u₂·(last − first);
//   u₃ u₄ u₅ position in the emitter (emitter.ts);
//   u₆ tilt angle (2u₆ − 1)·tilt about the horizontal axis (cos h, 0, sin h), h = 2π·u₇;
//   u₈ turn (2u₈ − 1)·yaw about the vertical; the orientation is turn ⊗ tilt ⊗ the design's
//      (both applied in the world frame);
//   u₉ u₁₀ u₁₁ angular velocity: the design's + (2u − 1)·spin per body axis x, y, z;
//   u₁₂ u₁₃ throw: the design's velocity + ρ·(cos φ, 0, sin φ), ρ = throw·√u₁₂ (uniform over
//      the disk of radius `throw`), φ = 2π·u₁₃;
//   u₁₄ size s = 1 + (2u₁₄ − 1)·size.
import type { Design, InitialState, Quat, Vec3 } from '../design/types.js';
import { multiplyQuaternions as multiply } from '../design/orientation.js';
import { EMITTER_DRAWS, emitterPoint } from './emitter.js';
import { sceneRandom } from './random.js';
import { scaledBody, scaledDesign } from './scaling.js';
import type { BodyKind, Scene } from './scene.js';

/** Uniform numbers each object draws. */
export const OBJECT_DRAWS = 14;

/** What object i drew: everything but its design's own numbers. */
export interface ObjectDraw {
  /** The object's number, 0 … count − 1. */
  index: number;
  /** Index of its design in the scene's designs. */
  design: number;
  /** Size factor s. */
  size: number;
  /** Scene time of its release, s. */
  release: number;
  initial: InitialState;
}

const DEG = Math.PI / 180;

/** The design index u picks by weight. */
function pick(weights: readonly number[], u: number): number {
  const total = weights.reduce((s, w) => s + w, 0);
  let target = u * total;
  for (let j = 0; j < weights.length; j++) {
    target -= weights[j];
    if (target < 0) return j;
  }
  return weights.length - 1;
}

/** Every object's draws, in order. */
export function drawObjects(scene: Scene): ObjectDraw[] {
  const next = sceneRandom(scene.seed);
  const weights = scene.designs.map((d) => d.weight);
  const [first, last] = scene.release;
  const v = scene.variation;
  const objects: ObjectDraw[] = [];
  for (let index = 0; index < scene.count; index++) {
    const u = Array.from({ length: OBJECT_DRAWS }, next);
    const design = pick(weights, u[0]);
    const own = scene.designs[design].design.initial;
    const position = emitterPoint(scene.emitter, u.slice(2, 2 + EMITTER_DRAWS), scene.air.wind);
    const angle = (2 * u[5] - 1) * v.tilt * DEG;
    const heading = 2 * Math.PI * u[6];
    const st = Math.sin(angle / 2);
    const tilt: Quat = [Math.cos(heading) * st, 0, Math.sin(heading) * st, Math.cos(angle / 2)];
    const turn = (2 * u[7] - 1) * v.yaw * DEG;
    const yaw: Quat = [0, Math.sin(turn / 2), 0, Math.cos(turn / 2)];
    const angularVelocity = own.angularVelocity.map(
      (w, a) => w + (2 * u[8 + a] - 1) * v.spin,
    ) as Vec3;
    const r = v.throw * Math.sqrt(u[11]);
    const phi = 2 * Math.PI * u[12];
    const [vx, vy, vz] = own.velocity;
    objects.push({
      index,
      design,
      size: 1 + (2 * u[13] - 1) * v.size,
      release: first + u[1] * (last - first),
      initial: {
        ...structuredClone(own),
        position,
        orientation: multiply(yaw, multiply(tilt, own.orientation)),
        velocity: [vx + r * Math.cos(phi), vy, vz + r * Math.sin(phi)],
        angularVelocity,
      },
    });
  }
  return objects;
}

/** The keys of an object's design that are its own (the result JSON lists them). */
export type ObjectKeys = Pick<Design, 'name' | 'body' | 'air' | 'initial' | 'sim'>;

/**
 * Object `draw`'s own keys: its design's body scaled to its size (scaling.ts), its drawn start
 * at scene time `release` (sim.start, the gusts' clock) for the rest of the scene, the scene's
 * air (density, wind, gusts) with its own scaled rotational drag and lift, the scene's ground,
 * fps and contact (sim.contact). Gravity, the step dt, friction and restitution stay its
 * design's.
 */
export function objectKeys(scene: Scene, draw: ObjectDraw, kind: BodyKind): ObjectKeys {
  const base = scene.designs[draw.design].design;
  const { body, air } = scaledBody(base, draw.size, kind);
  const { gust } = scene.air;
  return {
    name: `${base.name} #${draw.index}`,
    body,
    air: {
      ...air,
      density: scene.air.density,
      wind: [...scene.air.wind],
      gust: { seed: gust.seed, intensity: [...gust.intensity], band: [...gust.band] },
    },
    initial: structuredClone(draw.initial),
    sim: {
      ...base.sim,
      duration: scene.duration - draw.release,
      fps: scene.fps,
      ground: scene.ground,
      start: draw.release,
      contact: scene.contact,
    },
  };
}

/**
 * The design object `draw` falls as (formats.md: an ordinary design): its design scaled to its
 * size (scaledDesign: the fields too) with the object's own keys (objectKeys).
 */
export function objectDesign(scene: Scene, draw: ObjectDraw, kind: BodyKind): Design {
  const base = scene.designs[draw.design].design;
  return { ...scaledDesign(base, draw.size, kind), ...objectKeys(scene, draw, kind) };
}

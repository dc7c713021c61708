// The wind at the body in the preview: an arrow upwind of the body pointing along the wind
// (longer for a stronger wind) and streaks drifting past it with the wind, both at the
// playhead's frame. Where the wind comes from is a WindSource: the design's steady wind, or,
// with gusts (air.gust), the wind w(t, x) of model.md at each frame's time and body position
// (design/gust.ts), so that the arrow swings and the streaks speed up and slow down with the
// gusts over the playback.
import * as THREE from 'three';
import { windField } from '../design/gust.js';
import { FRAME_STRIDE } from '../design/trajectory.js';
import type { Air, Vec3 } from '../design/types.js';
import type { PackedTrajectory } from '../design/view-model.js';

/** The wind at the body at frame `index` of a fall, world frame, m/s, written into `out`. */
export interface WindSource {
  at(trajectory: PackedTrajectory, index: number, out: THREE.Vector3): THREE.Vector3;
  /** How far the air has moved (m, ∫|w| dt) from the first frame to frame `index`. */
  travelled(trajectory: PackedTrajectory, index: number): number;
}

/** The same wind at every frame (design.air.wind). */
export function steadyWind(wind: Vec3): WindSource {
  const speed = Math.hypot(wind[0], wind[1], wind[2]);
  return {
    at: (_t, _i, out) => out.set(wind[0], wind[1], wind[2]),
    travelled: (t, i) => t.frames[i * FRAME_STRIDE] * speed,
  };
}

/**
 * The wind of a design's air at the body, frame by frame: steady without gusts; with gusts,
 * w(t, x) at each frame's time and centre of mass (the gusts' clock from `start`, sim.start),
 * computed once per fall (16 cosines per axis and frame) with the air's path ∫|w| dt.
 */
export function designWind(air: Pick<Air, 'wind' | 'gust'>, start: number): WindSource {
  const field = windField(air, start);
  if (!field.gusty) return steadyWind(air.wind);
  let cached: { trajectory: PackedTrajectory; wind: Float64Array; path: Float64Array } | null =
    null;
  const framesOf = (trajectory: PackedTrajectory) => {
    if (cached?.trajectory === trajectory) return cached;
    const n = trajectory.frameCount;
    const f = trajectory.frames;
    const wind = new Float64Array(3 * n);
    const path = new Float64Array(n);
    const w = [0, 0, 0];
    for (let i = 0; i < n; i++) {
      const o = i * FRAME_STRIDE;
      field.at(f[o], f.subarray(o + 1, o + 4), w);
      wind.set(w, 3 * i);
      if (i > 0) {
        const speed = (k: number) => Math.hypot(wind[3 * k], wind[3 * k + 1], wind[3 * k + 2]);
        path[i] = path[i - 1] + 0.5 * (speed(i - 1) + speed(i)) * (f[o] - f[o - FRAME_STRIDE]);
      }
    }
    cached = { trajectory, wind, path };
    return cached;
  };
  const clamp = (t: PackedTrajectory, i: number) => Math.max(0, Math.min(t.frameCount - 1, i));
  return {
    at: (t, i, out) => {
      const { wind } = framesOf(t);
      const k = 3 * clamp(t, i);
      return out.set(wind[k], wind[k + 1], wind[k + 2]);
    },
    travelled: (t, i) => framesOf(t).path[clamp(t, i)],
  };
}

const STREAKS = 14;
/** Below this speed (m/s) there is no wind to show. */
const CALM = 1e-3;

export class WindIndicator {
  readonly object = new THREE.Group();
  private readonly arrow: THREE.Group;
  private readonly streaks: THREE.LineSegments;
  private readonly streakPoints: THREE.BufferAttribute;
  /** Each streak's fixed place across the wind (two offsets) and phase along it. */
  private readonly layout = new Float32Array(3 * STREAKS);
  private source: WindSource = steadyWind([0, 0, 0]);
  private radius = 0.05;
  private readonly wind = new THREE.Vector3();
  private readonly across = [new THREE.Vector3(), new THREE.Vector3()];
  private readonly up = new THREE.Vector3(0, 1, 0);

  constructor() {
    const material = new THREE.MeshBasicMaterial({
      color: 0x1f8a9e,
      transparent: true,
      opacity: 0.85,
    });
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.04, 0.04, 0.7, 8), material);
    shaft.position.y = 0.35;
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.11, 0.3, 12), material);
    head.position.y = 0.85;
    this.arrow = new THREE.Group();
    this.arrow.add(shaft, head);
    this.streakPoints = new THREE.BufferAttribute(new Float32Array(6 * STREAKS), 3);
    this.streakPoints.setUsage(THREE.DynamicDrawUsage);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.streakPoints);
    this.streaks = new THREE.LineSegments(
      geometry,
      new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.7 }),
    );
    this.streaks.frustumCulled = false;
    // A fixed pseudo-random layout (golden-ratio sequences): the streaks look the same on
    // every load and drift smoothly as the playhead moves.
    for (let k = 0; k < STREAKS; k++) {
      const angle = 2 * Math.PI * ((k * 0.618034) % 1);
      const distance = 1.2 + 1.8 * ((k * 0.754878) % 1);
      this.layout[3 * k] = Math.cos(angle) * distance;
      this.layout[3 * k + 1] = Math.sin(angle) * distance;
      this.layout[3 * k + 2] = (k * 0.56984) % 1;
    }
    this.object.add(this.arrow, this.streaks);
    this.object.visible = false;
  }

  setSource(source: WindSource): void {
    this.source = source;
  }

  /** The body's size sets the indicator's (m). */
  setBodyRadius(radius: number): void {
    this.radius = Math.max(0.01, radius);
  }

  /** Shows the wind at frame `index` around the body's position at that frame. */
  show(trajectory: PackedTrajectory, index: number): void {
    const wind = this.source.at(trajectory, index, this.wind);
    const speed = wind.length();
    this.object.visible = speed > CALM;
    if (!this.object.visible) return;
    const f = trajectory.frames;
    const o = index * FRAME_STRIDE;
    const r = this.radius;
    const centre = new THREE.Vector3(f[o + 1], f[o + 2], f[o + 3]);
    const along = wind.clone().divideScalar(speed);
    // The arrow: upwind of the body, pointing at it, 1.5 to 6 body radii long (saturating).
    const length = r * (1.5 + (4.5 * speed) / (speed + 3));
    this.arrow.quaternion.setFromUnitVectors(this.up, along);
    this.arrow.scale.set(r * 0.8, length, r * 0.8);
    this.arrow.position.copy(centre).addScaledVector(along, -(2 * r + length));
    // The streaks: short segments on a cylinder around the body, drifting with the wind over
    // a span of 10 radii (their phase advances with the frame's time and the wind's speed).
    const [a, b] = this.across;
    a.crossVectors(along, Math.abs(along.y) < 0.9 ? this.up : new THREE.Vector3(1, 0, 0));
    a.normalize();
    b.crossVectors(along, a);
    const span = 10 * r;
    const streak = Math.min(0.4 * span, Math.max(r, speed * 0.06));
    const drift = this.source.travelled(trajectory, index) / span;
    const p = this.streakPoints.array as Float32Array;
    const point = new THREE.Vector3();
    for (let k = 0; k < STREAKS; k++) {
      const phase = (this.layout[3 * k + 2] + drift) % 1;
      point
        .copy(centre)
        .addScaledVector(a, this.layout[3 * k] * r)
        .addScaledVector(b, this.layout[3 * k + 1] * r)
        .addScaledVector(along, (phase - 0.5) * span);
      point.toArray(p, 6 * k + 3);
      point.addScaledVector(along, -streak).toArray(p, 6 * k);
    }
    this.streakPoints.needsUpdate = true;
  }
}

// The Variations view's drawing in the preview: each world's fall as a faint trail (in-place
// line buffers, render/line-buffers.ts), its landing point, and circles holding half and 90%
// of the landings (radius_50, radius_90) about their mean; one world highlighted under the
// pointer. Owns only these three.js objects; the worlds come from the solve worker.
import * as THREE from 'three';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';
import { PolylineBuffer } from '../render/line-buffers.js';
import type { View } from '../render/view.js';
import type { EnsembleAnswer } from './solve-protocol.js';

const TRAIL = { color: 0x3b5f8f, opacity: 0.28 };
const HIGHLIGHT = 0xd1401f;
const CIRCLE_SEGMENTS = 96;
/** CSS px: the pointer picks the world whose trail or landing is this near. */
export const PICK_RADIUS = 14;

export class VariationsOverlay {
  readonly group = new THREE.Group();
  private readonly trails: PolylineBuffer[] = [];
  private readonly faint = new THREE.LineBasicMaterial({
    color: TRAIL.color,
    transparent: true,
    opacity: TRAIL.opacity,
    depthWrite: false,
  });
  private readonly bright = new THREE.LineBasicMaterial({ color: HIGHLIGHT });
  private readonly points: THREE.Points;
  private readonly pointPositions: THREE.BufferAttribute;
  private readonly marker: THREE.Mesh;
  private readonly circle50: THREE.LineLoop;
  private readonly circle90: THREE.LineLoop;
  private answer: EnsembleAnswer | null = null;
  highlighted = -1;

  constructor(private readonly view: View) {
    this.pointPositions = new THREE.BufferAttribute(new Float32Array(3 * 256), 3);
    this.pointPositions.setUsage(THREE.DynamicDrawUsage);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.pointPositions);
    geometry.setDrawRange(0, 0);
    this.points = new THREE.Points(
      geometry,
      new THREE.PointsMaterial({ color: 0x1f3b63, size: 6, sizeAttenuation: false }),
    );
    this.points.frustumCulled = false;
    this.marker = new THREE.Mesh(
      new THREE.RingGeometry(0.012, 0.02, 32),
      new THREE.MeshBasicMaterial({ color: HIGHLIGHT, side: THREE.DoubleSide, depthWrite: false }),
    );
    this.marker.rotation.x = -Math.PI / 2;
    this.marker.visible = false;
    const unitCircle = new THREE.BufferGeometry().setFromPoints(
      Array.from({ length: CIRCLE_SEGMENTS }, (_, i) => {
        const a = (2 * Math.PI * i) / CIRCLE_SEGMENTS;
        return new THREE.Vector3(Math.cos(a), 0, Math.sin(a));
      }),
    );
    this.circle50 = new THREE.LineLoop(
      unitCircle,
      new THREE.LineBasicMaterial({ color: 0x1f3b63 }),
    );
    this.circle90 = new THREE.LineLoop(
      unitCircle,
      new THREE.LineDashedMaterial({ color: 0x1f3b63, dashSize: 0.02, gapSize: 0.015 }),
    );
    this.group.add(this.points, this.marker, this.circle50, this.circle90);
    this.group.visible = false;
    view.scene.add(this.group);
  }

  viewOf(): View {
    return this.view;
  }

  get visible(): boolean {
    return this.group.visible;
  }

  setVisible(on: boolean): void {
    this.group.visible = on;
    this.view.markDirty();
  }

  /** Draws the worlds of an answer (rewriting the buffers in place). */
  show(answer: EnsembleAnswer): void {
    this.answer = answer;
    const f = answer.frames;
    while (this.trails.length < answer.count) {
      const trail = new PolylineBuffer(this.faint);
      trail.line.renderOrder = 1;
      this.trails.push(trail);
      this.group.add(trail.line);
    }
    this.trails.forEach((trail, w) => {
      trail.line.visible = w < answer.count;
      if (w >= answer.count) return;
      const first = answer.offsets[w];
      const count = answer.offsets[w + 1] - first;
      trail.set(count, (i, out, at) => {
        const o = (first + i) * FRAME_STRIDE + FRAME_OFFSETS.position;
        out[at] = f[o];
        out[at + 1] = f[o + 1];
        out[at + 2] = f[o + 2];
      });
    });
    const p = this.pointPositions.array as Float32Array;
    let n = 0;
    for (const landing of answer.landings) {
      if (!landing || n >= 256) continue;
      p.set([landing.x, 0.004, landing.z], 3 * n++);
    }
    this.pointPositions.needsUpdate = true;
    this.points.geometry.setDrawRange(0, n);
    const { centre, spread } = answer;
    for (const [circle, r] of [
      [this.circle50, spread.radius_50],
      [this.circle90, spread.radius_90],
    ] as const) {
      circle.visible = centre !== null && r !== null && r > 0;
      if (!circle.visible || !centre || r === null) continue;
      circle.position.set(centre.x, 0.003, centre.z);
      circle.scale.setScalar(r);
      circle.computeLineDistances();
    }
    this.highlight(this.highlighted < answer.count ? this.highlighted : -1);
    this.view.markDirty();
  }

  /** Highlights world i (−1: none). */
  highlight(i: number): void {
    this.highlighted = i;
    this.trails.forEach((trail, w) => {
      trail.line.material = w === i ? this.bright : this.faint;
      trail.line.renderOrder = w === i ? 2 : 1;
    });
    const landing = i >= 0 ? this.answer?.landings[i] : null;
    this.marker.visible = !!landing;
    if (landing) this.marker.position.set(landing.x, 0.005, landing.z);
    this.view.markDirty();
  }

  /** The world whose trail or landing is nearest to (x, y) in the view's CSS px, or −1. */
  pick(x: number, y: number): number {
    const answer = this.answer;
    if (!answer || !this.group.visible) return -1;
    const camera = this.view.camera;
    const { width, height } = this.view.size();
    const v = new THREE.Vector3();
    let best = -1;
    let bestD = PICK_RADIUS;
    const f = answer.frames;
    const test = (w: number, px: number, py: number, pz: number) => {
      v.set(px, py, pz).project(camera);
      if (v.z > 1) return;
      const d = Math.hypot(((v.x + 1) / 2) * width - x, ((1 - v.y) / 2) * height - y);
      if (d < bestD) {
        bestD = d;
        best = w;
      }
    };
    for (let w = 0; w < answer.count; w++) {
      const landing = answer.landings[w];
      if (landing) test(w, landing.x, 0, landing.z);
      const first = answer.offsets[w];
      const last = answer.offsets[w + 1];
      const step = Math.max(1, Math.floor((last - first) / 120));
      for (let i = first; i < last; i += step) {
        const o = i * FRAME_STRIDE + FRAME_OFFSETS.position;
        test(w, f[o], f[o + 1], f[o + 2]);
      }
    }
    return best;
  }

  /** The screen position (view CSS px) of world i's landing, for the tests. */
  landingOnScreen(i: number): { x: number; y: number } | null {
    const landing = this.answer?.landings[i];
    if (!landing) return null;
    const s = this.view.toScreen(new THREE.Vector3(landing.x, 0, landing.z));
    return { x: s.x, y: s.y };
  }
}

// Lines whose points change on every preview, written in place: each keeps a preallocated GPU
// buffer, draws the part in use (draw range, instance count) and grows (doubling) only when a
// longer line comes, so that no geometry is built per preview.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';

const INITIAL_POINTS = 1024;

/** Writes point i of a line into out[0..2]. */
export type PointSource = (i: number, out: Float32Array | number[], offset: number) => void;

function capacityFor(points: number, current: number): number {
  let capacity = Math.max(INITIAL_POINTS, current);
  while (capacity < points) capacity *= 2;
  return capacity;
}

/** A one-pixel polyline (THREE.Line) of up to its capacity of points. */
export class PolylineBuffer {
  readonly line: THREE.Line;
  private positions: THREE.BufferAttribute;

  constructor(material: THREE.LineBasicMaterial) {
    this.positions = this.allocate(INITIAL_POINTS);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.positions);
    geometry.setDrawRange(0, 0);
    this.line = new THREE.Line(geometry, material);
    this.line.frustumCulled = false;
  }

  /** The line through `count` points, point i written by `point`. */
  set(count: number, point: PointSource): void {
    if (count > this.positions.count) {
      this.positions = this.allocate(capacityFor(count, this.positions.count));
      this.line.geometry.dispose();
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', this.positions);
      this.line.geometry = geometry;
    }
    const array = this.positions.array as Float32Array;
    for (let i = 0; i < count; i++) point(i, array, 3 * i);
    this.positions.clearUpdateRanges();
    this.positions.addUpdateRange(0, 3 * count);
    this.positions.needsUpdate = true;
    this.line.geometry.setDrawRange(0, count);
  }

  /** Point i as last set (for markers along the line). */
  point(i: number, out: THREE.Vector3): THREE.Vector3 {
    return out.fromBufferAttribute(this.positions, i);
  }

  get count(): number {
    return this.line.geometry.drawRange.count;
  }

  private allocate(points: number): THREE.BufferAttribute {
    const attribute = new THREE.BufferAttribute(new Float32Array(3 * points), 3);
    attribute.setUsage(THREE.DynamicDrawUsage);
    return attribute;
  }
}

/**
 * A wide polyline (LineSegments2: screen-space width) of up to its capacity of points, whose
 * first `shown` segments are drawn (the path travelled so far).
 */
export class WidePolylineBuffer {
  readonly line: LineSegments2;
  private segments: THREE.InstancedInterleavedBuffer;
  private capacity = 0;
  private points = 0;

  constructor(material: LineMaterial) {
    this.segments = this.allocate(INITIAL_POINTS);
    this.line = new LineSegments2(this.geometryOf(this.segments), material);
    this.line.frustumCulled = false;
  }

  /** The line through `count` points, point i written by `point`; none shown yet. */
  set(count: number, point: PointSource): void {
    if (count > this.capacity) {
      this.segments = this.allocate(capacityFor(count, this.capacity));
      this.line.geometry.dispose();
      this.line.geometry = this.geometryOf(this.segments);
    }
    // Segment k runs from point k to point k + 1: each point is written twice.
    const array = this.segments.array as Float32Array;
    const p = [0, 0, 0];
    for (let i = 0; i < count; i++) {
      point(i, p, 0);
      if (i + 1 < count) array.set(p, 6 * i);
      if (i > 0) array.set(p, 6 * (i - 1) + 3);
    }
    this.points = count;
    this.segments.clearUpdateRanges();
    this.segments.addUpdateRange(0, 6 * Math.max(0, count - 1));
    this.segments.needsUpdate = true;
    this.show(0);
  }

  /** Draws the segments up to point `index`. */
  show(index: number): void {
    this.line.geometry.instanceCount = Math.max(0, Math.min(this.points - 1, index));
  }

  private allocate(points: number): THREE.InstancedInterleavedBuffer {
    this.capacity = points;
    const buffer = new THREE.InstancedInterleavedBuffer(new Float32Array(6 * points), 6, 1);
    buffer.setUsage(THREE.DynamicDrawUsage);
    return buffer;
  }

  private geometryOf(buffer: THREE.InstancedInterleavedBuffer): LineSegmentsGeometry {
    const geometry = new LineSegmentsGeometry();
    geometry.setAttribute('instanceStart', new THREE.InterleavedBufferAttribute(buffer, 3, 0));
    geometry.setAttribute('instanceEnd', new THREE.InterleavedBufferAttribute(buffer, 3, 3));
    geometry.instanceCount = 0;
    return geometry;
  }
}

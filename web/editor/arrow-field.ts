// The 500 arrows of one hedgehog as a single instanced mesh (shaft + head): each instance
// sits at its sample direction on the unit sphere, long and coloured by its magnitude. Both
// hedgehogs draw the same arrow geometry and material (one GPU copy, one program).
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { rampColour } from './colour-scale.js';

/** Scene length of the arrow whose magnitude equals the panel's scale. */
export const FULL_ARROW_LENGTH = 0.42;

const SELECTED = new THREE.Color('#ff6a3d');
const HOVERED = new THREE.Color('#ffffff');

let shared: { geometry: THREE.BufferGeometry; material: THREE.Material } | null = null;

function sharedArrow(): { geometry: THREE.BufferGeometry; material: THREE.Material } {
  shared ??= {
    geometry: arrowGeometry(),
    material: new THREE.MeshLambertMaterial({ color: 0xffffff }),
  };
  return shared;
}

function arrowGeometry(): THREE.BufferGeometry {
  // A unit arrow along +y from the origin: shaft to 0.74, head to 1.
  const shaft = new THREE.CylinderGeometry(0.009, 0.009, 0.74, 6, 1, true);
  shaft.translate(0, 0.37, 0);
  const head = new THREE.ConeGeometry(0.03, 0.26, 8, 1, false);
  head.translate(0, 0.87, 0);
  const merged = mergeGeometries([shaft, head]);
  shaft.dispose();
  head.dispose();
  return merged;
}

export class ArrowField {
  readonly mesh: THREE.InstancedMesh;
  private count = 0;
  private directions: Float64Array = new Float64Array(0);
  private readonly matrix = new THREE.Matrix4();
  private readonly colour = new THREE.Color();
  private readonly up = new THREE.Vector3(0, 1, 0);
  private readonly q = new THREE.Quaternion();
  private readonly v = new THREE.Vector3();
  private readonly base = new THREE.Vector3();
  private readonly s = new THREE.Vector3();

  /** Room for `capacity` arrows (the instance buffers are allocated once, at that size). */
  constructor(readonly capacity: number) {
    const { geometry, material } = sharedArrow();
    this.mesh = new THREE.InstancedMesh(geometry, material, capacity);
    this.mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    this.mesh.frustumCulled = false;
    for (let i = 0; i < capacity; i++) this.mesh.setColorAt(i, this.colour.set(0));
    this.mesh.instanceColor?.setUsage(THREE.DynamicDrawUsage);
    this.mesh.count = 0;
  }

  /** New sample directions (at most `capacity`): the arrows are placed by the next update. */
  setDirections(directions: Float64Array): void {
    this.directions = directions;
    this.count = Math.min(this.capacity, directions.length / 3);
    this.mesh.count = this.count;
  }

  /**
   * Places every arrow: `arrows` M × 3, `scale` the magnitude drawn FULL_ARROW_LENGTH long;
   * `tint(i)` in [0, 1] blends arrow i toward the selection colour, `hover(i)` toward white.
   */
  update(
    arrows: Float64Array,
    scale: number,
    tint: (i: number) => number,
    hover: (i: number) => number,
  ): void {
    const k = scale > 0 ? FULL_ARROW_LENGTH / scale : 0;
    for (let i = 0; i < this.count; i++) {
      const d = this.directions;
      this.base.set(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
      this.v.set(arrows[3 * i], arrows[3 * i + 1], arrows[3 * i + 2]);
      const magnitude = this.v.length();
      const length = magnitude * k;
      if (length > 1e-9) this.q.setFromUnitVectors(this.up, this.v.divideScalar(magnitude));
      else this.q.identity();
      // Short arrows get thinner too, so that a near-zero arrow reads as a dot.
      const width = Math.min(1, Math.max(0.35, length / 0.25));
      this.s.set(width, length, width);
      this.matrix.compose(this.base, this.q, this.s);
      this.mesh.setMatrixAt(i, this.matrix);
      rampColour(scale > 0 ? magnitude / scale : 0, this.colour);
      const t = tint(i);
      if (t > 0) this.colour.lerp(SELECTED, 0.35 + 0.65 * t);
      const h = hover(i);
      if (h > 0) this.colour.lerp(HOVERED, 0.5 * h);
      this.mesh.setColorAt(i, this.colour);
    }
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
  }

  /** Frees the instance buffers (the shared arrow geometry and material stay). */
  dispose(): void {
    this.mesh.dispose();
  }
}

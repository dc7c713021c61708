// The sphere under the arrows, optionally coloured by one component (x, y or z) of the field
// as in the paper's Figure 4: blue negative, dark zero, red positive, interpolated from the
// nearest samples.
import * as THREE from 'three';

export type Component = 'none' | 'x' | 'y' | 'z';

/** Samples blended into each vertex of the sphere. */
const NEIGHBOURS = 6;

const NEGATIVE = new THREE.Color('#3d7cff');
const ZERO = new THREE.Color('#23262d');
const POSITIVE = new THREE.Color('#ff5a3d');

let sphere: THREE.SphereGeometry | null = null;

export class ComponentSphere {
  readonly mesh: THREE.Mesh;
  private readonly material: THREE.MeshBasicMaterial;
  private neighbours = new Int32Array(0);
  private weights = new Float32Array(0);
  private component: Component = 'none';
  private arrows: Float64Array = new Float64Array(0);
  /** Sample directions whose neighbours are not yet found (found when first coloured). */
  private pendingDirections: Float64Array | null = null;

  constructor() {
    // The sphere's positions, normals and triangles are one GPU copy for both hedgehogs; the
    // colours are each panel's.
    sphere ??= new THREE.SphereGeometry(0.995, 64, 32);
    const geometry = new THREE.BufferGeometry();
    geometry.setIndex(sphere.index);
    geometry.setAttribute('position', sphere.attributes.position);
    geometry.setAttribute('normal', sphere.attributes.normal);
    geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 0.995);
    const count = sphere.attributes.position.count;
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 3), 3));
    this.material = new THREE.MeshBasicMaterial({ transparent: true, depthWrite: false });
    this.mesh = new THREE.Mesh(geometry, this.material);
    this.show('none');
  }

  /**
   * New sample directions. Each vertex's nearest samples and their blending weights are found
   * when the sphere is first coloured by a component (a search over every sample for each of
   * its 2 145 vertices, ~30 ms, off the path of a design that is only drawn).
   */
  setDirections(directions: Float64Array): void {
    this.pendingDirections = directions;
    this.neighbours = new Int32Array(0);
    this.recolour();
  }

  private findNeighbours(directions: Float64Array): void {
    const position = this.mesh.geometry.attributes.position;
    const n = position.count;
    const m = directions.length / 3;
    this.neighbours = new Int32Array(n * NEIGHBOURS);
    this.weights = new Float32Array(n * NEIGHBOURS);
    const best = new Float64Array(NEIGHBOURS);
    const bestIndex = new Int32Array(NEIGHBOURS);
    for (let v = 0; v < n; v++) {
      const x = position.getX(v) / 0.995;
      const y = position.getY(v) / 0.995;
      const z = position.getZ(v) / 0.995;
      best.fill(Infinity);
      for (let i = 0; i < m; i++) {
        const dx = directions[3 * i] - x;
        const dy = directions[3 * i + 1] - y;
        const dz = directions[3 * i + 2] - z;
        const d = dx * dx + dy * dy + dz * dz;
        if (d >= best[NEIGHBOURS - 1]) continue;
        let k = NEIGHBOURS - 1;
        while (k > 0 && best[k - 1] > d) {
          best[k] = best[k - 1];
          bestIndex[k] = bestIndex[k - 1];
          k--;
        }
        best[k] = d;
        bestIndex[k] = i;
      }
      let sum = 0;
      for (let k = 0; k < NEIGHBOURS; k++) sum += 1 / (best[k] + 1e-4);
      for (let k = 0; k < NEIGHBOURS; k++) {
        this.neighbours[v * NEIGHBOURS + k] = bestIndex[k];
        this.weights[v * NEIGHBOURS + k] = 1 / (best[k] + 1e-4) / sum;
      }
    }
  }

  setArrows(arrows: Float64Array): void {
    this.arrows = arrows;
    this.recolour();
  }

  show(component: Component): void {
    this.component = component;
    const on = component !== 'none';
    this.material.vertexColors = on;
    this.material.color.set(on ? 0xffffff : 0x8fa3c0);
    this.material.opacity = on ? 0.92 : 0.07;
    this.material.needsUpdate = true;
    this.recolour();
  }

  get shown(): Component {
    return this.component;
  }

  private recolour(): void {
    if (this.component === 'none' || this.arrows.length === 0) return;
    if (this.pendingDirections) {
      this.findNeighbours(this.pendingDirections);
      this.pendingDirections = null;
    }
    if (this.neighbours.length === 0) return;
    const axis = { x: 0, y: 1, z: 2 }[this.component];
    let largest = 0;
    for (let i = axis; i < this.arrows.length; i += 3)
      largest = Math.max(largest, Math.abs(this.arrows[i]));
    const colours = this.mesh.geometry.attributes.color as THREE.BufferAttribute;
    const c = new THREE.Color();
    for (let v = 0; v < colours.count; v++) {
      let value = 0;
      for (let k = 0; k < NEIGHBOURS; k++) {
        value +=
          this.weights[v * NEIGHBOURS + k] *
          this.arrows[3 * this.neighbours[v * NEIGHBOURS + k] + axis];
      }
      const t = largest > 0 ? value / largest : 0;
      c.copy(ZERO).lerp(t < 0 ? NEGATIVE : POSITIVE, Math.min(1, Math.abs(t)));
      colours.setXYZ(v, c.r, c.g, c.b);
    }
    colours.needsUpdate = true;
  }
}

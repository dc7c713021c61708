// One WebGL view in a DOM container: its renderer, camera and scene, kept at the container's
// size, drawn on demand (markDirty) by the app's single animation loop.
import * as THREE from 'three';
import { softwareRendering } from './renderer-caps.js';

export class View {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  private dirty = true;
  private lastRender = -Infinity;
  /** Least time between two renders, ms: software rasterisers draw slowly. */
  readonly minInterval: number;
  private readonly resizer: ResizeObserver;

  constructor(
    readonly container: HTMLElement,
    options: { background: THREE.ColorRepresentation; fov?: number; shadows?: boolean },
  ) {
    const software = softwareRendering();
    this.minInterval = software ? 40 : 0;
    this.renderer = new THREE.WebGLRenderer({ antialias: !software });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    if (options.shadows) {
      this.renderer.shadowMap.enabled = true;
      this.renderer.shadowMap.type = THREE.PCFShadowMap;
    }
    this.scene.background = new THREE.Color(options.background);
    this.camera = new THREE.PerspectiveCamera(options.fov ?? 35, 1, 0.01, 200);
    this.renderer.domElement.classList.add('view-canvas');
    container.prepend(this.renderer.domElement);
    this.resizer = new ResizeObserver(() => this.resize());
    this.resizer.observe(container);
    this.resize();
  }

  markDirty(): void {
    this.dirty = true;
  }

  get software(): boolean {
    return this.minInterval > 0;
  }

  /** Draws if something changed since the last render (and not too soon); true when it drew. */
  renderIfDirty(now = performance.now()): boolean {
    if (!this.dirty || now - this.lastRender < this.minInterval) return false;
    this.dirty = false;
    this.lastRender = now;
    this.renderer.render(this.scene, this.camera);
    return true;
  }

  /** Draws now and counts the pixels that differ from the background (for tests). */
  pixelStats(): { width: number; height: number; drawn: number; colours: number } {
    this.renderer.render(this.scene, this.camera);
    const gl = this.renderer.getContext();
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const bg = pixels.slice(0, 3);
    let drawn = 0;
    const colours = new Set<number>();
    for (let i = 0; i < pixels.length; i += 4) {
      const d =
        Math.abs(pixels[i] - bg[0]) +
        Math.abs(pixels[i + 1] - bg[1]) +
        Math.abs(pixels[i + 2] - bg[2]);
      if (d > 24) drawn++;
      if (i % 64 === 0)
        colours.add((pixels[i] >> 3) | ((pixels[i + 1] >> 3) << 5) | ((pixels[i + 2] >> 3) << 10));
    }
    return { width, height, drawn, colours: colours.size };
  }

  /** The CSS-pixel position of a point of the scene in the container, and its depth. */
  toScreen(point: THREE.Vector3): { x: number; y: number; z: number } {
    const p = point.clone().project(this.camera);
    const { width, height } = this.size();
    return { x: ((p.x + 1) / 2) * width, y: ((1 - p.y) / 2) * height, z: p.z };
  }

  size(): { width: number; height: number } {
    return { width: this.container.clientWidth, height: this.container.clientHeight };
  }

  private resize(): void {
    const { width, height } = this.size();
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.renderer.domElement.style.width = `${width}px`;
    this.renderer.domElement.style.height = `${height}px`;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.markDirty();
  }

  dispose(): void {
    this.resizer.disconnect();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }
}

// One view of the editor: a DOM element, the scene and camera drawn in its rectangle of the
// stage's canvas, and an empty surface over that rectangle that takes the pointer (orbit
// controls) as the view's own canvas did. Drawn on demand (markDirty wakes the stage's loop).
import * as THREE from 'three';

export interface ViewOptions {
  background: THREE.ColorRepresentation;
  fov?: number;
}

/** A view's rectangle in CSS pixels of the window (the stage's canvas covers the window). */
export interface ViewRect {
  left: number;
  top: number;
  width: number;
  height: number;
}

export class View {
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  /** The element the orbit controls listen on: fills the view, under its overlays. */
  readonly surface: HTMLDivElement;
  /** Where the view was last placed on the canvas (the stage keeps it). */
  rect: ViewRect = { left: 0, top: 0, width: 0, height: 0 };
  /** When the stage last drew the view, ms. */
  lastRender = -Infinity;
  private dirty = true;

  constructor(
    readonly container: HTMLElement,
    options: ViewOptions,
    /** Called when the view needs a draw (the stage's loop wakes). */
    private readonly wake: () => void = () => undefined,
  ) {
    this.scene.background = new THREE.Color(options.background);
    this.camera = new THREE.PerspectiveCamera(options.fov ?? 35, 1, 0.01, 200);
    this.surface = document.createElement('div');
    this.surface.className = 'view-surface';
    container.prepend(this.surface);
  }

  markDirty(): void {
    this.dirty = true;
    this.wake();
  }

  get needsRender(): boolean {
    return this.dirty;
  }

  /** Called by the stage when it has drawn the view. */
  drawn(now: number): void {
    this.dirty = false;
    this.lastRender = now;
  }

  /** Moves the view to `rect` (the stage, when the layout changed): the camera's aspect follows. */
  place(rect: ViewRect): void {
    this.rect = rect;
    if (rect.width > 0 && rect.height > 0) {
      this.camera.aspect = rect.width / rect.height;
      this.camera.updateProjectionMatrix();
    }
    this.markDirty();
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
}

// The editor's one WebGL renderer: a canvas over the whole window, behind the panels, in
// which each view is drawn into its element's rectangle with a scissored viewport (three.js's
// "multiple elements" pattern). One context: the views share its shader programs, and the
// buffers of any geometry they have in common. One animation loop: each frame advances what
// moves (the playbacks: `animate`) and draws the views that changed; it sleeps when nothing
// moves and no view waits for a draw, and wakes on a view's markDirty, a resize of the window
// or of a view's element, a scroll, or `wake()`.
import * as THREE from 'three';
import type { ViewOptions, ViewRect } from './view.js';
import { View } from './view.js';

/** The page's colour around the views (style.css --bg), where the canvas shows between them. */
const GAP_COLOUR = new THREE.Color('#111317');
/** Least time between two draws of one view in software WebGL, ms (it rasterises slowly). */
const SOFTWARE_MIN_INTERVAL_MS = 40;

/** Pixel counts of one view's rectangle (for the tests: pixels, not just the DOM). */
export interface PixelStats {
  width: number;
  height: number;
  drawn: number;
  colours: number;
}

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  /** A software rasteriser (SwiftShader, llvmpipe): cheaper settings keep the page responsive. */
  readonly software: boolean;
  private readonly views: View[] = [];
  private readonly minInterval: number;
  /** The canvas's size or the views' places changed: clear it all and draw every view. */
  private layoutChanged = true;
  private readonly scratch = new THREE.Color();
  private readonly pixel = new Uint8Array(4);
  /** The canvas's size in CSS pixels (the window's). */
  private readonly size = new THREE.Vector2();
  /** The shader compilation under way (compile()), if any. */
  private compiling: Promise<void> | null = null;
  /** Called each frame with the seconds since the last (at most 0.1); true: still moving. */
  private readonly tickers: ((seconds: number) => boolean)[] = [];
  /** Called after each frame's draws with the views drawn. */
  private readonly drawnListeners: ((drawn: Set<View>) => void)[] = [];
  /** Views are drawn once the page has something to show (startDrawing). */
  private drawing = false;
  /** A frame is requested; the time of the last frame of this waking (0: none yet). */
  private scheduled = false;
  private lastFrame = 0;
  private readonly resized = new ResizeObserver(() => {
    this.layoutChanged = true;
    this.wake();
  });

  constructor() {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'stage-canvas';
    this.canvas.setAttribute('aria-hidden', 'true');
    document.body.prepend(this.canvas);
    // The drawing buffer is kept between frames: a frame draws only the views that changed.
    this.renderer = new THREE.WebGLRenderer({
      canvas: this.canvas,
      antialias: true,
      preserveDrawingBuffer: true,
      powerPreference: 'high-performance',
    });
    this.software = isSoftware(this.renderer.getContext());
    this.minInterval = this.software ? SOFTWARE_MIN_INTERVAL_MS : 0;
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.setScissorTest(true);
    // A view moves with the window's size, and with any scrolling of the page or a panel.
    const moved = () => {
      this.layoutChanged = true;
      this.wake();
    };
    window.addEventListener('resize', moved);
    window.addEventListener('scroll', moved, { capture: true, passive: true });
    this.fitCanvas();
  }

  /** A new view drawn in `container`'s rectangle. */
  createView(container: HTMLElement, options: ViewOptions): View {
    const view = new View(container, options, () => this.wake());
    this.views.push(view);
    this.resized.observe(container);
    return view;
  }

  /** `tick` runs every frame with the seconds since the last; it returns whether it moves. */
  animate(tick: (seconds: number) => boolean): void {
    this.tickers.push(tick);
    this.wake();
  }

  /** `listener` hears the views drawn by each frame. */
  onDrawn(listener: (drawn: Set<View>) => void): void {
    this.drawnListeners.push(listener);
  }

  /** The views are drawn from now on (the editor: once its first design is there). */
  startDrawing(): void {
    this.drawing = true;
    this.wake();
  }

  /** Whether the loop sleeps (no frame asked for). */
  get asleep(): boolean {
    return !this.scheduled;
  }

  /** Asks for a frame (the loop runs until nothing moves and no view waits). */
  wake(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame((time) => this.frame(time));
  }

  private frame(time: number): void {
    this.scheduled = false;
    const seconds = this.lastFrame ? Math.min(0.1, (time - this.lastFrame) / 1000) : 0;
    this.lastFrame = time;
    let moving = false;
    for (const tick of this.tickers) moving = tick(seconds) || moving;
    if (this.drawing) {
      const drawn = this.render();
      for (const listener of this.drawnListeners) listener(drawn);
    }
    const waiting =
      this.drawing &&
      (this.compiling !== null ||
        this.layoutChanged ||
        this.views.some((v) => v.needsRender && v.rect.width > 0 && v.rect.height > 0));
    if (moving || waiting) this.wake();
    else if (!this.scheduled) this.lastFrame = 0; // asleep: the next waking starts afresh
  }

  /**
   * Compiles every view's shader programs, started while the worker boots so that the first
   * frame finds them ready. With KHR_parallel_shader_compile the promise waits for them
   * without blocking; without it (SwiftShader) the compile and link calls are only issued,
   * and the GPU process works through them while the page waits for the core.
   */
  compile(): Promise<void> {
    const parallel = this.renderer.extensions.has('KHR_parallel_shader_compile');
    const compiling = Promise.all(
      this.views.map((view) =>
        parallel
          ? this.renderer.compileAsync(view.scene, view.camera)
          : this.renderer.compile(view.scene, view.camera),
      ),
    ).then(() => {
      if (this.compiling === compiling) this.compiling = null;
    });
    this.compiling = compiling;
    return compiling;
  }

  /**
   * Draws the views that changed (each at most once per minInterval); returns those drawn.
   * Nothing is drawn while shaders compile: a draw would wait for them, blocking the page.
   */
  render(now = performance.now()): Set<View> {
    if (this.compiling) return new Set();
    this.fitCanvas();
    for (const view of this.views) {
      const rect = rectOf(view.container);
      if (!sameRect(rect, view.rect)) {
        view.place(rect);
        this.layoutChanged = true;
      }
    }
    const all = this.layoutChanged;
    if (all) this.clearAll();
    this.layoutChanged = false;
    const drawn = new Set<View>();
    for (const view of this.views) {
      if (!all && (!view.needsRender || now - view.lastRender < this.minInterval)) continue;
      if (this.draw(view)) {
        view.drawn(now);
        drawn.add(view);
      }
    }
    return drawn;
  }

  /** Draws `view` now and waits for the GPU to finish it (one pixel read back): a bench's frame. */
  drawFinished(view: View): void {
    this.draw(view);
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
  }

  /** Draws `view` now and counts the pixels of its rectangle that differ from its background. */
  pixelStats(view: View): PixelStats {
    view.place(rectOf(view.container));
    this.draw(view);
    const gl = this.renderer.getContext();
    const { x, y, width, height } = this.deviceRect(view.rect);
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(x, y, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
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

  private draw(view: View): boolean {
    const r = view.rect;
    if (r.width <= 0 || r.height <= 0) return false;
    const bottom = this.size.y - (r.top + r.height);
    this.renderer.setViewport(r.left, bottom, r.width, r.height);
    this.renderer.setScissor(r.left, bottom, r.width, r.height);
    this.renderer.render(view.scene, view.camera);
    return true;
  }

  private clearAll(): void {
    this.renderer.setScissor(0, 0, this.size.x, this.size.y);
    this.renderer.getClearColor(this.scratch);
    const alpha = this.renderer.getClearAlpha();
    this.renderer.setClearColor(GAP_COLOUR, 1);
    this.renderer.clear();
    this.renderer.setClearColor(this.scratch, alpha);
  }

  /** Keeps the drawing buffer at the window's size and pixel ratio (a resize clears it). */
  private fitCanvas(): void {
    const ratio = Math.min(2, window.devicePixelRatio || 1);
    const width = window.innerWidth;
    const height = window.innerHeight;
    const size = this.size;
    if (this.renderer.getPixelRatio() === ratio && size.x === width && size.y === height) return;
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(width, height, false);
    size.set(width, height);
    this.layoutChanged = true;
  }

  /** A CSS-pixel rectangle of the window in drawing-buffer pixels, origin at the bottom. */
  private deviceRect(r: ViewRect): { x: number; y: number; width: number; height: number } {
    const ratio = this.renderer.getPixelRatio();
    const bottom = this.size.y - (r.top + r.height);
    return {
      x: Math.round(r.left * ratio),
      y: Math.round(bottom * ratio),
      width: Math.round(r.width * ratio),
      height: Math.round(r.height * ratio),
    };
  }
}

function rectOf(element: HTMLElement): ViewRect {
  const r = element.getBoundingClientRect();
  return { left: r.left, top: r.top, width: r.width, height: r.height };
}

function sameRect(a: ViewRect, b: ViewRect): boolean {
  return a.left === b.left && a.top === b.top && a.width === b.width && a.height === b.height;
}

/** Whether the context rasterises in software (its unmasked renderer's name says so). */
function isSoftware(gl: WebGLRenderingContext | WebGL2RenderingContext): boolean {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  return /swiftshader|llvmpipe|software|softpipe/i.test(name);
}

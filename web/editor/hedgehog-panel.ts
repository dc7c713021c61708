// One hedgehog panel (force or torque): the arrows around the translucent body, an orbit
// camera, the brush circle, selection painting and tool strokes turned into edit entries.
// Drawn by the stage's one renderer in the panel's rectangle.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { FRAME_STRIDE } from '../design/trajectory.js';
import type { FieldEdit, FieldName, HistoryEntry } from '../design/types.js';
import { DEFAULTS } from '../design/defaults.js';
import type { BodyShape } from '../render/body-geometry.js';
import { PolylineBuffer } from '../render/line-buffers.js';
import type { Stage } from '../render/stage.js';
import type { View } from '../render/view.js';
import { ArrowField } from './arrow-field.js';
import type { ScreenPoint } from './brush.js';
import {
  brushFootprint,
  MAX_BRUSH_RADIUS,
  MIN_BRUSH_RADIUS,
  nearestOnSphere,
  pickSphere,
} from './brush.js';
import { formatMagnitude, rampGradientCss } from './colour-scale.js';
import type { Component } from './component-sphere.js';
import { ComponentSphere } from './component-sphere.js';
import type { WeightedIndices } from './selection.js';
import { Selection } from './selection.js';
import type { StrokeContext, Tool } from './tools.js';

/** Where a panel sends the edits of its strokes. */
export interface StrokeSink {
  preview(entry: HistoryEntry): void;
  commit(entry: HistoryEntry): void;
  cancel(): void;
}

/** Settings shared by both panels and owned by the app. */
export interface PanelSettings {
  tool(): Tool;
  lambda(): number;
  brushRadius: number;
  onBrushRadius(radius: number): void;
  /** The sample mirroring sample i where the mirror option is on, else −1. */
  mirrorOf(i: number): number;
}

export interface PanelOptions {
  field: FieldName;
  title: string;
  unit: string;
  container: HTMLElement;
  stage: Stage;
  sink: StrokeSink;
  settings: PanelSettings;
}

type Stroke =
  | { kind: 'paint'; add: boolean; pointerId: number }
  | { kind: 'edit'; pointerId: number; context: StrokeContext; tool: Tool; moved: boolean };

/** Size of the body inside the unit sphere of sample directions. */
const BODY_RADIUS_IN_PANEL = 0.6;

export class HedgehogPanel {
  readonly field: FieldName;
  readonly view: View;
  readonly selection = new Selection();
  private readonly controls: OrbitControls;
  private readonly sink: StrokeSink;
  private readonly settings: PanelSettings;
  private readonly unit: string;
  private readonly circle: HTMLDivElement;
  private readonly legendMax: HTMLSpanElement;
  private readonly hint: HTMLDivElement;
  private arrowField: ArrowField;
  private readonly body: THREE.Mesh;
  private readonly noBody = new THREE.BufferGeometry();
  private directions: Float64Array = new Float64Array(0);
  private arrows: Float64Array = new Float64Array(0);
  private scale = 1;
  private hover: WeightedIndices = { indices: [], weights: [] };
  private hoverWeights = new Float32Array(0);
  private strokeWeights: Float32Array | null = null;
  private cursor: ScreenPoint | null = null;
  private stroke: Stroke | null = null;
  private readonly windPath: PolylineBuffer;
  private readonly sphere = new ComponentSphere();
  private readonly windMarker: THREE.Mesh;
  private lastMarkerMove = -Infinity;

  constructor(options: PanelOptions) {
    this.field = options.field;
    this.sink = options.sink;
    this.settings = options.settings;
    this.unit = options.unit;
    const container = options.container;
    container.classList.add('hedgehog-view');
    this.view = options.stage.createView(container, { background: '#1b1e24' });

    const camera = this.view.camera;
    camera.position.set(2.3, 1.7, 3.0).setLength(5.6);
    this.view.scene.add(camera);
    const light = new THREE.DirectionalLight(0xffffff, 2.2);
    light.position.set(1, 2, 3);
    camera.add(light);
    this.view.scene.add(new THREE.AmbientLight(0xffffff, 0.9));

    this.view.scene.add(this.sphere.mesh);
    const axes = new THREE.AxesHelper(1.35);
    (axes.material as THREE.Material).transparent = true;
    (axes.material as THREE.Material).opacity = 0.6;
    this.view.scene.add(axes);

    this.windPath = new PolylineBuffer(
      new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.8 }),
    );
    this.windMarker = new THREE.Mesh(
      new THREE.SphereGeometry(0.045, 16, 8),
      new THREE.MeshBasicMaterial({ color: 0xff3df2 }),
    );
    this.windMarker.visible = false;
    this.view.scene.add(this.windPath.line, this.windMarker);

    // Everything a design shows is in the scene from the start (empty until one loads), so
    // that the stage can compile the panel's shaders while the core worker starts.
    this.arrowField = new ArrowField(DEFAULTS.samples);
    this.view.scene.add(this.arrowField.mesh);
    this.body = new THREE.Mesh(
      this.noBody,
      new THREE.MeshLambertMaterial({
        color: 0xd9a25b,
        transparent: true,
        opacity: 0.45,
        side: THREE.DoubleSide,
        depthWrite: false,
      }),
    );
    this.body.renderOrder = -1;
    this.body.visible = false;
    this.view.scene.add(this.body);

    this.controls = new OrbitControls(camera, this.view.surface);
    this.controls.enablePan = false;
    this.controls.minDistance = 2;
    this.controls.maxDistance = 12;
    this.controls.mouseButtons = {
      LEFT: THREE.MOUSE.ROTATE,
      MIDDLE: THREE.MOUSE.DOLLY,
      RIGHT: THREE.MOUSE.ROTATE,
    };
    this.controls.addEventListener('change', () => {
      this.refreshHover();
      this.view.markDirty();
    });

    // Overlays: title, legend, brush circle, hint.
    const title = document.createElement('div');
    title.className = 'panel-title';
    title.innerHTML = options.title;
    const legend = document.createElement('div');
    legend.className = 'legend';
    legend.title = `Arrow colour and length show |c| in ${options.unit}; the scale is fixed per preset`;
    legend.innerHTML = `<span class="legend-label">|c|</span><span class="legend-bar"></span>`;
    (legend.querySelector('.legend-bar') as HTMLElement).style.background = rampGradientCss();
    const zero = document.createElement('span');
    zero.className = 'legend-min';
    zero.textContent = '0';
    this.legendMax = document.createElement('span');
    this.legendMax.className = 'legend-max';
    legend.append(zero, this.legendMax);
    this.circle = document.createElement('div');
    this.circle.className = 'brush-circle';
    this.hint = document.createElement('div');
    this.hint.className = 'panel-hint';
    this.hint.textContent =
      'drag on arrows: edit · shift: select · ctrl: deselect · drag outside: orbit';
    const components = document.createElement('select');
    components.className = 'component-select';
    components.title =
      "Colour the sphere by one component of the field (blue negative, red positive), as the paper's Figure 4";
    for (const [value, label] of [
      ['none', 'sphere: plain'],
      ['x', 'sphere: x component'],
      ['y', 'sphere: y component'],
      ['z', 'sphere: z component'],
    ]) {
      components.add(new Option(label, value));
    }
    components.addEventListener('change', () => {
      this.sphere.show(components.value as Component);
      this.view.markDirty();
    });
    components.addEventListener('keydown', (e) => e.stopPropagation());
    container.append(title, legend, components, this.circle, this.hint);

    container.addEventListener('pointerdown', (e) => this.onPointerDown(e), { capture: true });
    container.addEventListener('pointermove', (e) => this.onPointerMove(e));
    container.addEventListener('pointerup', (e) => this.onPointerUp(e));
    container.addEventListener('pointercancel', () => this.cancelStroke());
    container.addEventListener('pointerleave', () => {
      if (this.stroke) return;
      this.cursor = null;
      this.refreshHover();
    });
    container.addEventListener('wheel', (e) => this.onWheel(e), { capture: true, passive: false });
    container.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  /** A new design: its sample directions, its body (shared with the other views), the arrow scale. */
  load(directions: Float64Array, body: BodyShape | null, scale: number): void {
    this.cancelStroke();
    this.selection.clear();
    this.directions = directions;
    this.hoverWeights = new Float32Array(directions.length / 3);
    if (directions.length / 3 > this.arrowField.capacity) {
      this.view.scene.remove(this.arrowField.mesh);
      this.arrowField.dispose();
      this.arrowField = new ArrowField(directions.length / 3);
      this.view.scene.add(this.arrowField.mesh);
    }
    this.arrowField.setDirections(directions);
    this.sphere.setDirections(directions);
    this.body.geometry = body?.geometry ?? this.noBody;
    this.body.visible = body !== null;
    this.body.scale.setScalar(body ? BODY_RADIUS_IN_PANEL / body.radius : 1);
    this.scale = scale > 0 ? scale : 1;
    this.legendMax.textContent = formatMagnitude(this.scale, this.unit);
    this.arrows = new Float64Array(directions.length);
    this.setWindPath(new Float64Array(0), 0);
  }

  setArrows(arrows: Float64Array): void {
    if (sameValues(arrows, this.arrows)) return;
    this.arrows = arrows;
    this.sphere.setArrows(arrows);
    this.redrawArrows();
  }

  get currentArrows(): Float64Array {
    return this.arrows;
  }

  /** The path of the wind direction d over the fall (frames as packed, d at 14..16). */
  setWindPath(frames: Float64Array, frameCount: number): void {
    this.windPath.set(frameCount, (i, out, at) => {
      const o = i * FRAME_STRIDE + 14;
      const n = Math.hypot(frames[o], frames[o + 1], frames[o + 2]) || 1;
      for (let k = 0; k < 3; k++) out[at + k] = frames[o + k] / n;
    });
    this.view.markDirty();
  }

  /** Moves the playhead marker to frame `index` of the wind path (at most 10 times a second). */
  setPlayhead(index: number, now = performance.now()): void {
    if (now - this.lastMarkerMove < 100 && this.windMarker.visible) return;
    this.lastMarkerMove = now;
    const n = this.windPath.count;
    this.windMarker.visible = n > 0;
    if (n === 0) return;
    this.windPath.point(Math.max(0, Math.min(n - 1, index)), this.windMarker.position);
    this.view.markDirty();
  }

  setBrushRadius(radius: number): void {
    this.settings.brushRadius = radius;
    this.refreshHover();
  }

  clearSelection(): void {
    this.selection.clear();
    this.redrawArrows();
  }

  /** Gives up a stroke under way (Escape, pointer cancel, a new design). */
  cancelStroke(): void {
    const stroke = this.stroke;
    this.stroke = null;
    this.strokeWeights = null;
    if (stroke?.kind === 'edit' && stroke.moved) this.sink.cancel();
    this.redrawArrows();
  }

  get stroking(): boolean {
    return this.stroke !== null;
  }

  /** The page position of sample `index`'s base, and whether it faces the camera. */
  screenOf(index: number): { x: number; y: number; front: boolean } {
    const d = this.directions;
    const p = new THREE.Vector3(d[3 * index], d[3 * index + 1], d[3 * index + 2]);
    const eye = this.view.camera.getWorldPosition(new THREE.Vector3());
    const front = eye.dot(p) - p.lengthSq() > 0;
    const s = this.view.toScreen(p);
    const rect = this.view.container.getBoundingClientRect();
    return { x: rect.left + s.x, y: rect.top + s.y, front };
  }

  footprintAt(point: ScreenPoint): WeightedIndices {
    const { width, height } = this.view.size();
    return brushFootprint(
      this.directions,
      this.view.camera,
      width,
      height,
      point,
      this.settings.brushRadius,
    );
  }

  private local(e: PointerEvent | WheelEvent): ScreenPoint {
    const rect = this.view.container.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  }

  private ndc(point: ScreenPoint): THREE.Vector2 {
    const { width, height } = this.view.size();
    return new THREE.Vector2((point.x / width) * 2 - 1, 1 - (point.y / height) * 2);
  }

  private onPointerDown(e: PointerEvent): void {
    if (e.button !== 0 || this.directions.length === 0 || this.stroke) return;
    const point = this.local(e);
    const footprint = this.footprintAt(point);
    const onSphere = pickSphere(this.view.camera, this.ndc(point), 1.05) !== null;
    if (!onSphere && footprint.indices.length === 0) return; // the orbit camera takes it
    e.stopPropagation();
    e.preventDefault();
    try {
      this.view.container.setPointerCapture(e.pointerId);
    } catch {
      // A synthetic or already released pointer cannot be captured; the stroke goes on.
    }
    this.cursor = point;
    if (e.shiftKey || e.ctrlKey || e.metaKey) {
      this.stroke = {
        kind: 'paint',
        add: e.shiftKey && !(e.ctrlKey || e.metaKey),
        pointerId: e.pointerId,
      };
      this.paint(footprint);
      return;
    }
    const targets = this.selection.size > 0 ? this.selection.toEntry() : footprint;
    if (targets.indices.length === 0) return;
    this.strokeWeights = new Float32Array(this.directions.length / 3);
    targets.indices.forEach(
      (i, k) => ((this.strokeWeights as Float32Array)[i] = targets.weights[k]),
    );
    this.addMirrorImages(this.strokeWeights);
    const tool = this.settings.tool();
    const context: StrokeContext = {
      field: this.field,
      targets,
      start: point,
      cameraQuaternion: this.view.camera.quaternion.clone(),
      meanMagnitude: this.meanMagnitude(targets),
      directionAt: (p) => nearestOnSphere(this.view.camera, this.ndc(p)).normalize(),
    };
    this.stroke = { kind: 'edit', pointerId: e.pointerId, context, tool, moved: false };
    if (tool.clickEdits) this.sendPreview(point);
    this.redrawArrows();
  }

  private onPointerMove(e: PointerEvent): void {
    const point = this.local(e);
    this.cursor = point;
    const stroke = this.stroke;
    if (!stroke) {
      this.refreshHover();
      return;
    }
    if (e.pointerId !== stroke.pointerId) return;
    this.placeCircle();
    if (stroke.kind === 'paint') {
      this.paint(this.footprintAt(point));
      return;
    }
    this.sendPreview(point);
  }

  private onPointerUp(e: PointerEvent): void {
    const stroke = this.stroke;
    if (!stroke || e.pointerId !== stroke.pointerId) return;
    this.stroke = null;
    this.strokeWeights = null;
    if (stroke.kind === 'edit') {
      const entry = this.entryFor(stroke, this.local(e));
      if (entry) this.sink.commit(entry);
      else if (stroke.moved) this.sink.cancel();
    }
    this.refreshHover();
  }

  private sendPreview(point: ScreenPoint): void {
    const stroke = this.stroke;
    if (stroke?.kind !== 'edit') return;
    const entry = this.entryFor(stroke, point);
    if (!entry) return;
    stroke.moved = true;
    this.sink.preview(entry);
  }

  private entryFor(
    stroke: Extract<Stroke, { kind: 'edit' }>,
    point: ScreenPoint,
  ): FieldEdit | null {
    const params = stroke.tool.params(stroke.context, point);
    if (!params) return null;
    const { indices, weights } = stroke.context.targets;
    const entry: FieldEdit = {
      field: this.field,
      ...params,
      indices,
      lambda: this.settings.lambda(),
    };
    if (weights.some((w) => w !== 1)) entry.weights = weights;
    return entry;
  }

  private paint(footprint: WeightedIndices): void {
    const stroke = this.stroke;
    if (stroke?.kind !== 'paint') return;
    if (stroke.add) this.selection.add(footprint);
    else this.selection.remove(footprint);
    this.redrawArrows();
  }

  private onWheel(e: WheelEvent): void {
    if (e.altKey) return; // alt + wheel: the orbit camera zooms
    e.preventDefault();
    e.stopPropagation();
    const r = this.settings.brushRadius * Math.exp(-e.deltaY * 0.0015);
    this.settings.onBrushRadius(Math.max(MIN_BRUSH_RADIUS, Math.min(MAX_BRUSH_RADIUS, r)));
  }

  private meanMagnitude(targets: WeightedIndices): number {
    let sum = 0;
    let weight = 0;
    targets.indices.forEach((i, k) => {
      const a = this.arrows;
      sum += targets.weights[k] * Math.hypot(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
      weight += targets.weights[k];
    });
    return weight > 0 ? sum / weight : 0;
  }

  private refreshHover(): void {
    this.hoverWeights.fill(0);
    if (this.cursor && this.directions.length > 0 && !this.stroke) {
      this.hover = this.footprintAt(this.cursor);
      this.hover.indices.forEach((i, k) => (this.hoverWeights[i] = this.hover.weights[k]));
      this.addMirrorImages(this.hoverWeights);
    } else if (!this.stroke) {
      this.hover = { indices: [], weights: [] };
    }
    this.placeCircle();
    this.redrawArrows();
  }

  /** Redraws the highlights (after the mirror option changed). */
  refresh(): void {
    this.refreshHover();
  }

  /** Highlights the mirror images of the highlighted arrows too (the mirror option). */
  private addMirrorImages(weights: Float32Array): void {
    const images: [number, number][] = [];
    weights.forEach((w, i) => {
      const j = w > 0 ? this.settings.mirrorOf(i) : -1;
      if (j >= 0 && weights[j] === 0) images.push([j, w]);
    });
    for (const [j, w] of images) weights[j] = Math.max(weights[j], w);
  }

  private placeCircle(): void {
    const r = this.settings.brushRadius;
    const style = this.circle.style;
    if (!this.cursor) {
      style.display = 'none';
      return;
    }
    style.display = 'block';
    style.width = style.height = `${2 * r}px`;
    style.transform = `translate(${this.cursor.x - r}px, ${this.cursor.y - r}px)`;
  }

  private redrawArrows(): void {
    if (this.directions.length === 0 || this.arrows.length !== this.directions.length) return;
    const stroke = this.strokeWeights;
    this.arrowField.update(
      this.arrows,
      this.scale,
      stroke ? (i) => stroke[i] : (i) => this.selection.weightOf(i),
      stroke ? () => 0 : (i) => this.hoverWeights[i],
    );
    this.view.markDirty();
  }
}

function sameValues(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

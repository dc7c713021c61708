// The editor's scene (issue 9, "a scene mode"): one owner of the scene file the editor shows,
// with its own undo history. The state is a scene file of formats.md ("Scene file") whose
// designs are inline (each a design file with its history), so that what is saved, linked,
// autosaved and simulated is the same value. Every change is checked by the scene reader
// (validate.ts, key paths in the message) before it is taken: a refused change throws and
// leaves the scene as it was. A drag is previewed (not kept) and committed once: one step.
import type { Design, Vec3 } from '../design/types.js';
import type { Emitter, Variation } from './scene.js';
import { parseScene } from './validate.js';

/** One design of the editor's scene: a design file (with its history) and its weight. */
export interface SceneFileDesign {
  design: Design;
  weight: number;
  material?: 'thin' | 'solid';
}

/** The scene file the editor edits (formats.md), its designs inline. */
export interface SceneFile {
  format: 'hedgehog-scene';
  version: 1;
  name: string;
  designs: SceneFileDesign[];
  emitter: Emitter;
  count: number;
  release: [number, number];
  seed: number;
  variation: Variation;
  air: {
    density: number;
    wind: Vec3;
    gust: { seed: number; intensity: [number, number]; band: [number, number] };
  };
  ground: number;
  duration: number;
  fps: number;
}

/** A new scene's settings: a yard-sized box 3 m up, a light breeze with gusts. */
export function defaultSceneFile(designs: SceneFileDesign[] = []): SceneFile {
  return {
    format: 'hedgehog-scene',
    version: 1,
    name: 'scene',
    designs,
    emitter: { shape: 'box', center: [0, 3, 0], size: [2, 0.5, 2] },
    count: 40,
    release: [0, 3],
    seed: 1,
    variation: { tilt: 30, yaw: 180, spin: 1, throw: 0.2, size: 0.15 },
    air: {
      density: 1.225,
      wind: [1, 0, 0],
      gust: { seed: 1, intensity: [0.5, 0.2], band: [0.05, 2] },
    },
    ground: 0,
    duration: 8,
    fps: 30,
  };
}

interface Step {
  label: string;
  file: SceneFile;
}

/** Most undo steps kept (the oldest are dropped; designs are shared between steps). */
const MAX_STEPS = 200;

export class SceneDocument {
  private steps: Step[];
  private cursor = 0;
  private previewFile: SceneFile | null = null;
  private readonly listeners: ((file: SceneFile, committed: boolean) => void)[] = [];

  constructor(initial: SceneFile = defaultSceneFile()) {
    checkSettings(initial);
    this.steps = [{ label: 'new scene', file: initial }];
  }

  /** The scene shown: the preview of a drag under way, else the state at the cursor. */
  get file(): SceneFile {
    return this.previewFile ?? this.steps[this.cursor].file;
  }

  /** The committed state at the cursor. */
  get committed(): SceneFile {
    return this.steps[this.cursor].file;
  }

  /** The steps' labels (0: the starting scene) and the cursor. */
  history(): { labels: string[]; cursor: number } {
    return { labels: this.steps.map((s) => s.label), cursor: this.cursor };
  }

  get canUndo(): boolean {
    return this.cursor > 0;
  }

  get canRedo(): boolean {
    return this.cursor < this.steps.length - 1;
  }

  /**
   * A change (`next` makes the new file from the current, without changing it): checked, then
   * kept as one undo step, or with `preview` shown only (a drag under way). Throws the
   * reader's InputError for a bad value; the scene stays as it was.
   */
  change(label: string, next: (file: SceneFile) => SceneFile, preview = false): void {
    const file = next(this.committed);
    checkSettings(file);
    if (preview) {
      this.previewFile = file;
      this.emit(false);
      return;
    }
    this.previewFile = null;
    this.steps = this.steps.slice(0, this.cursor + 1);
    this.steps.push({ label, file });
    if (this.steps.length > MAX_STEPS) this.steps.shift();
    this.cursor = this.steps.length - 1;
    this.emit(true);
  }

  /** Drops a preview (a drag cancelled). */
  cancelPreview(): void {
    if (!this.previewFile) return;
    this.previewFile = null;
    this.emit(false);
  }

  /** Replaces the scene by another (a file, a link) as one undo step; checked first. */
  replace(label: string, file: SceneFile): void {
    this.change(label, () => file);
  }

  undo(): boolean {
    if (!this.canUndo) return false;
    this.previewFile = null;
    this.cursor -= 1;
    this.emit(true);
    return true;
  }

  redo(): boolean {
    if (!this.canRedo) return false;
    this.previewFile = null;
    this.cursor += 1;
    this.emit(true);
    return true;
  }

  /** Called after every change (committed: false for a preview). */
  onChange(listener: (file: SceneFile, committed: boolean) => void): void {
    this.listeners.push(listener);
  }

  private emit(committed: boolean): void {
    for (const listener of this.listeners) listener(this.file, committed);
  }
}

/** The scene's checks, with a stand-in design where it has none yet (its settings only). */
function checkSettings(file: SceneFile): void {
  if (file.designs.length > 0) {
    parseScene(file);
    return;
  }
  // No design yet: the settings are checked with the smallest design the reader accepts.
  parseScene({ ...file, designs: [{ design: {} }] });
}

/** The scene file with `value` at key path `path` (designs shared, the rest copied). */
export function withValue(file: SceneFile, path: string, value: unknown): SceneFile {
  const { designs, ...rest } = file;
  const copy = structuredClone(rest) as Record<string, unknown>;
  const keys = path.split('.');
  if (keys[0] === 'designs') {
    const j = Number(keys[1]);
    const next = designs.map((d, i) => (i === j ? { ...d, [keys[2]]: value } : d));
    return { ...(copy as Omit<SceneFile, 'designs'>), designs: next };
  }
  if (path === 'emitter.shape') {
    copy.emitter = emitterOfShape(file.emitter, value as Emitter['shape']);
  } else {
    let holder = copy;
    for (const key of keys.slice(0, -1)) holder = holder[key] as Record<string, unknown>;
    const last = keys[keys.length - 1];
    if (Array.isArray(holder)) holder[Number(last)] = value;
    else holder[last] = value;
  }
  return { ...(copy as Omit<SceneFile, 'designs'>), designs };
}

function emitterOfShape(emitter: Emitter, shape: Emitter['shape']): Emitter {
  const center = [...emitter.center] as Emitter['center'];
  const extent =
    emitter.shape === 'box'
      ? Math.max(emitter.size[0], emitter.size[2]) / 2
      : emitter.shape === 'disk'
        ? emitter.radius
        : 1;
  if (shape === 'box') return { shape, center, size: [2 * extent, 0.5, 2 * extent] };
  if (shape === 'disk') return { shape, center, radius: extent, horizontal: true };
  return { shape: 'point', center };
}

/** The scene file's JSON text (formats.md), designs inline with their histories. */
export function sceneFileJson(file: SceneFile): string {
  return JSON.stringify(file, null, 1) + '\n';
}

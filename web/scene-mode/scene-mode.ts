// The editor's scene mode (issue 9): a "Scene" toggle that puts the scene's view and
// transport in the preview's place and its settings card at the top of the sidebar. The
// scene file is owned by a SceneDocument (web/scene/scene-document.ts: every change an undo
// step, checked by the scene reader); the objects are simulated on the scene workers'
// pool (scene-pool.ts) and played instanced (scene-view.ts); a clicked body shows its
// design and its motion statistics (selection-card.ts), and editing that design
// re-simulates the scene (linked-design.ts). Scene files (open, save, drop), exports (the
// CLI's writers), scene links (#s=…) and the autosave: scene-sharing.ts.
import './scene-mode.css';
import type { Design } from '../design/types.js';
import { describeError, InputError } from '../design/errors.js';
import { parseJsonText } from '../design/json-text.js';
import { PRESET_NAMES } from '../design/presets.js';
import { button } from '../dom/dom.js';
import type { EditorHost } from '../host/editor-host.js';
import { Playback } from '../preview/playback.js';
import { transportBar } from '../preview/playback-controls.js';
import type { SceneRun } from '../scene/run.js';
import type { SceneFile, SceneFileDesign } from '../scene/scene-document.js';
import { SceneDocument, withValue } from '../scene/scene-document.js';
import { sceneLinkFromFragment } from '../share/scene-link.js';
import { LinkedDesign } from './linked-design.js';
import { ScenePanel, valueAtPath } from './scene-panel.js';
import { SceneCancelled, ScenePool } from './scene-pool.js';
import { SceneSharing } from './scene-sharing.js';
import { SceneView } from './scene-view.js';
import { selectionCard } from './selection-card.js';

/** A committed change re-simulates after this pause (a burst of changes runs once). */
const RESIMULATE_MS = 250;

const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

export class SceneMode {
  readonly doc = new SceneDocument();
  readonly pool = new ScenePool();
  readonly view: SceneView;
  readonly panel: ScenePanel;
  readonly playback = new Playback();
  active = false;
  run: SceneRun | null = null;
  /** The committed scene the run is of. */
  private runFile: SceneFile | null = null;
  private runId = 0;
  running = false;
  /** ms of the last run (for the status line and the tests). */
  lastRunMs = 0;
  /** Runs finished so far. */
  runs = 0;
  selected: number | null = null;
  /** Files, exports, links and the autosave of the scene. */
  readonly sharing: SceneSharing;
  /** The scene design the hedgehogs edit (its edits come back to the scene), if any. */
  private readonly linked: LinkedDesign;
  private resimTimer: ReturnType<typeof setTimeout> | undefined;
  private readonly toggle: HTMLButtonElement;
  private readonly transport: HTMLElement;
  /** Whether the first use's design is on its way (so that a second toggle adds none). */
  private startingWithCurrent = false;

  constructor(private readonly host: EditorHost) {
    const previewSection = byId('preview-view').parentElement!;
    const container = document.createElement('div');
    container.className = 'view scene-view scene-off';
    container.id = 'scene-view';
    previewSection.insertBefore(container, byId('playback'));
    this.view = new SceneView(container, host.stage);
    this.transport = this.buildTransport();
    previewSection.append(this.transport);
    this.panel = new ScenePanel(
      {
        change: (path, value, label, preview) => this.setValue(path, value, label, preview),
        addCurrent: () => void this.addCurrent(),
        addPreset: (name) => void this.addPreset(name),
        addFile: (file) => void this.addFile(file),
        removeDesign: (j) =>
          this.tryChange(`removed design ${j + 1}`, (f) => ({
            ...f,
            designs: f.designs.filter((_, i) => i !== j),
          })),
        editDesign: (j) => void this.linked.edit(j),
        simulate: () => void this.simulate(),
        cancel: () => this.cancel(),
        undo: () => this.doc.undo(),
        redo: () => this.doc.redo(),
      },
      PRESET_NAMES,
    );
    document.querySelector('.sidebar')!.prepend(this.panel.root);
    this.toggle = document.createElement('button');
    this.toggle.id = 'scene-toggle';
    this.toggle.className = 'toggle';
    this.toggle.textContent = '❋ Scene';
    this.toggle.title = 'Scene mode: many bodies falling together from an emitter, in gusty wind';
    this.toggle.setAttribute('aria-pressed', 'false');
    this.toggle.addEventListener('click', () => this.setActive(!this.active));
    byId('toolbar').insertBefore(this.toggle, document.querySelector('#toolbar .spacer'));

    this.view.onEmitterDrag = (emitter, done) =>
      this.tryChange('moved the emitter', (f) => ({ ...f, emitter }), !done);
    this.view.onPick = (object) => this.select(object);
    this.doc.onChange((file, committed) => this.changed(file, committed));
    this.playback.onChange(() => this.view.showTime(this.playback.time));
    this.sharing = new SceneSharing(host, this);
    this.sharing.addMenuItems();
    this.installKeys();
    // A scene file dropped or opened (with the design files it names) opens as the scene;
    // other files go on to the editor as before.
    this.host.drops.addFilesHandler((files) => this.sharing.openFiles(files));
    this.linked = new LinkedDesign(host, this.doc, (label, next) => this.tryChange(label, next));
    this.changed(this.doc.file, false);
    // The scene's playhead moves in the stage's frames while the mode is on.
    host.stage.animate((seconds) => this.active && this.playback.advance(seconds));
  }

  /** Opens a #s= link, or else the autosaved scene (quietly). */
  async start(): Promise<void> {
    const link = sceneLinkFromFragment(location.hash);
    if (link !== null) {
      if (await this.sharing.openLink(link)) this.setActive(true);
      return;
    }
    const saved = this.sharing.autosaved();
    if (saved && !(await this.sharing.openLink(saved, true))) this.sharing.forgetAutosave();
  }

  setActive(on: boolean): void {
    this.active = on;
    this.toggle.setAttribute('aria-pressed', String(on));
    this.panel.root.hidden = !on;
    this.view.container.classList.toggle('scene-off', !on);
    this.transport.classList.toggle('scene-off', !on);
    // The scene takes the whole preview panel: the single fall's view and the rest under it
    // make way while the mode is on.
    for (const child of Array.from(this.view.container.parentElement!.children)) {
      if (child !== this.view.container && child !== this.transport) {
        child.classList.toggle('scene-off', on);
      }
    }
    if (on) {
      this.host.playback.playing = false;
      this.view.view.markDirty();
      // First use: a scene without designs starts with the design open in the editor (the
      // default settings: 40 bodies from a box over the ground), simulated and played.
      if (this.doc.file.designs.length === 0) void this.startWithCurrent();
      else if (this.runFile !== this.doc.committed) void this.simulate();
    } else {
      this.playback.playing = false;
      this.host.preview.view.markDirty();
    }
  }

  /** A change of one setting (an input): refused values put back, with the reader's message. */
  private setValue(path: string, value: unknown, label: string, preview = false): void {
    const before = valueAtPath(this.doc.committed, path);
    this.tryChange(
      `${label} ${String(before)} → ${String(value)}`,
      (f) => withValue(f, path, value),
      preview,
    );
  }

  /** A scene change; a refused one leaves the scene as it was and says why. */
  private tryChange(label: string, next: (file: SceneFile) => SceneFile, preview = false): boolean {
    try {
      this.doc.change(label, next, preview);
      return true;
    } catch (error) {
      const reason = error instanceof InputError ? error.message : describeError(error);
      this.host.messages.error(`${reason}. The scene is unchanged.`);
      this.doc.cancelPreview();
      this.panel.show(this.doc.file, this.doc);
      return false;
    }
  }

  private changed(file: SceneFile, committed: boolean): void {
    this.panel.show(file, this.doc);
    this.view.setEmitter(file.emitter, file.air.wind);
    this.view.setAir(file);
    if (!committed) return;
    this.sharing.scheduleAutosave();
    if (this.active && file.designs.length > 0) {
      clearTimeout(this.resimTimer);
      this.resimTimer = setTimeout(() => void this.simulate(), RESIMULATE_MS);
    } else if (file.designs.length === 0) {
      this.pool.cancel();
      this.showRun(null, file);
    }
  }

  private async startWithCurrent(): Promise<void> {
    if (this.startingWithCurrent) return;
    this.startingWithCurrent = true;
    try {
      if (this.doc.file.designs.length === 0) await this.addCurrent();
    } finally {
      this.startingWithCurrent = false;
    }
  }

  private async addCurrent(): Promise<void> {
    try {
      const { design } = await this.host.client.getDesign();
      this.addDesign(design, `added ${design.name}`);
      this.linked.link(this.doc.committed.designs.length - 1, design);
    } catch (error) {
      this.host.messages.error(`The design could not be added: ${describeError(error)}`);
    }
  }

  private async addPreset(name: string): Promise<void> {
    try {
      this.addDesign(await this.pool.presetDesign(name), `added preset ${name}`);
    } catch (error) {
      this.host.messages.error(`The preset ${name} could not be added: ${describeError(error)}`);
    }
  }

  private async addFile(file: File): Promise<void> {
    try {
      const raw = parseJsonText(await file.text(), 'design') as unknown as Design;
      this.addDesign(raw, `added ${file.name}`);
    } catch (error) {
      this.host.messages.error(`${file.name}: ${describeError(error)}. The scene is unchanged.`);
    }
  }

  private addDesign(design: Design, label: string): void {
    if (this.doc.file.designs.length === 0 && !this.active) this.setActive(true);
    this.tryChange(label, (f) => ({
      ...f,
      designs: [...f.designs, { design, weight: 1 } satisfies SceneFileDesign],
    }));
  }

  cancel(): void {
    if (!this.running) return;
    clearTimeout(this.resimTimer);
    this.pool.cancel();
  }

  /** Simulates the committed scene on the pool (a run under way is cancelled). */
  async simulate(): Promise<boolean> {
    clearTimeout(this.resimTimer);
    const file = this.doc.committed;
    if (file.designs.length === 0) {
      this.host.messages.error('The scene has no design yet: add the current design first.');
      return false;
    }
    const id = ++this.runId;
    this.running = true;
    this.panel.running(0, file.count);
    const started = performance.now();
    try {
      const run = await this.pool.simulate(file, (done, total) => {
        if (id === this.runId) this.panel.running(done, total);
      });
      if (id !== this.runId) return false;
      this.lastRunMs = performance.now() - started;
      this.runs += 1;
      this.showRun(run, file);
      const diverged = run.objects.filter((o) => o.trajectory.end === 'diverged').length;
      this.panel.idle(
        `${file.count} objects in ${(this.lastRunMs / 1000).toFixed(2)} s on ${this.pool.size} workers` +
          (diverged ? ` · ${diverged} diverged` : ''),
      );
      for (const note of run.prepared.notes) this.host.messages.info(note);
      return true;
    } catch (error) {
      if (id !== this.runId) return false;
      if (error instanceof SceneCancelled)
        this.panel.idle('Cancelled: the bodies shown are of the last finished run.');
      else {
        this.panel.idle('The scene could not be simulated.');
        this.host.messages.error(`The scene could not be simulated: ${describeError(error)}`);
      }
      return false;
    } finally {
      if (id === this.runId) this.running = false;
    }
  }

  private showRun(run: SceneRun | null, file: SceneFile): void {
    const first = this.run === null;
    this.run = run;
    this.runFile = run ? file : null;
    this.select(null);
    this.view.setRun(run, file);
    this.playback.setTrajectory(run ? Math.round(file.duration * file.fps) + 1 : 0, file.fps);
    if (run && first) {
      this.view.frameAll();
      this.playback.time = 0;
    }
    if (run) this.playback.playing = this.active;
    this.view.showTime(this.playback.time);
  }

  /** A clicked body: its design and its motion statistics in the card. */
  select(object: number | null): void {
    this.selected = object;
    this.panel.selection.replaceChildren(
      ...selectionCard(this.run, object, (design) => void this.linked.edit(design)),
    );
  }

  /** The run of the committed scene (simulated first where it is not current). */
  async currentRun(): Promise<SceneRun | null> {
    if (this.run && this.runFile === this.doc.committed) return this.run;
    return (await this.simulate()) ? this.run : null;
  }

  /** Opens `file` as the scene (one step, the mode on; no design linked to the editor). */
  openScene(label: string, file: SceneFile): boolean {
    if (!this.tryChange(label, () => file)) return false;
    this.linked.unlink();
    this.setActive(true);
    return true;
  }

  /** The scene's link text. */
  linkText(): Promise<string> {
    return this.sharing.linkText();
  }

  private installKeys(): void {
    window.addEventListener(
      'keydown',
      (e) => {
        if (!this.active) return;
        const target = e.target as HTMLElement | null;
        if (
          target &&
          (target.tagName === 'INPUT' ||
            target.tagName === 'SELECT' ||
            target.tagName === 'TEXTAREA')
        )
          return;
        const mod = e.ctrlKey || e.metaKey;
        const key = e.key.toLowerCase();
        let done = true;
        if (mod && key === 'z' && !e.shiftKey) this.doc.undo();
        else if (mod && ((key === 'z' && e.shiftKey) || key === 'y')) this.doc.redo();
        else if (e.key === ' ' && !mod) this.playback.toggle();
        else done = false;
        if (done) {
          e.preventDefault();
          e.stopImmediatePropagation();
        }
      },
      { capture: true },
    );
  }

  private buildTransport(): HTMLElement {
    const bar = document.createElement('div');
    bar.className = 'playback scene-off';
    bar.id = 'scene-playback';
    const frame = button(
      'scene-frame',
      'Frame',
      'Aim the camera at the emitter and every landing',
      () => this.view.frameAll(),
    );
    transportBar(bar, this.playback, { prefix: 'scene-', what: 'the scene', extras: [frame] });
    return bar;
  }

  /**
   * Frames per second the scene's playback can draw: `frames` frames, each its bodies posed
   * (every instance matrix written) and the view drawn and read back (so the GPU's work is
   * counted), one after the other.
   */
  measurePlayFps(frames: number): number {
    const step = 1 / this.doc.committed.fps;
    const start = performance.now();
    for (let i = 0; i < frames; i++) {
      this.playback.seek((this.playback.time + step) % Math.max(step, this.playback.length));
      this.view.showTime(this.playback.time);
      this.host.stage.drawFinished(this.view.view);
    }
    return frames / ((performance.now() - start) / 1000);
  }
}

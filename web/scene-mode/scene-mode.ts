// The editor's scene mode (issue 9): a "Scene" toggle that puts the scene's view and
// transport in the preview's place and its settings card at the top of the sidebar. The
// scene file is owned by a SceneDocument (web/scene/scene-document.ts: every change an undo
// step, checked by the scene reader); the objects are simulated on the scene workers'
// pool (scene-pool.ts) and played instanced (scene-view.ts); a clicked body shows its
// design and its motion statistics, and editing that design re-simulates the scene. Scene
// files (open, save, drop), exports (the CLI's writers), scene links (#s=…) and the
// autosave are here too.
import './scene-mode.css';
import type { Design } from '../design/types.js';
import { InputError } from '../design/errors.js';
import { parseJsonText } from '../design/json-text.js';
import { motionStats } from '../design/stats.js';
import { PRESET_NAMES } from '../engine/preset-library.js';
import { Playback } from '../preview/playback.js';
import { transportBar } from '../preview/playback-controls.js';
import {
  sceneResultCsv,
  sceneResultGlb,
  sceneResultJson,
  sceneResultUsdaChunks,
} from '../scene/outputs.js';
import type { SceneRun } from '../scene/run.js';
import type { SceneFile, SceneFileDesign } from '../scene/scene-document.js';
import { SceneDocument, sceneFileJson, withValue } from '../scene/scene-document.js';
import { openedDesignFiles } from '../scene/design-files.js';
import type { DesignFiles } from '../scene/validate.js';
import { parseScene } from '../scene/validate.js';
import { originFingerprint } from '../share/link.js';
import { usdzEntryName, usdzPackage } from '../share/usdz.js';
import {
  decodeSceneLink,
  encodeSceneLink,
  sceneLinkFromFragment,
  sceneLinkUrl,
} from '../share/scene-link.js';
import type { App } from '../ui/app.js';
import { describeError } from '../ui/messages.js';
import type { ShareActions } from '../ui/share-actions.js';
import { button, fileInput } from '../ui/share-actions.js';
import { ScenePanel, valueAtPath } from './scene-panel.js';
import { SceneCancelled, ScenePool } from './scene-pool.js';
import { SceneView } from './scene-view.js';
import { download, fileStem } from '../ui/download.js';

/** Where the scene is autosaved (its link). */
export const SCENE_AUTOSAVE_KEY = 'hedgehog.scene.v1';
/** A committed change re-simulates after this pause (a burst of changes runs once). */
const RESIMULATE_MS = 250;

const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

/** Design files larger than this are refused before they are read (as the editor's own). */
const MAX_DESIGN_FILE_BYTES = 50 * 1024 * 1024;

/** A dropped or picked file is a scene file: a .json whose first 4 KB name the format. */
async function isSceneFile(file: File): Promise<boolean> {
  if (!/\.json$/i.test(file.name)) return false;
  const head = await file.slice(0, 4096).text();
  return /"format"\s*:\s*"hedgehog-scene"/.test(head);
}

/** A design file's text (a file too large refused). */
async function readDesignFile(file: File): Promise<string> {
  if (file.size > MAX_DESIGN_FILE_BYTES) throw new Error('larger than 50 MB');
  return file.text();
}

/** The editable scene file of a checked scene (its named designs read from `designs`). */
function fileOfParsed(input: unknown, files?: DesignFiles): SceneFile {
  const { scene } = parseScene(input, files);
  const { designs, ...rest } = scene;
  return {
    ...rest,
    designs: designs.map((d) => ({
      design: d.input as Design,
      weight: d.weight,
      ...(d.material ? { material: d.material } : {}),
    })),
  };
}

/** A design as the scene keeps it: at its cursor (undone entries dropped). */
function atCursor(design: Design, cursor: number): Design {
  return cursor >= design.history.length
    ? design
    : { ...design, history: design.history.slice(0, cursor) };
}

/** What identifies a design's edits (not its coefficients, which a replay may round). */
function editsKey(design: Design): string {
  return JSON.stringify({ ...design, force: null, torque: null, origin: null });
}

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
  /** The scene design the hedgehogs edit (its edits come back to the scene), if any. */
  private linked: { index: number; origin: string } | null = null;
  private resimTimer: ReturnType<typeof setTimeout> | undefined;
  private autosaveTimer: ReturnType<typeof setTimeout> | undefined;
  private readonly toggle: HTMLButtonElement;
  private readonly transport: HTMLElement;
  private lastTick = 0;
  /** Whether the first use's design is on its way (so that a second toggle adds none). */
  private startingWithCurrent = false;

  constructor(
    private readonly app: App,
    private readonly share: ShareActions,
  ) {
    const previewSection = byId('preview-view').parentElement!;
    const container = document.createElement('div');
    container.className = 'view scene-view scene-off';
    container.id = 'scene-view';
    previewSection.insertBefore(container, byId('playback'));
    this.view = new SceneView(container, app.stage);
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
        editDesign: (j) => void this.editDesign(j),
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
    this.addMenuItems();
    this.installKeys();
    // A scene file dropped or opened (with the design files it names) opens as the scene;
    // other files go on to the editor as before.
    this.share.addFilesHandler((files) => this.openFiles(files));
    this.chainSaved();
    this.changed(this.doc.file, false);
    requestAnimationFrame((t) => this.tick(t));
  }

  /** Opens a #s= link, or else the autosaved scene (quietly). */
  async start(): Promise<void> {
    const link = sceneLinkFromFragment(location.hash);
    if (link !== null) {
      if (await this.openLink(link)) this.setActive(true);
      return;
    }
    let saved: string | null;
    try {
      saved = localStorage.getItem(SCENE_AUTOSAVE_KEY);
    } catch {
      saved = null;
    }
    if (saved && !(await this.openLink(saved, true))) {
      localStorage.removeItem(SCENE_AUTOSAVE_KEY);
    }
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
      this.app.playback.playing = false;
      this.view.view.markDirty();
      // First use: a scene without designs starts with the design open in the editor (the
      // default settings: 40 bodies from a box over the ground), simulated and played.
      if (this.doc.file.designs.length === 0) void this.startWithCurrent();
      else if (this.runFile !== this.doc.committed) void this.simulate();
    } else {
      this.playback.playing = false;
      this.app.preview.view.markDirty();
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
      this.app.messages.error(`${reason}. The scene is unchanged.`);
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
    clearTimeout(this.autosaveTimer);
    this.autosaveTimer = setTimeout(() => void this.autosave(), 400);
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
      const { design } = await this.app.client.getDesign();
      this.addDesign(design, `added ${design.name}`);
      this.link(this.doc.committed.designs.length - 1, design);
    } catch (error) {
      this.app.messages.error(`The design could not be added: ${describeError(error)}`);
    }
  }

  private async addPreset(name: string): Promise<void> {
    try {
      this.addDesign(await this.pool.presetDesign(name), `added preset ${name}`);
    } catch (error) {
      this.app.messages.error(`The preset ${name} could not be added: ${describeError(error)}`);
    }
  }

  private async addFile(file: File): Promise<void> {
    try {
      const raw = parseJsonText(await file.text(), 'design') as unknown as Design;
      this.addDesign(raw, `added ${file.name}`);
    } catch (error) {
      this.app.messages.error(`${file.name}: ${describeError(error)}. The scene is unchanged.`);
    }
  }

  private addDesign(design: Design, label: string): void {
    if (this.doc.file.designs.length === 0 && !this.active) this.setActive(true);
    this.tryChange(label, (f) => ({
      ...f,
      designs: [...f.designs, { design, weight: 1 } satisfies SceneFileDesign],
    }));
  }

  /** Opens scene design j in the hedgehogs; its edits come back to the scene. */
  private async editDesign(j: number): Promise<void> {
    const entry = this.doc.committed.designs[j];
    if (!entry) return;
    try {
      const loaded = await this.app.client.openDesign(entry.design);
      this.app.open(loaded);
      this.app.showPresetOf(entry.design);
      this.link(j, entry.design);
      this.app.messages.info(
        `Editing design ${j + 1} (${entry.design.name}) of the scene: each finished edit re-simulates the scene.`,
      );
    } catch (error) {
      this.app.messages.error(`The design could not be opened: ${describeError(error)}`);
    }
  }

  private link(index: number, design: Design): void {
    this.linked = { index, origin: originFingerprint(design.origin) };
  }

  /** Every finished edit of the hedgehogs: the linked scene design follows it. */
  private chainSaved(): void {
    const previous = this.app.onSaved;
    this.app.onSaved = (design, cursor) => {
      previous?.(design, cursor);
      this.designSaved(atCursor(design, cursor));
    };
  }

  private designSaved(design: Design): void {
    const linked = this.linked;
    if (!linked) return;
    const entry = this.doc.committed.designs[linked.index];
    if (!entry || originFingerprint(design.origin) !== linked.origin) {
      this.linked = null; // another design was opened in the editor
      return;
    }
    if (editsKey(entry.design) === editsKey(design)) return;
    this.tryChange(`edited design ${linked.index + 1}`, (f) => ({
      ...f,
      designs: f.designs.map((d, i) => (i === linked.index ? { ...d, design } : d)),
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
      this.app.messages.error('The scene has no design yet: add the current design first.');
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
      for (const note of run.prepared.notes) this.app.messages.info(note);
      return true;
    } catch (error) {
      if (id !== this.runId) return false;
      if (error instanceof SceneCancelled)
        this.panel.idle('Cancelled: the bodies shown are of the last finished run.');
      else {
        this.panel.idle('The scene could not be simulated.');
        this.app.messages.error(`The scene could not be simulated: ${describeError(error)}`);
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
    const box = this.panel.selection;
    const o = object === null ? undefined : this.run?.objects[object];
    if (!o || !this.run) {
      box.replaceChildren(this.run ? 'Click a body to see its design and how it falls.' : '');
      return;
    }
    const design = this.run.prepared.scene.designs[o.draw.design].design;
    const stats = motionStats(o.trajectory, { initial: o.keys.initial });
    const rows: [string, string][] = [
      ['design', `${o.draw.design + 1} · ${design.name}`],
      ['size', `×${o.draw.size.toFixed(3)}`],
      ['released', `${o.draw.release.toFixed(2)} s`],
      ['descent', `${stats.descent_speed.toFixed(2)} m/s`],
      ['sideways', `${stats.lateral_max.toFixed(2)} m`],
      ['swings', String(stats.swings)],
      ['tilt max', `${stats.tilt_max.toFixed(0)}°`],
      ['spin', `${stats.spin_rate.toFixed(2)} rev/s`],
      ['regime', stats.regime],
      [
        'landed',
        stats.landing ? `(${stats.landing.x.toFixed(2)}, ${stats.landing.z.toFixed(2)}) m` : 'no',
      ],
    ];
    const dl = document.createElement('dl');
    for (const [k, v] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      dl.append(dt, dd);
    }
    const edit = document.createElement('button');
    edit.id = 'scene-edit-selected';
    edit.textContent = 'Edit this design';
    edit.addEventListener('click', () => void this.editDesign(o.draw.design));
    const title = document.createElement('strong');
    title.textContent = `Object #${o.draw.index}`;
    box.replaceChildren(title, dl, edit);
  }

  // --- files, exports, links -------------------------------------------------------------

  /** The run of the committed scene (simulated first where it is not current). */
  private async currentRun(): Promise<SceneRun | null> {
    if (this.run && this.runFile === this.doc.committed) return this.run;
    return (await this.simulate()) ? this.run : null;
  }

  async exportScene(kind: 'glb' | 'json' | 'csv' | 'usda' | 'usdz'): Promise<void> {
    const run = await this.currentRun();
    if (!run) return;
    const stem = fileStem(this.doc.committed.name, 'scene');
    try {
      if (kind === 'glb') download(`${stem}.glb`, sceneResultGlb(run), 'model/gltf-binary');
      else if (kind === 'usda')
        download(
          `${stem}.usda`,
          new Blob([...sceneResultUsdaChunks(run)], { type: 'model/vnd.usda' }),
        );
      else if (kind === 'usdz') {
        const layer = new TextEncoder().encode([...sceneResultUsdaChunks(run)].join(''));
        download(`${stem}.usdz`, usdzPackage(usdzEntryName(stem), layer), 'model/vnd.usdz+zip');
      } else if (kind === 'json')
        download(`${stem}.scene-result.json`, sceneResultJson(run), 'application/json');
      else download(`${stem}.csv`, sceneResultCsv(run), 'text/csv');
    } catch (error) {
      this.app.messages.error(`The scene export failed: ${describeError(error)}`);
    }
  }

  saveScene(): void {
    download(
      `${fileStem(this.doc.committed.name, 'scene')}.scene.json`,
      sceneFileJson(this.doc.committed),
      'application/json',
    );
  }

  /**
   * Files dropped or picked together: where one is a scene file, it opens with the others as
   * the design files it names by path (design-files.ts, docs/scenes.md). False where none is
   * a scene (they go on to the editor); true where one was, opened or refused with a message.
   */
  async openFiles(files: File[]): Promise<boolean> {
    const scenes: File[] = [];
    for (const file of files) if (await isSceneFile(file)) scenes.push(file);
    if (scenes.length === 0) return false;
    if (scenes.length > 1) {
      this.app.messages.error(
        `${scenes.map((f) => f.name).join(', ')} are all scene files: open one scene at a ` +
          `time, with the design files it names. The scene is unchanged.`,
      );
      return true;
    }
    const [scene] = scenes;
    const others = files.filter((f) => f !== scene);
    try {
      const input = parseJsonText(await scene.text(), 'scene');
      const designs = await openedDesignFiles(input, scene, others, readDesignFile, PRESET_NAMES);
      const opened = designs.used.length
        ? ` with ${designs.used.map((f) => f.name).join(', ')}`
        : '';
      this.openSceneValue(input, scene.name, designs, opened);
    } catch (error) {
      this.refusedScene(scene.name, error);
    }
    return true;
  }

  /** Opens a scene file's text (designs inline); a bad file leaves the scene as it was. */
  openSceneText(text: string, fileName: string): boolean {
    try {
      return this.openSceneValue(parseJsonText(text, 'scene'), fileName);
    } catch (error) {
      this.refusedScene(fileName, error);
      return false;
    }
  }

  private refusedScene(fileName: string, error: unknown): void {
    const reason = error instanceof InputError ? error.message : describeError(error);
    this.app.messages.error(
      `${fileName} is not a scene this editor can open: ${reason}. The scene is unchanged.`,
    );
  }

  /** A parsed scene file opened as one step (its named designs read from `designs`). */
  private openSceneValue(
    input: unknown,
    fileName: string,
    designs?: DesignFiles,
    opened = '',
  ): boolean {
    const file = fileOfParsed(input, designs);
    if (!this.tryChange(`opened ${fileName}`, () => file)) return false;
    this.linked = null;
    this.setActive(true);
    this.app.messages.info(`Opened the scene ${fileName}${opened}.`);
    return true;
  }

  /** The scene's link text. */
  async linkText(file = this.doc.committed): Promise<string> {
    const origins = file.designs.length
      ? await this.pool.call('presetOrigins', { designs: file.designs.map((d) => d.design) })
      : [];
    return encodeSceneLink(file, origins);
  }

  async copyLink(): Promise<void> {
    if (this.doc.committed.designs.length === 0) {
      this.app.messages.error('The scene has no design yet: there is nothing to link.');
      return;
    }
    let url: string;
    try {
      url = sceneLinkUrl(location.href, await this.linkText());
    } catch (error) {
      this.app.messages.error(`No scene link could be made: ${describeError(error)}`);
      return;
    }
    const { kb, copied } = await this.share.putLink(url);
    this.app.messages.info(
      copied
        ? `Scene link copied (${kb} KB): the settings and every design with its history.`
        : `The scene link (${kb} KB) is in the address bar.`,
    );
  }

  /** Opens a scene link; false (a message, the scene unchanged) for a bad one. */
  async openLink(text: string, autosaved = false): Promise<boolean> {
    const decoded = decodeSceneLink(text);
    if (!decoded.ok) {
      if (!autosaved) this.app.messages.error(`${decoded.message} The scene is unchanged.`);
      return false;
    }
    const { settings, designs } = decoded.content;
    try {
      const opened = await this.pool.call('openLinks', { links: designs.map((d) => d.link) });
      const file: SceneFile = {
        ...settings,
        designs: opened.map((design, j) => ({
          design,
          weight: designs[j].weight,
          ...(designs[j].material ? { material: designs[j].material } : {}),
        })),
      };
      this.doc.replace(autosaved ? 'autosaved scene' : 'opened link', file);
      return true;
    } catch (error) {
      if (!autosaved) {
        this.app.messages.error(
          `This scene link cannot be opened: ${describeError(error)}. The scene is unchanged.`,
        );
      }
      return false;
    }
  }

  private async autosave(): Promise<void> {
    const file = this.doc.committed;
    try {
      if (file.designs.length === 0) {
        localStorage.removeItem(SCENE_AUTOSAVE_KEY);
        return;
      }
      const link = await this.linkText(file);
      localStorage.setItem(SCENE_AUTOSAVE_KEY, link);
      if (sceneLinkFromFragment(location.hash) !== null) {
        history.replaceState(null, '', sceneLinkUrl(location.href, link));
      }
    } catch {
      // Storage full or disabled, or a design a link cannot hold: the scene stays in the page.
    }
  }

  private addMenuItems(): void {
    const input = fileInput(
      'scene-file-input',
      '.json,application/json',
      (files) => {
        void this.openFiles(files).then((taken) => {
          if (!taken) {
            const names = files.map((f) => f.name).join(', ');
            this.app.messages.error(
              `${names}: no scene file (a scene file names "format": "hedgehog-scene"). The scene is unchanged.`,
            );
          }
        });
      },
      true,
    );
    const item = (id: string, label: string, title: string, run: () => void) =>
      this.share.menuItem(id, label, title, run);
    this.share.addMenuItems(
      document.createElement('hr'),
      input,
      item(
        'scene-open',
        'Open scene…',
        'Open a scene file, with the design files it names (pick them together), or drop them on the page',
        () => input.click(),
      ),
      item(
        'scene-save',
        'Save scene',
        'The scene file: settings and designs with their histories',
        () => this.saveScene(),
      ),
      item(
        'scene-export-glb',
        'Export scene (.glb)',
        'Every body animated, one node per object',
        () => void this.exportScene('glb'),
      ),
      item(
        'scene-export-usdz',
        'Export scene (.usdz)',
        'Every body animated as USD (Houdini, Maya, Omniverse, Unreal): an Xform per object, a prototype per design',
        () => void this.exportScene('usdz'),
      ),
      item(
        'scene-export-usda',
        'Export scene (.usda)',
        'The same USD stage as text',
        () => void this.exportScene('usda'),
      ),
      item(
        'scene-export-json',
        'Export scene (JSON)',
        'Every object’s keys and frames',
        () => void this.exportScene('json'),
      ),
      item(
        'scene-export-csv',
        'Export scene (CSV)',
        'Every object’s frames',
        () => void this.exportScene('csv'),
      ),
      item(
        'scene-copy-link',
        'Copy scene link',
        'A link holding the scene and its designs’ histories',
        () => void this.copyLink(),
      ),
    );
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

  private tick(now: number): void {
    const seconds = this.lastTick ? Math.min(0.1, (now - this.lastTick) / 1000) : 0;
    this.lastTick = now;
    if (this.active) this.playback.advance(seconds);
    requestAnimationFrame((t) => this.tick(t));
  }

  /**
   * Frames per second the scene's playback can draw: `frames` frames, each its bodies posed
   * (every instance matrix written) and the view drawn and read back (so the GPU's work is
   * counted), one after the other.
   */
  measurePlayFps(frames: number): number {
    const renderer = this.app.stage.renderer;
    const view = this.view.view;
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    const r = view.rect;
    // The stage's canvas covers the window: its height in CSS pixels is the window's.
    const bottom = window.innerHeight - (r.top + r.height);
    const step = 1 / this.doc.committed.fps;
    const start = performance.now();
    for (let i = 0; i < frames; i++) {
      this.playback.seek((this.playback.time + step) % Math.max(step, this.playback.length));
      this.view.showTime(this.playback.time);
      renderer.setViewport(r.left, bottom, r.width, r.height);
      renderer.setScissor(r.left, bottom, r.width, r.height);
      renderer.render(view.scene, view.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    }
    return frames / ((performance.now() - start) / 1000);
  }
}

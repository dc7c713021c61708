// Designs leaving and entering the page: share links (#d=…, "Copy link"), autosave of every
// finished edit (localStorage), design files (save, open, drag and drop) and exports of the
// fall (CSV, JSON, .glb). Text from a link or a file is data: shown with textContent only.
import { DEFAULTS } from '../design/defaults.js';
import { describeError, InputError } from '../design/errors.js';
import { designToJson } from '../design/serialize.js';
import { framesFromFlat, trajectoryToCsv, trajectoryToJson } from '../design/trajectory.js';
import type { Trajectory } from '../design/trajectory.js';
import type { Design } from '../design/types.js';
import { parseJsonText } from '../design/json-text.js';
import { parseDesign } from '../design/validate.js';
import { MAX_IMPORT_BYTES, type MeshData } from '../engine/mesh-import.js';
import { motionToGlb } from '../share/gltf-export.js';
import type { LinkContent, PresetOrigin } from '../design/presets.js';
import { originFingerprint } from '../design/presets.js';
import { decodeLink, encodeLink, linkFromFragment, linkUrl, presetNameOf } from '../share/link.js';
import type { FilesHandler } from '../host/editor-host.js';
import type { App } from './app.js';
import { askMeshImportOptions } from './mesh-import-dialog.js';
import { button, download, fileInput, fileStem } from '../dom/dom.js';

/** Where the last finished edit is kept (a version-1 link and the time it was saved). */
export const AUTOSAVE_KEY = 'hedgehog.autosave.v1';

/** Mesh files (the last ones are refused by the importer with a message naming the four read). */
const MESH_EXTENSIONS = /\.(obj|stl|gltf|glb|ply|fbx|3ds|dae|3mf|blend|usdz?|off|x3d|wrl)$/i;
/** An imported mesh is autosaved beside the link when its JSON is at most this long. */
const MAX_AUTOSAVED_MESH = 3_000_000;

/** The autosave's copy of an imported mesh (links never hold one). */
interface SavedMesh {
  name: string;
  data: MeshData;
}

export class ShareActions {
  /** Fingerprints of the preset origins this page has built, by preset name. */
  private readonly presets = new Map<string, PresetOrigin>();
  /** The last link written to the autosave (to skip writing the same one again). */
  private saved = '';
  /** Whether the last link made left an imported mesh out (it stays local). */
  private leftMeshOut = false;
  /** Asked first for files dropped or opened (the scene mode's scene files). */
  private readonly handlers: FilesHandler[] = [];
  /** The File menu and its items. */
  private menu: HTMLDetailsElement | null = null;
  private menuItems: HTMLElement | null = null;

  constructor(private readonly app: App) {
    this.buildButtons();
    this.installDrop();
  }

  /** Records today's origin of a preset just loaded (its design is still unedited). */
  async presetLoaded(name: string): Promise<void> {
    try {
      const { design } = await this.app.client.getDesign();
      if (design.history.length === 0 && presetNameOf(design) === name) {
        this.presets.set(name, { name, fingerprint: originFingerprint(design.origin) });
      }
    } catch {
      // The worker restarted meanwhile: the link will carry the origin in full.
    }
  }

  /** The link of the design with its whole history (undone entries too) and cursor. */
  async currentLink(): Promise<string> {
    const { design, cursor } = await this.app.client.getDesign(true);
    this.leftMeshOut = design.body.meshData !== undefined;
    return this.linkOf(design, cursor);
  }

  private linkOf(design: Design, cursor: number): string {
    const name = presetNameOf(design);
    return encodeLink(design, { cursor, presetOrigin: name ? this.presets.get(name) : undefined });
  }

  /** "Copy link": the link to the clipboard and to the address bar. */
  async copyLink(): Promise<void> {
    let url: string;
    try {
      url = linkUrl(location.href, await this.currentLink());
    } catch (error) {
      this.app.messages.error(`No link could be made: ${describeError(error)}`);
      return;
    }
    const local = this.leftMeshOut
      ? ' The imported mesh stays on this computer: elsewhere a box of the same mass and ' +
        'inertia stands in for it (send the saved design file to share the mesh).'
      : '';
    const { kb, copied } = await this.putLink(url);
    this.app.messages.info(
      copied
        ? `Link copied (${kb} KB): it holds the design and its history.${local}`
        : `The link (${kb} KB) is in the address bar; the clipboard was not available.${local}`,
    );
  }

  /** A link to the address bar and the clipboard: its size in KB, whether it was copied. */
  async putLink(url: string): Promise<{ kb: string; copied: boolean }> {
    history.replaceState(null, '', url);
    const kb = (url.length / 1024).toFixed(1);
    try {
      await navigator.clipboard.writeText(url);
      return { kb, copied: true };
    } catch {
      return { kb, copied: false };
    }
  }

  /**
   * Opens the design a link holds, with its undo history. Returns false (with a message, the
   * design unchanged) for a bad link.
   */
  async openLink(text: string, what = 'link'): Promise<boolean> {
    const result = decodeLink(text);
    if (!result.ok) {
      this.app.messages.error(
        what === 'link' ? result.message : `The autosaved design could not be restored.`,
      );
      return false;
    }
    try {
      await this.openContent(text, result.content);
      return true;
    } catch (error) {
      this.app.messages.error(`This ${what} could not be opened: ${describeError(error)}`);
      return false;
    }
  }

  /** Opens a link the page has checked (`content`): the worker restores it from `link`. */
  private async openContent(link: string, content: LinkContent): Promise<void> {
    const client = this.app.client;
    // A link names an imported mesh only; this browser may have it from the autosave.
    const saved = savedMesh();
    const local = saved && content.design.body.mesh === saved.name ? saved : undefined;
    const loaded = await client.openLink(link, local);
    if (content.presetOrigin) {
      // The worker put today's origin of the preset in: links made from here may name it.
      const { design } = await client.getDesign();
      const name = content.presetOrigin.name;
      this.presets.set(name, { name, fingerprint: originFingerprint(design.origin) });
    }
    this.app.open(loaded);
    this.app.showPresetOf(content.design);
    if (loaded.notes?.length) this.app.messages.info(loaded.notes.join(' '));
  }

  /** After each finished change: the design and its history to localStorage. */
  autosave(design: Design, cursor: number): void {
    let link: string;
    try {
      link = this.linkOf(design, cursor);
    } catch {
      return; // A design whose link would be refused (markup in its name) is not saved.
    }
    if (location.hash && linkFromFragment(location.hash) !== null) {
      history.replaceState(null, '', linkUrl(location.href, link));
    }
    if (link === this.saved) return;
    const entry: { link: string; saved: number; mesh?: SavedMesh } = { link, saved: Date.now() };
    const data = design.body.meshData as MeshData | undefined;
    if (data && typeof design.body.mesh === 'string') {
      const mesh = { name: design.body.mesh, data };
      if (JSON.stringify(mesh).length <= MAX_AUTOSAVED_MESH) entry.mesh = mesh;
    }
    try {
      localStorage.setItem(AUTOSAVE_KEY, JSON.stringify(entry));
      this.saved = link;
    } catch {
      // Storage full or disabled: the design stays in the page.
    }
  }

  /** Restores the autosaved design, if any; false where there is none or it is unreadable. */
  async restoreAutosave(): Promise<boolean> {
    let link: unknown;
    try {
      const raw = localStorage.getItem(AUTOSAVE_KEY);
      if (raw === null) return false;
      link = (JSON.parse(raw) as { link?: unknown }).link;
    } catch {
      link = undefined;
    }
    if (typeof link !== 'string' || !(await this.openLink(link, 'autosaved design'))) {
      localStorage.removeItem(AUTOSAVE_KEY);
      return false;
    }
    this.saved = link;
    this.app.messages.info('Your last design and its history are back (autosaved).');
    return true;
  }

  /** Opens a design file's text; a bad file leaves the design as it was. */
  async openDesignText(text: string, fileName: string): Promise<void> {
    let design: Design;
    let raw: unknown;
    try {
      raw = parseJsonText(text, 'design');
      design = parseDesign(raw);
    } catch (error) {
      const reason = error instanceof InputError ? error.message : describeError(error);
      this.app.messages.error(`${fileName} is not a design file: ${reason}`);
      return;
    }
    try {
      const name = presetNameOf(design);
      if (name && !this.presets.has(name)) {
        // Learn the preset's origin first, so that the link of this design can name it.
        await this.app.client.loadPreset(name);
        await this.presetLoaded(name);
      }
      // The file as written: the worker reads it again, with the preset's values for keys a
      // preset design lacks (which the checked copy here has as zeros).
      const loaded = await this.app.client.openDesign(raw);
      this.app.open(loaded);
      this.app.showPresetOf(design);
      this.app.messages.info([`Opened ${fileName}.`, ...(loaded.notes ?? [])].join(' '));
    } catch (error) {
      this.app.messages.error(`${fileName} could not be opened: ${describeError(error)}`);
    }
  }

  /** Asks `handler` first, before this editor's own, for files dropped or opened. */
  addFilesHandler(handler: FilesHandler): void {
    this.handlers.push(handler);
  }

  /**
   * Files dropped or picked together: the first handler that takes them (a scene file with
   * its designs), else the first file as a design file or a mesh.
   */
  async openFiles(files: File[]): Promise<void> {
    if (files.length === 0) return;
    for (const handler of this.handlers) if (await handler(files)) return;
    await this.openFile(files[0]);
  }

  async openFile(file: File): Promise<void> {
    if (MESH_EXTENSIONS.test(file.name)) {
      await this.importMesh(file);
      return;
    }
    if (file.size > 50 * 1024 * 1024) {
      this.app.messages.error(`${file.name} is too large for a design file.`);
      return;
    }
    await this.openDesignText(await file.text(), file.name);
  }

  /**
   * Imports a mesh file as the new design: the worker checks it, the dialog asks for scale,
   * up axis and material, the worker builds the design. Any refusal shows its message and
   * leaves the design and its history as they were.
   */
  async importMesh(file: File): Promise<void> {
    const unchanged = 'The design is unchanged.';
    if (file.size > MAX_IMPORT_BYTES) {
      this.app.messages.error(
        `${file.name}: the file is larger than ${MAX_IMPORT_BYTES / 2 ** 20} MB. ${unchanged}`,
      );
      return;
    }
    try {
      const bytes = new Uint8Array(await file.arrayBuffer());
      const summary = await this.app.client.inspectMesh(file.name, bytes);
      const options = await askMeshImportOptions(summary);
      if (!options) {
        this.app.messages.info(`Import of ${summary.fileName} cancelled. ${unchanged}`);
        return;
      }
      if (summary.triangles > 20_000) {
        const seconds = Math.max(1, Math.round(summary.triangles / 16_000));
        this.app.messages.info(
          `Importing ${summary.fileName}: sampling ${summary.triangles.toLocaleString('en')} ` +
            `triangles takes about ${seconds} s…`,
        );
      }
      const loaded = await this.app.client.importMesh(file.name, bytes, options);
      this.app.open(loaded);
      this.app.showPresetOf({ body: { ...DEFAULTS.body, mesh: summary.fileName } });
      this.app.playback.time = 0;
      this.app.playback.playing = true;
      this.app.messages.info(
        `Imported ${summary.fileName}: ${(loaded.notes ?? []).join('; ')}. Edit it like a preset.`,
      );
    } catch (error) {
      this.app.messages.error(`${describeError(error)}. ${unchanged}`);
    }
  }

  async saveDesign(): Promise<void> {
    try {
      const { design } = await this.app.client.getDesign();
      download(
        `${fileStem(design.name, 'design')}.hedgehog.json`,
        designToJson(design),
        'application/json',
      );
    } catch (error) {
      this.app.messages.error(`The design could not be saved: ${describeError(error)}`);
    }
  }

  /** The fall shown now, as the trajectory of formats.md. */
  private trajectory(): Trajectory | null {
    const packed = this.app.snapshot?.trajectory;
    if (!packed) return null;
    return {
      format: 'hedgehog-trajectory',
      version: 1,
      fps: packed.fps,
      end: packed.end,
      frames: framesFromFlat(packed.frames, packed.frameCount),
    };
  }

  exportTrajectory(kind: 'csv' | 'json' | 'glb'): void {
    const trajectory = this.trajectory();
    if (!trajectory) return;
    const stem = fileStem(this.app.snapshot?.name ?? 'design', 'design');
    try {
      if (kind === 'csv') download(`${stem}.csv`, trajectoryToCsv(trajectory), 'text/csv');
      else if (kind === 'json') {
        download(`${stem}.trajectory.json`, trajectoryToJson(trajectory), 'application/json');
      } else {
        const mesh = this.app.loaded?.mesh ?? null;
        const bytes = motionToGlb(mesh, trajectory, { name: this.app.snapshot?.name });
        download(`${stem}.glb`, bytes, 'model/gltf-binary');
      }
    } catch (error) {
      this.app.messages.error(`The export failed: ${describeError(error)}`);
    }
  }

  private buildButtons(): void {
    const toolbar = document.getElementById('toolbar');
    if (!toolbar) return;
    const input = fileInput('file-input', '.json,application/json', (files) => {
      void this.openFiles(files);
    });
    const meshInput = fileInput('mesh-input', '.obj,.stl,.glb,.gltf', ([file]) => {
      void this.importMesh(file);
    });
    // "Copy link" on the toolbar; files and exports in a small "File" menu beside it.
    const menu = document.createElement('details');
    menu.className = 'file-menu';
    menu.id = 'file-menu';
    const summary = document.createElement('summary');
    summary.textContent = 'File';
    summary.title = 'Open, save and export (you can also drop a design file on the page)';
    const items = document.createElement('div');
    items.className = 'file-menu-items';
    this.menu = menu;
    this.menuItems = items;
    const item = (id: string, label: string, title: string, run: () => void) =>
      this.menuItem(id, label, title, run);
    items.append(
      item('open-file', 'Open design…', 'Open a design file (or drop it on the page)', () =>
        input.click(),
      ),
      item(
        'import-mesh',
        'Import mesh…',
        'Make a design of your own object: an OBJ, STL, glTF or .glb file (or drop it on the page)',
        () => meshInput.click(),
      ),
      item('save-file', 'Save design', 'Save the design file (JSON, with its history)', () => {
        void this.saveDesign();
      }),
      item('export-csv', 'Export fall (CSV)', 'The fall, frame by frame', () =>
        this.exportTrajectory('csv'),
      ),
      item('export-json', 'Export fall (JSON)', 'The fall, frame by frame', () =>
        this.exportTrajectory('json'),
      ),
      item('export-glb', 'Export animation (.glb)', 'The body falling, as a glTF animation', () =>
        this.exportTrajectory('glb'),
      ),
    );
    menu.append(summary, items);
    document.addEventListener('pointerdown', (event) => {
      if (menu.open && !menu.contains(event.target as Node)) menu.open = false;
    });
    const group = document.createElement('div');
    group.className = 'group';
    group.append(
      input,
      meshInput,
      button('copy-link', 'Copy link', 'Copy a link holding the design and its history', () => {
        void this.copyLink();
      }),
      menu,
    );
    toolbar.insertBefore(group, toolbar.querySelector('.spacer'));
  }

  /** A File menu item: it closes the menu and runs. */
  menuItem(id: string, label: string, title: string, run: () => void): HTMLButtonElement {
    return button(id, label, title, () => {
      if (this.menu) this.menu.open = false;
      run();
    });
  }

  /** Appends items (and rules, hidden inputs) to the File menu. */
  addMenuItems(...nodes: HTMLElement[]): void {
    this.menuItems?.append(...nodes);
  }

  private installDrop(): void {
    window.addEventListener('dragover', (event) => {
      if (event.dataTransfer?.types.includes('Files')) event.preventDefault();
    });
    window.addEventListener('drop', (event) => {
      const files = Array.from(event.dataTransfer?.files ?? []);
      if (files.length === 0) return;
      event.preventDefault();
      void this.openFiles(files);
    });
  }
}

/** The imported mesh the autosave holds, if any. */
function savedMesh(): SavedMesh | null {
  try {
    const raw = localStorage.getItem(AUTOSAVE_KEY);
    const mesh = raw === null ? undefined : (JSON.parse(raw) as { mesh?: SavedMesh }).mesh;
    return mesh && typeof mesh.name === 'string' && typeof mesh.data === 'object' ? mesh : null;
  } catch {
    return null;
  }
}

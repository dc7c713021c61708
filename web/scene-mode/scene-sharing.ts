// A scene leaving and entering the page: scene files (open with the design files they name,
// save, drop), the run's exports (the CLI's writers: .glb, .usdz, .usda, JSON, CSV), scene
// links (#s=…) and the autosave, and their items in the File menu. The scene itself is the
// mode's (scene-mode.ts): this module reads its committed file and asks it to open another.
import { describeError, InputError } from '../design/errors.js';
import { parseJsonText } from '../design/json-text.js';
import { PRESET_NAMES } from '../design/presets.js';
import { download, fileInput, fileStem } from '../dom/dom.js';
import type { EditorHost } from '../host/editor-host.js';
import { openedDesignFiles } from '../scene/design-files.js';
import type { SceneRun } from '../scene/run.js';
import type { SceneDocument, SceneFile } from '../scene/scene-document.js';
import { sceneFileJson } from '../scene/scene-document.js';
import type { DesignFiles } from '../scene/validate.js';
import {
  decodeSceneLink,
  encodeSceneLink,
  sceneLinkFromFragment,
  sceneLinkUrl,
} from '../share/scene-link.js';
import {
  sceneResultCsv,
  sceneResultGlb,
  sceneResultJson,
  sceneResultUsdaChunks,
} from '../share/scene-outputs.js';
import { usdzEntryName, usdzPackage } from '../share/usdz.js';
import { fileOfParsed, isSceneFile, readDesignFile } from './scene-files.js';
import type { ScenePool } from './scene-pool.js';

/** Where the scene is autosaved (its link). */
export const SCENE_AUTOSAVE_KEY = 'hedgehog.scene.v1';

/** What the sharing needs of the scene mode. */
export interface SceneOwner {
  readonly doc: SceneDocument;
  readonly pool: ScenePool;
  /** The run of the committed scene (simulated first where it is not current). */
  currentRun(): Promise<SceneRun | null>;
  /** Opens `file` as the scene, one step labelled `label`; false (a message) where refused. */
  openScene(label: string, file: SceneFile): boolean;
}

export class SceneSharing {
  private autosaveTimer: ReturnType<typeof setTimeout> | undefined;

  constructor(
    private readonly host: EditorHost,
    private readonly scene: SceneOwner,
  ) {}

  async exportScene(kind: 'glb' | 'json' | 'csv' | 'usda' | 'usdz'): Promise<void> {
    const run = await this.scene.currentRun();
    if (!run) return;
    const stem = fileStem(this.scene.doc.committed.name, 'scene');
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
      this.host.messages.error(`The scene export failed: ${describeError(error)}`);
    }
  }

  saveScene(): void {
    const file = this.scene.doc.committed;
    download(`${fileStem(file.name, 'scene')}.scene.json`, sceneFileJson(file), 'application/json');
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
      this.host.messages.error(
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
    this.host.messages.error(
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
    if (!this.scene.openScene(`opened ${fileName}`, file)) return false;
    this.host.messages.info(`Opened the scene ${fileName}${opened}.`);
    return true;
  }

  /** The scene's link text. */
  async linkText(file = this.scene.doc.committed): Promise<string> {
    const origins = file.designs.length
      ? await this.scene.pool.call('presetOrigins', {
          designs: file.designs.map((d) => d.design),
        })
      : [];
    return encodeSceneLink(file, origins);
  }

  async copyLink(): Promise<void> {
    if (this.scene.doc.committed.designs.length === 0) {
      this.host.messages.error('The scene has no design yet: there is nothing to link.');
      return;
    }
    let url: string;
    try {
      url = sceneLinkUrl(location.href, await this.linkText());
    } catch (error) {
      this.host.messages.error(`No scene link could be made: ${describeError(error)}`);
      return;
    }
    const { kb, copied } = await this.host.putLink(url);
    this.host.messages.info(
      copied
        ? `Scene link copied (${kb} KB): the settings and every design with its history.`
        : `The scene link (${kb} KB) is in the address bar.`,
    );
  }

  /** Opens a scene link; false (a message, the scene unchanged) for a bad one. */
  async openLink(text: string, autosaved = false): Promise<boolean> {
    const decoded = decodeSceneLink(text);
    if (!decoded.ok) {
      if (!autosaved) this.host.messages.error(`${decoded.message} The scene is unchanged.`);
      return false;
    }
    const { settings, designs } = decoded.content;
    try {
      const opened = await this.scene.pool.call('openLinks', {
        links: designs.map((d) => d.link),
      });
      const file: SceneFile = {
        ...settings,
        designs: opened.map((design, j) => ({
          design,
          weight: designs[j].weight,
          ...(designs[j].material ? { material: designs[j].material } : {}),
        })),
      };
      this.scene.doc.replace(autosaved ? 'autosaved scene' : 'opened link', file);
      return true;
    } catch (error) {
      if (!autosaved) {
        this.host.messages.error(
          `This scene link cannot be opened: ${describeError(error)}. The scene is unchanged.`,
        );
      }
      return false;
    }
  }

  /** The autosaved scene's link, null where none (or storage is unreadable). */
  autosaved(): string | null {
    try {
      return localStorage.getItem(SCENE_AUTOSAVE_KEY);
    } catch {
      return null;
    }
  }

  forgetAutosave(): void {
    localStorage.removeItem(SCENE_AUTOSAVE_KEY);
  }

  /** Autosaves the committed scene soon (a burst of changes is written once). */
  scheduleAutosave(): void {
    clearTimeout(this.autosaveTimer);
    this.autosaveTimer = setTimeout(() => void this.autosave(), 400);
  }

  private async autosave(): Promise<void> {
    const file = this.scene.doc.committed;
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

  /** The scene's items in the File menu: open, save, the five exports, the link. */
  addMenuItems(): void {
    const input = fileInput(
      'scene-file-input',
      '.json,application/json',
      (files) => {
        void this.openFiles(files).then((taken) => {
          if (!taken) {
            const names = files.map((f) => f.name).join(', ');
            this.host.messages.error(
              `${names}: no scene file (a scene file names "format": "hedgehog-scene"). The scene is unchanged.`,
            );
          }
        });
      },
      true,
    );
    const item = (id: string, label: string, title: string, run: () => void) =>
      this.host.fileMenu.menuItem(id, label, title, run);
    this.host.fileMenu.addMenuItems(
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
}

// What a feature of the editor (explore, the scene mode) is given by the shell: the messages,
// the core's client, the preview and its playback, the designs shown and saved, the File menu
// and the files dropped or opened. `App` (ui/app.ts) implements it; a feature imports this
// interface, never the shell, and subscribes to the shell's events instead of patching them.
import type { Design } from '../design/types.js';
import type { Loaded, Snapshot } from '../design/view-model.js';
import type { Playback } from '../preview/playback.js';
import type { PreviewPanel } from '../preview/preview-panel.js';
import type { Stage } from '../render/stage.js';
import type { CoreClient } from '../worker/client.js';

/** Messages to the user at the bottom of the page (ui/messages.ts). */
export interface HostMessages {
  error(message: string): void;
  info(message: string): void;
}

/** The File menu: a feature's items are made by `menuItem` (it closes the menu) and added. */
export interface FileMenu {
  menuItem(id: string, label: string, title: string, run: () => void): HTMLButtonElement;
  /** Appends items (and rules, hidden inputs) to the menu. */
  addMenuItems(...nodes: HTMLElement[]): void;
}

/**
 * Files opened together (a drop, a file picker): a handler that takes them returns true; one
 * that does not (they are not its kind) false, and the next is asked.
 */
export type FilesHandler = (files: File[]) => Promise<boolean>;

/** Where dropped and picked files go: the handlers first, in order, then the editor's own. */
export interface DropRouter {
  addFilesHandler(handler: FilesHandler): void;
}

/** A design's finished state (autosave and the scene mode follow it). */
export type SavedListener = (design: Design, cursor: number) => void;

export interface EditorHost {
  readonly messages: HostMessages;
  /** The core worker's client (replaced when a crashed worker restarts: read it each time). */
  readonly client: CoreClient;
  /** The one WebGL renderer every view draws with. */
  readonly stage: Stage;
  /** The fall's 3-D preview: its view (camera, container), orbit controls and follow mode. */
  readonly preview: Pick<PreviewPanel, 'view' | 'orbit' | 'follow' | 'setFollow'>;
  readonly playback: Playback;
  /** The snapshot shown now, null before the first. */
  readonly snapshot: Snapshot | null;
  readonly fileMenu: FileMenu;
  readonly drops: DropRouter;
  /** Calls `listener` with every snapshot shown. */
  onSnapshot(listener: (snapshot: Snapshot) => void): void;
  /** Calls `listener` with every finished state's design (all entries) and its cursor. */
  onSaved(listener: SavedListener): void;
  /** Shows the snapshot a request answers (a commit made by the feature). */
  applyAnswer(answer: Promise<Snapshot>): void;
  /** Shows a design the worker has opened. */
  open(loaded: Loaded): void;
  /** Selects the preset a design's mesh names in the preset menu (none: the menu's blank). */
  showPresetOf(design: Pick<Design, 'body'>): void;
  /** Puts a link in the address bar and the clipboard: its size in KB, whether it was copied. */
  putLink(url: string): Promise<{ kb: string; copied: boolean }>;
}

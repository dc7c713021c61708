// The editor's shell: wires the toolbar, the two hedgehog panels, the preview (all drawn by
// the stage's one renderer), parameters and history to the core worker, and applies every
// snapshot the worker answers with.
import type { Design, FieldName, HistoryEntry } from '../design/types.js';
import { HedgehogPanel } from '../editor/hedgehog-panel.js';
import type { PanelSettings, StrokeSink } from '../editor/hedgehog-panel.js';
import type { Tool, ToolName } from '../editor/tools.js';
import { TOOLS, toolNamed } from '../editor/tools.js';
import { PRESET_NAMES } from '../design/presets.js';
import type { SymmetryPlane } from '../editor/mirror.js';
import { mirrorEntry, mirrorMap, SYMMETRIC_ERROR } from '../editor/mirror.js';
import { Playback } from '../preview/playback.js';
import { playbackControls } from '../preview/playback-controls.js';
import { PreviewPanel } from '../preview/preview-panel.js';
import { designWind } from '../preview/wind-indicator.js';
import { SharedBody } from '../render/body-geometry.js';
import { Stage } from '../render/stage.js';
import type { View } from '../render/view.js';
import type { CoreClient } from '../worker/client.js';
import type { Loaded, PreviewSnapshot, Snapshot } from '../design/view-model.js';
import { withPreview } from '../design/view-model.js';
import { HistoryList } from './history-list.js';
import { describeError } from '../design/errors.js';
import type { EditorHost, SavedListener } from '../host/editor-host.js';
import { Messages } from './messages.js';
import type { ParamSet } from './parameters-panel.js';
import { ParametersPanel } from './parameters-panel.js';
import { ShareActions } from './share-actions.js';
import { HELP, installShortcuts } from './shortcuts.js';
import { splitter } from './splitter.js';
import { StatsReadout } from './stats-readout.js';

const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

/** λ slider position x ↔ λ = 10^x (the fit's regularisation spans decades). */
const lambdaOf = (x: number) => Math.round(10 ** x * 1e4) / 1e4;

export class App implements EditorHost {
  /** The one WebGL renderer every view draws with. */
  readonly stage = new Stage();
  readonly panels: Record<FieldName, HedgehogPanel>;
  readonly preview: PreviewPanel;
  readonly playback = new Playback();
  /** The fall's numbers under the preview (descent, sideways, swings, tilt, spin, regime). */
  readonly stats: StatsReadout;
  readonly messages: Messages;
  snapshot: Snapshot | null = null;
  loaded: Loaded | null = null;
  lastCommitted: HistoryEntry | null = null;
  private tool: Tool = toolNamed('scale');
  private lambda = 1;
  private readonly settings: PanelSettings;
  private readonly history: HistoryList;
  private readonly params: ParametersPanel;
  private readonly toolButtons = new Map<ToolName, HTMLButtonElement>();
  private presetTitle = '';
  client: CoreClient;
  /** The last design with all its entries, kept to restore a restarted worker. */
  private backup: { design: Design; cursor: number } | null = null;
  private backupTimer: ReturnType<typeof setTimeout> | undefined;
  restarts = 0;
  /** Called with every finished state's design copy (autosave, the scene mode). */
  private readonly savedListeners: SavedListener[] = [];
  /** Called after a preset loads. */
  onPresetLoaded: ((name: string) => Promise<void>) | null = null;
  /** The mirror option: each stroke is applied also across the body's symmetry plane. */
  mirror = false;
  private symmetry: { plane: SymmetryPlane; map: Int32Array } | null = null;
  /** ms from the page's time origin to the first frame with both hedgehogs and the preview. */
  startupMs: number | null = null;
  private readonly startupDrawn = new Set<View>();
  /** The design's body geometry, one copy for the three views. */
  private readonly body = new SharedBody();
  private measured = 0;
  /** Called with every snapshot shown (the explore views: web/explore). */
  private readonly snapshotListeners: ((snapshot: Snapshot) => void)[] = [];
  /** Links, autosave, design files, exports; the File menu and the drop router. */
  readonly share: ShareActions;

  constructor(private readonly startClient: () => CoreClient) {
    this.client = this.attach(startClient());
    this.messages = new Messages(byId('message'), byId('message-text'), byId('message-close'));
    const brush = byId<HTMLInputElement>('brush');
    this.settings = {
      tool: () => this.tool,
      lambda: () => this.lambda,
      brushRadius: Number(brush.value),
      onBrushRadius: (r) => this.setBrushRadius(r),
      mirrorOf: (i) => (this.mirror && this.symmetry ? this.symmetry.map[i] : -1),
    };
    const sink = (): StrokeSink => ({
      preview: (entry) => this.previewEdit(entry),
      commit: (entry) => this.commitEdit(entry),
      cancel: () => this.run(this.client.cancelPreview()),
    });
    this.panels = {
      force: new HedgehogPanel({
        field: 'force',
        title: 'Force coefficients c<sub>F</sub> <small>(drag, lift)</small>',
        unit: 'm²',
        container: byId('force-view'),
        stage: this.stage,
        sink: sink(),
        settings: this.settings,
      }),
      torque: new HedgehogPanel({
        field: 'torque',
        title: 'Torque coefficients c<sub>T</sub>',
        unit: 'm³',
        container: byId('torque-view'),
        stage: this.stage,
        sink: sink(),
        settings: this.settings,
      }),
    };
    this.preview = new PreviewPanel(byId('preview-view'), this.stage);
    playbackControls(byId('playback'), this.playback, this.preview);
    this.stats = new StatsReadout(byId('playback'));
    this.playback.onChange(() => this.showPlayhead());
    this.history = new HistoryList(byId('history'), (index) => this.run(this.client.jumpTo(index)));
    this.params = new ParametersPanel(
      byId('params'),
      (set, preview) => this.setParams(set, preview),
      (message) => this.messages.error(message),
    );
    this.buildToolbar();
    splitter(byId('splitter'), byId('workspace'));
    installShortcuts({
      undo: () => this.undo(),
      redo: () => this.redo(),
      tool: (key) => {
        const tool = TOOLS.find((t) => t.key === key);
        if (tool) this.selectTool(tool.name);
        return tool !== undefined;
      },
      brush: (factor) => this.setBrushRadius(this.settings.brushRadius * factor),
      mirror: () => this.setMirror(!this.mirror),
      playPause: () => this.playback.toggle(),
      escape: () => {
        for (const panel of Object.values(this.panels)) {
          if (panel.stroking) panel.cancelStroke();
          else panel.clearSelection();
        }
        byId('help').hidden = true;
      },
      help: () => (byId('help').hidden = !byId('help').hidden),
    });
    this.share = new ShareActions(this);
    this.installFrames();
  }

  get fileMenu(): ShareActions {
    return this.share;
  }

  get drops(): ShareActions {
    return this.share;
  }

  putLink(url: string): Promise<{ kb: string; copied: boolean }> {
    return this.share.putLink(url);
  }

  onSnapshot(listener: (snapshot: Snapshot) => void): void {
    this.snapshotListeners.push(listener);
  }

  onSaved(listener: SavedListener): void {
    this.savedListeners.push(listener);
  }

  /** Opens preset `name`; `requested`: its request to the worker, if already sent. */
  async loadPreset(name: string, requested?: Promise<Loaded>): Promise<void> {
    try {
      const loaded = await (requested ?? this.client.loadPreset(name));
      this.open(loaded);
      this.playback.time = 0;
      this.playback.playing = true;
      byId<HTMLSelectElement>('preset').value = name;
      await this.onPresetLoaded?.(name);
    } catch (error) {
      this.messages.error(`Could not load the preset "${name}": ${describeError(error)}`);
      const current = this.backup?.design.body.mesh;
      if (typeof current === 'string' && current.startsWith('preset:')) {
        byId<HTMLSelectElement>('preset').value = current.slice('preset:'.length);
      }
    }
  }

  /** Shows the preset a design's mesh names in the preset menu (none for an imported mesh). */
  showPresetOf(design: Pick<Design, 'body'>): void {
    const mesh = design.body.mesh;
    if (typeof mesh === 'string' && mesh.startsWith('preset:')) {
      byId<HTMLSelectElement>('preset').value = mesh.slice('preset:'.length);
    } else if (typeof mesh === 'string') {
      byId<HTMLSelectElement>('preset').selectedIndex = -1;
    }
  }

  /** Shows a design the worker has opened (a preset, a file, a link). */
  open(loaded: Loaded): void {
    this.loaded = loaded;
    this.presetTitle = loaded.snapshot.name;
    const body = this.body.of(loaded.mesh);
    (['force', 'torque'] as const).forEach((field) =>
      this.panels[field].load(loaded.directions, body, loaded.originScale[field]),
    );
    this.preview.setBody(body);
    this.findSymmetry(loaded);
    this.snapshot = null;
    this.lastCommitted = null;
    this.apply(loaded.snapshot);
  }

  private attach(client: CoreClient): CoreClient {
    client.onFailure = (error) => void this.restart(error.message);
    return client;
  }

  /**
   * A crashed or hung worker: a new one, given the last design and its whole history, so
   * that the views come back as they were without a reload.
   */
  private async restart(reason: string): Promise<void> {
    for (const panel of Object.values(this.panels)) panel.cancelStroke();
    this.messages.error(`The aerodynamics core stopped (${reason}); restarting it…`);
    this.restarts += 1;
    const client = this.attach(this.startClient());
    this.client = client;
    try {
      await client.whenReady();
      const saved = this.backup;
      const loaded = saved
        ? await client.openDesign(saved.design, saved.cursor)
        : await client.loadPreset(byId<HTMLSelectElement>('preset').value);
      const time = this.playback.time;
      this.open(loaded);
      this.playback.seek(time);
      this.messages.info('The core was restarted; your design and its history are back.');
    } catch (error) {
      if (client === this.client)
        this.messages.error(`The core could not be restarted: ${describeError(error)}`);
    }
  }

  /** Asks the worker for a copy of the design soon after a change (for a restart). */
  private scheduleBackup(): void {
    clearTimeout(this.backupTimer);
    this.backupTimer = setTimeout(() => {
      const client = this.client;
      client.getDesign(true).then(
        (copy) => {
          if (client !== this.client) return;
          this.backup = copy;
          for (const listener of this.savedListeners) listener(copy.design, copy.cursor);
        },
        () => undefined,
      );
    }, 150);
  }

  undo(): void {
    // A value still being typed is committed first, so that undo gives back the one before.
    if (this.params.commitPending()) this.run(this.client.undo());
    else if (this.snapshot && this.snapshot.history.cursor > 0) this.run(this.client.undo());
  }

  redo(): void {
    const h = this.snapshot?.history;
    if (h && h.cursor < h.entries.length) this.run(this.client.redo());
  }

  selectTool(name: ToolName): void {
    this.tool = toolNamed(name);
    for (const [n, button] of this.toolButtons)
      button.setAttribute('aria-checked', String(n === name));
  }

  /** Turns the mirror option on or off (the button, the I key). */
  setMirror(on: boolean): void {
    this.mirror = on && this.symmetry !== null;
    byId('mirror').setAttribute('aria-pressed', String(this.mirror));
    for (const panel of Object.values(this.panels)) panel.refresh();
  }

  /** The body's mirror plane and the mirror image of each sample (none without a mesh). */
  private findSymmetry(loaded: Loaded): void {
    const plane = loaded.symmetry;
    this.symmetry = plane ? { plane, map: mirrorMap(loaded.directions, plane.normal) } : null;
    const button = byId<HTMLButtonElement>('mirror');
    button.disabled = plane === null;
    const how =
      plane === null
        ? 'this design has no mesh to find a symmetry plane in'
        : plane.error <= SYMMETRIC_ERROR
          ? `the body's symmetry plane ${plane.name}`
          : `the plane ${plane.name}, where the body is nearly symmetric (${(100 * plane.error).toFixed(1)}% off)`;
    button.title = `Mirror (I): apply each edit also across ${how}`;
    this.setMirror(this.mirror);
  }

  symmetryView(): { normal: number[]; error: number; name: string; map: number[] } | null {
    const s = this.symmetry;
    return s && { ...s.plane, normal: [...s.plane.normal], map: Array.from(s.map) };
  }

  /** The mirrored copy of a stroke's entry, where the mirror option is on. */
  private mirroredOf(entry: HistoryEntry): HistoryEntry | undefined {
    if (!this.mirror || !this.symmetry) return undefined;
    return mirrorEntry(entry, this.symmetry.plane.normal, this.symmetry.map) ?? undefined;
  }

  private previewEdit(entry: HistoryEntry): void {
    const sent = performance.now();
    this.client.preview(entry, this.mirroredOf(entry)).then(
      (snapshot) => {
        if (!snapshot) return;
        this.apply(snapshot);
        // Pointer event to new arrows and fall applied on the main thread (the benchmark's).
        if (++this.measured % 1000 === 0) performance.clearMeasures('hedgehog:edit-roundtrip');
        performance.measure('hedgehog:edit-roundtrip', { start: sent, end: performance.now() });
      },
      (error: unknown) => this.messages.error(`Edit refused: ${describeError(error)}`),
    );
  }

  commitEdit(entry: HistoryEntry): void {
    this.client.commit(entry, this.mirroredOf(entry)).then(
      (snapshot) => {
        this.lastCommitted = entry;
        this.apply(snapshot);
      },
      (error: unknown) => {
        this.messages.error(`Edit refused: ${describeError(error)}; the design is unchanged`);
        this.run(this.client.cancelPreview());
      },
    );
  }

  /** A change of parameters: one history entry; a preview (a drag under way) is not kept. */
  private setParams(set: ParamSet, preview = false): void {
    if (preview) {
      // A value on its way (typed, a spinner held) may not be valid yet: its commit says why.
      this.client.setParams(set, true).then(
        (snapshot) => this.apply(snapshot),
        () => undefined,
      );
      return;
    }
    this.run(this.client.setParams(set));
  }

  /** Applies an answer asked of the worker elsewhere (web/explore's commits), as run does. */
  applyAnswer(request: Promise<Snapshot>): void {
    this.run(request);
  }

  /** Applies a worker answer, or shows its error (the design stays as it was). */
  private run(request: Promise<Snapshot>): void {
    request.then(
      (snapshot) => this.apply(snapshot),
      (error: unknown) => {
        this.messages.error(describeError(error));
        if (this.snapshot) this.showSnapshot(this.snapshot);
      },
    );
  }

  /** Shows a worker answer; a preview's (only what it changes) on the last full snapshot. */
  private apply(answer: Snapshot | PreviewSnapshot): void {
    if (this.snapshot && answer.revision < this.snapshot.revision) return;
    let snapshot: Snapshot;
    if ('history' in answer) {
      snapshot = answer;
    } else {
      if (!this.snapshot) return;
      snapshot = withPreview(this.snapshot, answer);
    }
    this.snapshot = snapshot;
    this.showSnapshot(snapshot);
  }

  private showSnapshot(snapshot: Snapshot): void {
    this.panels.force.setArrows(snapshot.arrows.force);
    this.panels.torque.setArrows(snapshot.arrows.torque);
    const trajectory = snapshot.trajectory;
    this.playback.setTrajectory(trajectory.frameCount, trajectory.fps);
    this.stats.update(trajectory, snapshot.params);
    this.preview.setWind(designWind(snapshot.params.air, snapshot.params.sim.start));
    this.preview.setTrajectory(trajectory, this.playback.frame);
    for (const panel of Object.values(this.panels)) {
      panel.setWindPath(trajectory.frames, trajectory.frameCount);
    }
    this.showPlayhead();
    // Nothing is drawn before the first design (the loading message covers the views): the
    // first draw waits for it rather than drawing empty views on the startup's critical path.
    this.stage.startDrawing();
    for (const listener of this.snapshotListeners) listener(snapshot);
    if (!snapshot.preview) {
      this.scheduleBackup();
      this.history.show(snapshot.history, this.presetTitle, snapshot.params.sim.ground);
      if (trajectory.end === 'diverged') this.messages.error(divergedMessage(trajectory));
      this.params.show(snapshot.params, snapshot.history);
      byId<HTMLButtonElement>('undo').disabled = snapshot.history.cursor === 0;
      byId<HTMLButtonElement>('redo').disabled =
        snapshot.history.cursor >= snapshot.history.entries.length;
      this.lambda = snapshot.params.lambda;
      this.showLambda();
    }
    const end = {
      ground: 'lands',
      duration: 'still falling at the end',
      diverged: 'diverged',
      rest: 'comes to rest',
    }[trajectory.end];
    const last = trajectory.frameCount - 1;
    this.preview.summary(
      `${(last / trajectory.fps || 0).toFixed(2)} s · ${end}${snapshot.preview ? ' · preview' : ''}`,
    );
  }

  private showPlayhead(): void {
    const frame = this.playback.frame;
    this.preview.showFrame(frame);
    for (const panel of Object.values(this.panels)) panel.setPlayhead(frame);
  }

  private setBrushRadius(radius: number): void {
    const r = Math.round(Math.max(6, Math.min(240, radius)));
    byId<HTMLInputElement>('brush').value = String(r);
    byId('brush-value').textContent = `${r} px`;
    for (const panel of Object.values(this.panels)) panel.setBrushRadius(r);
  }

  private showLambda(): void {
    const slider = byId<HTMLInputElement>('lambda');
    if (document.activeElement !== slider)
      slider.value = String(Math.log10(Math.max(1e-2, this.lambda)));
    byId('lambda-value').textContent = this.lambda.toFixed(2);
  }

  private buildToolbar(): void {
    const presets = byId<HTMLSelectElement>('preset');
    for (const name of PRESET_NAMES) presets.add(new Option(name, name));
    presets.addEventListener('change', () => void this.loadPreset(presets.value));
    const tools = byId('tools');
    for (const tool of TOOLS) {
      const button = document.createElement('button');
      button.textContent = tool.label;
      button.title = tool.tooltip;
      button.setAttribute('role', 'radio');
      button.dataset.tool = tool.name;
      button.addEventListener('click', () => this.selectTool(tool.name));
      tools.append(button);
      this.toolButtons.set(tool.name, button);
    }
    this.selectTool('scale');
    const brush = byId<HTMLInputElement>('brush');
    brush.addEventListener('input', () => this.setBrushRadius(Number(brush.value)));
    const lambda = byId<HTMLInputElement>('lambda');
    lambda.addEventListener('input', () => {
      byId('lambda-value').textContent = lambdaOf(Number(lambda.value)).toFixed(2);
    });
    lambda.addEventListener('change', () => {
      this.lambda = lambdaOf(Number(lambda.value));
      this.setParams({ lambda: this.lambda });
    });
    byId('mirror').addEventListener('click', () => this.setMirror(!this.mirror));
    byId('undo').addEventListener('click', () => this.undo());
    byId('redo').addEventListener('click', () => this.redo());
    const help = byId('help');
    byId('help-list').replaceChildren(
      ...HELP.flatMap(([keys, what]) => {
        const dt = document.createElement('dt');
        dt.textContent = keys;
        const dd = document.createElement('dd');
        dd.textContent = what;
        return [dt, dd];
      }),
    );
    byId('help-button').addEventListener('click', () => (help.hidden = !help.hidden));
    byId('help-close').addEventListener('click', () => (help.hidden = true));
    help.addEventListener('click', (e) => {
      if (e.target === help) help.hidden = true;
    });
  }

  /** The stage's frames: the playhead advances; the first frame with all three views is marked. */
  private installFrames(): void {
    this.stage.animate((seconds) => {
      this.playback.advance(seconds);
      return this.playback.playing;
    });
    this.playback.onChange(() => this.stage.wake());
    this.stage.onDrawn((drawn) => {
      if (this.startupMs !== null) return;
      for (const view of drawn) this.startupDrawn.add(view);
      if (this.startupDrawn.size === 3) {
        this.startupMs = performance.now();
        performance.mark('hedgehog:first-frame');
      }
    });
  }
}

/** Why the fall stopped early, as the editor says it (the core's reason where it gave one). */
function divergedMessage(trajectory: Snapshot['trajectory']): string {
  const t = trajectory.frameCount > 0 ? (trajectory.frameCount - 1) / trajectory.fps : 0;
  const why = trajectory.note ?? `diverged after ${t.toFixed(2)} s (the motion is not finite)`;
  return `The fall ${why}. Undo the last change or adjust the parameters.`;
}

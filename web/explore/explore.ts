// "Explore and steer" (issue 10) in the editor: the Variations view (many worlds from
// perturbed starts, in the preview: variations.ts), the plots under it, "land here" (a click
// on the ground) and "follow a path" (a CSV dropped on the preview, or File ▾ → Follow path…:
// steering.ts; or a path drawn over the preview with "Draw path": path-drawing.ts). The
// solves run on the solve worker (solve-client.ts); their answers are committed through the
// core worker's design document (design-solves.ts: one undo step, refused if the design
// changed meanwhile), so undo, links and autosave take them as any edit. This module puts
// the parts together: the bar (explore-toolbar.ts), which mode a click means, the pointer
// and the drop.
import type { EditorHost } from '../host/editor-host.js';
import './explore.css';
import { buildExploreToolbar } from './explore-toolbar.js';
import type { ExploreUi } from './explore-toolbar.js';
import { PathDrawing, viewPoint } from './path-drawing.js';
import { PlotsPanel } from './plots-panel.js';
import { SolveClient } from './solve-client.js';
import type { FollowAnswer, LandAnswer } from './solve-protocol.js';
import { groundPoint, SteerMarks } from './steer-marks.js';
import { Steering } from './steering.js';
import { Variations } from './variations.js';
import { VariationsOverlay } from './variations-overlay.js';

/** CSS px: a press that moved less than this is a click (else the camera was orbited). */
const CLICK_SLOP = 5;
/** m: the drawn ground's half-size; a target beyond it is off the ground. */
const GROUND_HALF = 30;

export class Explore {
  readonly overlay: VariationsOverlay;
  readonly plots: PlotsPanel;
  readonly marks: SteerMarks;
  readonly solver = new SolveClient();
  readonly variations: Variations;
  readonly steering: Steering;
  readonly drawing: PathDrawing;
  private landArmed = false;
  private drawArmed = false;
  private readonly ui: ExploreUi;

  constructor(private readonly host: EditorHost) {
    const view = host.preview.view;
    this.overlay = new VariationsOverlay(view);
    this.marks = new SteerMarks(view);
    const panel = view.container.parentElement as HTMLElement;
    const { ui, spread } = buildExploreToolbar(panel, view.container, {
      messages: host.messages,
      spreadChanged: () => this.variations.schedule(),
      followFile: (file) => void this.followFile(file),
    });
    this.ui = ui;
    this.plots = new PlotsPanel(panel);
    this.variations = new Variations(host, this.solver, this.overlay, this.plots, ui, spread);
    // Ending the worker for a cancel ends the variations' round too: work them out again.
    this.steering = new Steering(host, this.solver, this.marks, ui, () => {
      if (this.variations.visible && !this.variations.working) this.variations.schedule(0);
    });
    this.drawing = new PathDrawing(
      host,
      this.marks,
      (csv, name) => this.steering.followText(csv, name),
      () => this.armDraw(false),
    );

    ui.variations.addEventListener('click', () => this.setVariations(!this.overlay.visible));
    ui.land.addEventListener('click', () => this.armLand(!this.landArmed));
    ui.draw.addEventListener('click', () => this.armDraw(!this.drawArmed));
    ui.cancel.addEventListener('click', () => this.cancel());
    this.installPointer();
    this.installDrop();
    // "Follow path…" in the File menu too.
    host.fileMenu.addMenuItems(
      host.fileMenu.menuItem(
        'follow-path-menu',
        'Follow path…',
        'Fit the design to follow a target path (CSV)',
        () => this.ui.fileInput.click(),
      ),
    );
    host.onSnapshot((snapshot) => {
      this.plots.setTrajectory(snapshot.trajectory, snapshot.params.initial.position);
      this.variations.snapshotShown(snapshot);
    });
    host.playback.onChange(() => this.plots.setPlayhead(host.playback.time));
  }

  setVariations(on: boolean): void {
    if (on) this.showWholeFall();
    this.variations.setVisible(on);
  }

  armLand(on: boolean): void {
    if (on && this.drawArmed) this.armDraw(false);
    this.landArmed = on;
    this.ui.land.setAttribute('aria-pressed', String(on));
    this.host.preview.view.container.classList.toggle('explore-aiming', on);
    if (on) this.showWholeFall();
    this.steering.status(on ? 'Click on the ground where it should land (Esc: stop).' : '');
  }

  /** Turns "Draw path" on or off (off abandons a stroke under way). */
  armDraw(on: boolean): void {
    if (on && this.landArmed) this.armLand(false);
    if (!on && this.drawing.drawing()) this.drawing.end(false);
    this.drawArmed = on;
    this.ui.draw.setAttribute('aria-pressed', String(on));
    this.host.preview.view.container.classList.toggle('explore-aiming', on);
    if (on) this.showWholeFall();
    this.steering.status(on ? 'Drag down from where it starts to draw its path (Esc: stop).' : '');
  }

  get isDrawArmed(): boolean {
    return this.drawArmed;
  }

  landAt(x: number, z: number, time?: number): Promise<LandAnswer | null> {
    return this.steering.landAt(x, z, time);
  }

  followFile(file: File): Promise<FollowAnswer | null> {
    return this.steering.followFile(file);
  }

  followText(csv: string, name?: string): Promise<FollowAnswer | null> {
    return this.steering.followText(csv, name);
  }

  /** Cancels the land or follow solve under way, or the variations being worked out. */
  cancel(): void {
    this.steering.cancel();
    this.variations.cancel();
  }

  /** The camera frames the whole fall (the playback bar's "follow" box unticked with it). */
  private showWholeFall(): void {
    if (!this.host.preview.follow) return;
    const boxes = document.querySelectorAll<HTMLInputElement>('#playback label input');
    const follow = [...boxes].find((b) => b.parentElement?.textContent?.trim() === 'follow');
    if (follow) follow.click();
    else this.host.preview.setFollow(false);
  }

  private installPointer(): void {
    const view = this.host.preview.view;
    const surface = view.surface;
    let down: { x: number; y: number } | null = null;
    surface.addEventListener('pointerdown', (e) => {
      if (e.button === 0 && !this.drawArmed) down = viewPoint(view, e);
    });
    // "Draw path": the press is taken before the orbit controls see it (capture, on the
    // container), so they are off for the whole stroke.
    view.container.addEventListener(
      'pointerdown',
      (e) => {
        if (this.drawArmed && e.button === 0 && !this.drawing.drawing() && e.target === surface) {
          this.drawing.begin(e);
        }
      },
      { capture: true },
    );
    surface.addEventListener('pointermove', (e) => {
      if (this.drawing.drawing(e.pointerId)) this.drawing.extend(e);
    });
    const strokeEnds = (follow: boolean) => (e: PointerEvent) => {
      if (this.drawing.drawing(e.pointerId)) this.drawing.end(follow);
    };
    surface.addEventListener('pointerup', strokeEnds(true));
    surface.addEventListener('pointercancel', strokeEnds(false));
    surface.addEventListener('pointermove', (e) => {
      if (!this.overlay.visible || e.buttons !== 0) return;
      const p = viewPoint(view, e);
      const i = this.overlay.pick(p.x, p.y);
      if (i !== this.overlay.highlighted) this.overlay.highlight(i);
      surface.style.cursor = i >= 0 || this.landArmed ? 'pointer' : '';
    });
    surface.addEventListener('pointerup', (e) => {
      const p = viewPoint(view, e);
      const start = down;
      down = null;
      if (!start || Math.hypot(p.x - start.x, p.y - start.y) > CLICK_SLOP) return;
      if (this.landArmed) {
        void this.clickGround(p.x, p.y);
        return;
      }
      if (this.overlay.visible) {
        const i = this.overlay.pick(p.x, p.y);
        if (i >= 0) void this.variations.adopt(i);
      }
    });
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.landArmed) this.armLand(false);
      if (e.key === 'Escape' && this.drawArmed) this.armDraw(false);
    });
  }

  private async clickGround(x: number, y: number): Promise<void> {
    const ground = this.host.snapshot?.params.sim.ground ?? 0;
    const hit = groundPoint(this.host.preview.view, x, y, ground);
    if (!hit || Math.abs(hit.x) > GROUND_HALF || Math.abs(hit.z) > GROUND_HALF) {
      this.host.messages.error('That point is not on the ground: click on the ground plane.');
      return;
    }
    const text = this.ui.landTime.value.trim();
    const time = text === '' ? undefined : Number(text);
    if (time !== undefined && !(Number.isFinite(time) && time > 0)) {
      this.host.messages.error(`Landing time "${text}": a positive number of seconds, or empty.`);
      return;
    }
    this.armLand(false);
    await this.steering.landAt(hit.x, hit.z, time);
  }

  private installDrop(): void {
    const container = this.host.preview.view.container;
    container.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
    });
    container.addEventListener('drop', (e) => {
      const file = e.dataTransfer?.files[0];
      if (!file || !/\.csv$/i.test(file.name)) return; // a design or a mesh: the page's drop
      e.preventDefault();
      e.stopPropagation();
      void this.steering.followFile(file);
    });
  }
}

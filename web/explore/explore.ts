// "Explore and steer" (issue 10) in the editor: the Variations view (many worlds from
// perturbed starts, in the preview), the plots under it, "land here" (a click on the ground)
// and "follow a path" (a CSV dropped on the preview, or File ▾ → Follow path…, or a path drawn
// over the preview with "Draw path": path-sketch.ts times it by the fall). The solves run
// on the solve worker (solve-client.ts); their answers are committed through the core
// worker's design document (`commitEntries`: one undo step, refused if the design changed
// meanwhile), so undo, links and autosave take them as any edit.
import { Vector3 } from 'three';
import { FRAME_OFFSETS } from '../design/trajectory.js';
import type { Snapshot } from '../design/view-model.js';
import type { Progress } from '../steer/budget.js';
import { describeError } from '../design/errors.js';
import type { EditorHost } from '../host/editor-host.js';
import { checkPathStart, parseTargetPath } from '../steer/path-csv.js';
import './explore.css';
import { adoptionSet } from './ensemble-worlds.js';
import { facingNormal, heightClock, pathCsv, rayOnPlane, sketchPath } from './path-sketch.js';
import type { PathRow, Vec3 } from './path-sketch.js';
import { PlotsPanel } from './plots-panel.js';
import { SolveCancelledError, SolveClient } from './solve-client.js';
import type { SolveJob } from './solve-client.js';
import type {
  EnsembleAnswer,
  EnsembleArgs,
  FollowAnswer,
  LandAnswer,
  SolveInput,
} from './solve-protocol.js';
import { groundPoint, SteerMarks, viewRay } from './steer-marks.js';
import { VariationsOverlay } from './variations-overlay.js';
import { button, element, fileInput as makeFileInput } from '../dom/dom.js';

export const ENSEMBLE_COUNT = 32;
/** ms after the last change before the worlds are worked out again. */
const ENSEMBLE_DEBOUNCE_MS = 250;
/** CSS px: a press that moved less than this is a click (else the camera was orbited). */
const CLICK_SLOP = 5;
/** m: the drawn ground's half-size; a target beyond it is off the ground. */
const GROUND_HALF = 30;
/** CSS px: a stroke pressed this close to the fall's start begins exactly at the start. */
const START_SNAP = 12;
export const MAX_PATH_BYTES = 20 * 1024 * 1024;

const SPREAD_SLIDERS = [
  { key: 'tilt', label: 'Tilt', unit: '°', min: 0, max: 45, step: 0.5, value: 15 },
  { key: 'spin', label: 'Spin', unit: 'rad/s', min: 0, max: 5, step: 0.1, value: 1 },
  { key: 'throw', label: 'Throw', unit: 'm/s', min: 0, max: 2, step: 0.05, value: 0.3 },
] as const;

type SpreadKey = (typeof SPREAD_SLIDERS)[number]['key'];

export class Explore {
  readonly overlay: VariationsOverlay;
  readonly plots: PlotsPanel;
  readonly marks: SteerMarks;
  readonly solver = new SolveClient();
  /** The worlds drawn, and the design they were made of. */
  ensemble: { answer: EnsembleAnswer; basis: SolveInput['basis'] } | null = null;
  lastLand: (LandAnswer & { target: { x: number; z: number; time?: number } }) | null = null;
  lastFollow: FollowAnswer | null = null;
  /** The last drawn path handed to the follow solve (its rows), or null. */
  lastSketch: PathRow[] | null = null;
  /** Worlds being worked out, and whether another round is wanted after them. */
  private ensembleJob: SolveJob<EnsembleAnswer> | null = null;
  private ensembleAgain = false;
  private debounce: ReturnType<typeof setTimeout> | undefined;
  /** The one land or follow solve under way. */
  private steering: SolveJob<unknown> | null = null;
  private landArmed = false;
  private drawArmed = false;
  /** The stroke under way: its points (world), the plane drawn on, the orbit's state before. */
  private stroke: {
    pointerId: number;
    points: Vec3[];
    start: Vec3;
    normal: Vec3;
    orbitWas: boolean;
  } | null = null;
  private readonly spread: Record<SpreadKey, number> & { seed: number; gusts: boolean };
  private readonly ui: {
    variations: HTMLButtonElement;
    controls: HTMLDivElement;
    readout: HTMLSpanElement;
    land: HTMLButtonElement;
    draw: HTMLButtonElement;
    landTime: HTMLInputElement;
    status: HTMLSpanElement;
    progress: HTMLProgressElement;
    cancel: HTMLButtonElement;
    fileInput: HTMLInputElement;
  };

  constructor(private readonly host: EditorHost) {
    const view = host.preview.view;
    this.overlay = new VariationsOverlay(view);
    this.marks = new SteerMarks(view);
    this.spread = {
      ...(Object.fromEntries(SPREAD_SLIDERS.map((s) => [s.key, s.value])) as Record<
        SpreadKey,
        number
      >),
      seed: 1,
      gusts: true,
    };
    const panel = view.container.parentElement as HTMLElement;
    const bar = element('div', { className: 'explore-bar', id: 'explore-bar' });
    const variations = element('button', {
      id: 'variations-toggle',
      className: 'toggle',
      textContent: 'Variations',
      title: `Show ${ENSEMBLE_COUNT} falls from slightly different starts (hover one, click to adopt its start)`,
    });
    variations.setAttribute('aria-pressed', 'false');
    const land = element('button', {
      id: 'land-here',
      className: 'toggle',
      textContent: 'Land here',
      title:
        'Then click on the ground: the start (tilt, spin, throw, gust seed; never the release point) is changed so the fall lands there',
    });
    land.setAttribute('aria-pressed', 'false');
    const landTime = element('input', {
      id: 'land-time',
      type: 'number',
      min: '0.05',
      step: '0.1',
      placeholder: 'any',
      title: 'Optional: the time after release at which it should land (s, within 0.1 s)',
    });
    const follow = button(
      'follow-path',
      'Follow path…',
      'A target path as CSV (t,px,py,pz[,qx,qy,qz,qw]); or drop the file on the preview',
      () => fileInput.click(),
    );
    const draw = element('button', {
      id: 'draw-path',
      className: 'toggle',
      textContent: 'Draw path',
      title:
        'Then drag down over the preview from where the fall starts: the path is drawn on the upright plane through the start facing you, timed by the current fall’s heights, and followed (Esc: stop)',
    });
    draw.setAttribute('aria-pressed', 'false');
    const status = element('span', { className: 'explore-status', id: 'explore-status' });
    const progress = element('progress', { id: 'explore-progress', max: 1, value: 0 });
    progress.hidden = true;
    const cancel = element('button', { id: 'explore-cancel', textContent: 'Cancel' });
    cancel.hidden = true;
    const fileInput = makeFileInput('follow-path-input', '.csv,text/csv', ([file]) => {
      void this.followFile(file);
    });
    const at = element(
      'label',
      { className: 'explore-time', title: landTime.title },
      'at',
      landTime,
      's',
    );
    bar.append(variations, land, at, follow, draw, status, progress, cancel, fileInput);

    const controls = element('div', { className: 'explore-variations', id: 'variations-controls' });
    controls.hidden = true;
    for (const s of SPREAD_SLIDERS) {
      const input = element('input', {
        type: 'range',
        min: String(s.min),
        max: String(s.max),
        step: String(s.step),
        value: String(s.value),
      });
      input.dataset.spread = s.key;
      const out = element('output', { textContent: `±${s.value} ${s.unit}` });
      input.addEventListener('input', () => {
        this.spread[s.key] = Number(input.value);
        out.textContent = `±${input.value} ${s.unit}`;
        this.scheduleEnsemble();
      });
      controls.append(
        element(
          'label',
          { title: `Spread of the starts' ${s.label.toLowerCase()}` },
          s.label,
          input,
          out,
        ),
      );
    }
    const seed = element('input', {
      type: 'number',
      min: '0',
      step: '1',
      value: '1',
      id: 'variations-seed',
      title: 'Another seed draws other starts',
    });
    seed.addEventListener('change', () => {
      const v = Number(seed.value);
      if (!Number.isInteger(v) || v < 0 || v >= 2 ** 32) {
        seed.value = String(this.spread.seed);
        host.messages.error('The seed must be a whole number from 0 to 4294967295.');
        return;
      }
      this.spread.seed = v;
      this.scheduleEnsemble();
    });
    const gusts = element('input', { type: 'checkbox', checked: true, id: 'variations-gusts' });
    gusts.addEventListener('change', () => {
      this.spread.gusts = gusts.checked;
      this.scheduleEnsemble();
    });
    const seedLabel = element('label', { title: seed.title }, 'Seed', seed);
    const gustLabel = element(
      'label',
      { title: 'Each variation also gets its own gust seed (only where the design has gusts)' },
      gusts,
      'gust seed',
    );
    const readout = element('span', { className: 'explore-readout', id: 'variations-readout' });
    controls.append(seedLabel, gustLabel, readout);

    const playback = panel.querySelector('.stats-readout') ?? panel.querySelector('#playback');
    (playback ?? view.container).after(bar, controls);
    this.plots = new PlotsPanel(panel);
    this.ui = {
      variations,
      controls,
      readout,
      land,
      draw,
      landTime,
      status,
      progress,
      cancel,
      fileInput,
    };

    variations.addEventListener('click', () => this.setVariations(!this.overlay.visible));
    land.addEventListener('click', () => this.armLand(!this.landArmed));
    draw.addEventListener('click', () => this.armDraw(!this.drawArmed));
    cancel.addEventListener('click', () => this.cancel());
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
    host.onSnapshot((s) => this.snapshotShown(s));
    host.playback.onChange(() => this.plots.setPlayhead(host.playback.time));
  }

  // ---- Variations -------------------------------------------------------------------------

  setVariations(on: boolean): void {
    this.overlay.setVisible(on);
    this.ui.variations.setAttribute('aria-pressed', String(on));
    this.ui.controls.hidden = !on;
    if (on) {
      this.showWholeFall();
      this.scheduleEnsemble(0);
    } else {
      // A round under way is left to finish (ending the worker would end a land or follow
      // solve queued with it); its answer is not drawn while the view is off.
      this.plots.setEnsemble(null);
    }
  }

  private snapshotShown(snapshot: Snapshot): void {
    this.plots.setTrajectory(snapshot.trajectory, snapshot.params.initial.position);
    if (!snapshot.preview && this.overlay.visible) this.scheduleEnsemble();
  }

  private scheduleEnsemble(delay = ENSEMBLE_DEBOUNCE_MS): void {
    clearTimeout(this.debounce);
    this.debounce = setTimeout(() => void this.runEnsemble(), delay);
  }

  /** Works the worlds out for the design at the cursor: one round at a time, the latest wins. */
  private async runEnsemble(): Promise<void> {
    if (!this.overlay.visible) return;
    if (this.ensembleJob) {
      this.ensembleAgain = true;
      return;
    }
    this.ensembleAgain = false;
    const input = await this.solveInput('Variations');
    if (!input) return;
    const args: EnsembleArgs = {
      count: ENSEMBLE_COUNT,
      seed: this.spread.seed,
      spread: {
        tilt: this.spread.tilt,
        spin: this.spread.spin,
        throw: this.spread.throw,
        gusts: this.spread.gusts,
      },
    };
    const job = this.solver.run('ensemble', input, args);
    this.ensembleJob = job;
    this.ui.readout.textContent = 'working out the variations…';
    try {
      const answer = await job.promise;
      this.ensemble = { answer, basis: input.basis };
      if (this.overlay.visible) {
        this.overlay.show(answer);
        this.plots.setEnsemble(answer);
      }
      const cm = (r: number | null) => (r === null ? '–' : `${(100 * r).toFixed(1)} cm`);
      const landed = answer.landings.filter((l) => l !== null).length;
      this.ui.readout.textContent =
        `${landed}/${answer.count} land · half within ${cm(answer.spread.radius_50)}, ` +
        `90% within ${cm(answer.spread.radius_90)} · ${answer.ms.toFixed(0)} ms`;
    } catch (error) {
      if (!(error instanceof SolveCancelledError)) {
        this.host.messages.error(`Variations: ${describeError(error)}`);
      }
      this.ui.readout.textContent = '';
    } finally {
      this.ensembleJob = null;
    }
    if (this.ensembleAgain) void this.runEnsemble();
  }

  /** Makes world i's start the design's: one params entry (undo gives the start back). */
  async adopt(i: number): Promise<boolean> {
    const ensemble = this.ensemble;
    if (!ensemble || i < 0 || i >= ensemble.answer.count) return false;
    if (i === 0) {
      this.host.messages.info('That is the design’s own fall.');
      return false;
    }
    const entries = [{ op: 'params' as const, set: adoptionSet(ensemble.answer, i) }];
    const committed = await this.commit(entries, ensemble.basis, 'Could not adopt the variation: ');
    if (committed) {
      this.host.messages.info(`Adopted variation ${i}'s start (undo gives the previous one back).`);
    }
    return committed;
  }

  // ---- Land here --------------------------------------------------------------------------

  armLand(on: boolean): void {
    if (on && this.drawArmed) this.armDraw(false);
    this.landArmed = on;
    this.ui.land.setAttribute('aria-pressed', String(on));
    this.host.preview.view.container.classList.toggle('explore-aiming', on);
    if (on) this.showWholeFall();
    if (on) this.status('Click on the ground where it should land (Esc: stop).');
    else this.status('');
  }

  /** Solves for a start that lands at (x, z) (and at `time`, s, where given). */
  async landAt(x: number, z: number, time?: number): Promise<LandAnswer | null> {
    if (this.steering) {
      this.host.messages.error('A solve is under way: wait for it or cancel it first.');
      return null;
    }
    const input = await this.solveInput('Land here');
    if (!input) return null;
    const ground = input.design.sim.ground;
    this.marks.setTarget({ x, z }, ground);
    const target = time === undefined ? { x, z } : { x, z, time };
    const job = this.solver.run('land', input, { target }, (p) => this.showProgress(p, 'landing'));
    const answer = await this.steer(job, 'Land here');
    if (!answer) return null;
    this.lastLand = { ...answer, target };
    const at = `(${x.toFixed(2)}, ${z.toFixed(2)})`;
    if (!answer.reached) {
      this.marks.setMiss(answer.landing, ground);
      const closest = answer.landing
        ? `the closest landing found is (${answer.landing.x.toFixed(3)}, ${answer.landing.z.toFixed(3)}) m at ${answer.landing.t.toFixed(2)} s, ${(100 * answer.miss).toFixed(1)} cm off${answer.timeMiss !== null ? ` and ${answer.timeMiss.toFixed(2)} s from the time` : ''}`
        : 'no fall found touches the ground';
      this.host.messages.error(
        `Cannot land at ${at} with tilt, spin, throw and gust seed in their ranges: ${closest}. Nothing changed.`,
      );
      return answer;
    }
    const notes = answer.notes.length ? ` (${answer.notes.join('; ')})` : '';
    if (!answer.set) {
      this.host.messages.info(`It already lands at ${at}: nothing to change.${notes}`);
      return answer;
    }
    const committed = await this.commit([{ op: 'params', set: answer.set }], input.basis);
    if (committed) {
      this.host.messages.info(
        `Lands at ${at}, ${(100 * answer.miss).toFixed(1)} cm off, in ${answer.evaluations} falls (one undoable step).${notes}`,
      );
    }
    return answer;
  }

  // ---- Follow a path ----------------------------------------------------------------------

  async followFile(file: File): Promise<FollowAnswer | null> {
    if (file.size > MAX_PATH_BYTES) {
      this.host.messages.error(
        `${file.name}: larger than ${MAX_PATH_BYTES / 2 ** 20} MB; the design is unchanged.`,
      );
      return null;
    }
    return this.followText(await file.text(), file.name);
  }

  /** Fits the design so its fall follows the path in `csv` (formats.md's columns). */
  async followText(csv: string, name = 'path.csv'): Promise<FollowAnswer | null> {
    if (this.steering) {
      this.host.messages.error('A solve is under way: wait for it or cancel it first.');
      return null;
    }
    const input = await this.solveInput(`Follow ${name}`);
    if (!input) return null;
    const job = this.solver.run('follow', input, { csv, name }, (p) =>
      this.showProgress(p, 'following'),
    );
    const answer = await this.steer(job, `Follow ${name}`);
    if (!answer) return null;
    this.lastFollow = answer;
    this.marks.setPath(answer.position);
    const cm = (m: number) => `${(100 * m).toFixed(1)} cm`;
    const committed = await this.commit(answer.entries, input.basis);
    if (committed) {
      this.host.messages.info(
        `Following ${name}: RMS ${cm(answer.rmsBefore)} → ${cm(answer.rmsAfter)}, ` +
          `${answer.entries.length} history entries (one undo step), ${answer.evaluations} falls.`,
      );
      this.status(`path RMS ${cm(answer.rmsBefore)} → ${cm(answer.rmsAfter)}`);
    }
    return answer;
  }

  get isDrawArmed(): boolean {
    return this.drawArmed;
  }

  // ---- Draw path --------------------------------------------------------------------------

  /** Turns "Draw path" on or off (off abandons a stroke under way). */
  armDraw(on: boolean): void {
    if (on && this.landArmed) this.armLand(false);
    if (!on && this.stroke) this.endStroke(false);
    this.drawArmed = on;
    this.ui.draw.setAttribute('aria-pressed', String(on));
    this.host.preview.view.container.classList.toggle('explore-aiming', on);
    if (on) this.showWholeFall();
    if (on) this.status('Drag down from where it starts to draw its path (Esc: stop).');
    else this.status('');
  }

  /** A left press over the preview with "Draw path" on: a stroke starts, orbiting stops. */
  private beginStroke(e: PointerEvent): void {
    const snapshot = this.host.snapshot;
    const trajectory = snapshot?.trajectory;
    if (!snapshot || !trajectory || trajectory.frameCount < 1) return;
    const camera = this.host.preview.view.camera;
    const look = camera.getWorldDirection(new Vector3());
    const normal = facingNormal([look.x, look.y, look.z]);
    if (!normal) {
      this.host.messages.error(
        'The camera looks straight down: orbit it to look at the fall from the side to draw its path.',
      );
      return;
    }
    const f = trajectory.frames;
    const p = FRAME_OFFSETS.position; // the first frame's
    const start: Vec3 = [f[p], f[p + 1], f[p + 2]];
    const orbit = this.host.preview.orbit;
    this.stroke = {
      pointerId: e.pointerId,
      points: [],
      start,
      normal,
      orbitWas: orbit.enabled,
    };
    orbit.enabled = false;
    try {
      this.host.preview.view.surface.setPointerCapture(e.pointerId);
    } catch {
      // No capture (a synthetic event): the stroke still follows moves over the preview.
    }
    e.preventDefault();
    this.extendStroke(e);
    // Pressed on the body's start: the path starts there (the release point kept).
    const at = this.viewPoint(e);
    const s = this.host.preview.view.toScreen(new Vector3(...start));
    if (Math.hypot(at.x - s.x, at.y - s.y) <= START_SNAP) {
      this.stroke.points[0] = this.stroke.start;
    }
  }

  /** The point under the pointer on the stroke's plane, added to the stroke (drawn live). */
  private extendStroke(e: PointerEvent): void {
    const stroke = this.stroke;
    if (!stroke) return;
    const at = this.viewPoint(e);
    const { origin: o, direction: d } = viewRay(this.host.preview.view, at.x, at.y);
    const p = rayOnPlane([o.x, o.y, o.z], [d.x, d.y, d.z], stroke.start, stroke.normal);
    if (!p) return;
    stroke.points.push(p);
    this.marks.setPath(Float64Array.from(stroke.points.flat()));
  }

  /** Ends the stroke (orbiting as before); `follow`: the drawn path is followed. */
  private endStroke(follow: boolean): void {
    const stroke = this.stroke;
    if (!stroke) return;
    this.stroke = null;
    this.host.preview.orbit.enabled = stroke.orbitWas;
    const surface = this.host.preview.view.surface;
    if (surface.hasPointerCapture(stroke.pointerId)) {
      surface.releasePointerCapture(stroke.pointerId);
    }
    if (!follow) {
      this.marks.setPath(null);
      return;
    }
    void this.followStroke(stroke.points);
  }

  /** The drawn points timed by the current fall, checked as a CSV is, and followed. */
  async followStroke(points: readonly Vec3[]): Promise<FollowAnswer | null> {
    const snapshot = this.host.snapshot;
    if (!snapshot) return null;
    const ground = snapshot.params.sim.ground;
    const t = snapshot.trajectory;
    const sketch = sketchPath(points, heightClock(t.frames, t.frameCount), { ground });
    if (!sketch.ok) {
      this.marks.setPath(null);
      this.host.messages.error(sketch.message);
      return null;
    }
    const csv = pathCsv(sketch.rows);
    try {
      checkPathStart(parseTargetPath(csv, 'drawn path'), ground, 'drawn path');
    } catch (error) {
      this.marks.setPath(null);
      this.host.messages.error(`${describeError(error)}. The design is unchanged.`);
      return null;
    }
    this.lastSketch = sketch.rows;
    this.armDraw(false);
    const answer = await this.followText(csv, 'drawn path');
    if (!answer) this.marks.setPath(null);
    return answer;
  }

  // ---- Shared -----------------------------------------------------------------------------

  /** Cancels the land or follow solve under way, or the variations being worked out. */
  cancel(): void {
    this.steering?.cancel();
    this.ensembleJob?.cancel();
  }

  private async steer<T>(job: SolveJob<T>, what: string): Promise<T | null> {
    this.steering = job as SolveJob<unknown>;
    this.ui.cancel.hidden = false;
    this.ui.progress.hidden = false;
    this.ui.progress.removeAttribute('value');
    this.status(`${what}…`);
    try {
      return await job.promise;
    } catch (error) {
      if (error instanceof SolveCancelledError) {
        this.host.messages.info(`${what}: cancelled; nothing changed.`);
      } else {
        this.host.messages.error(`${what}: ${describeError(error)}. The design is unchanged.`);
      }
      this.marks.setTarget(null);
      return null;
    } finally {
      this.steering = null;
      this.ui.cancel.hidden = true;
      this.ui.progress.hidden = true;
      this.status('');
      // Ending the worker for a cancel ends the variations' round too: work them out again.
      if (this.overlay.visible && !this.ensembleJob) this.scheduleEnsemble(0);
    }
  }

  /** Commits a solve's entries (one undo step) unless the design moved off `basis`. */
  private async commit(
    entries: SolveInput['design']['history'],
    basis: SolveInput['basis'],
    failed = '',
  ): Promise<boolean> {
    try {
      const snapshot = await this.host.client.call('commitEntries', { entries, basis });
      this.host.applyAnswer(Promise.resolve(snapshot));
      return true;
    } catch (error) {
      this.host.messages.error(`${failed}${describeError(error)}`);
      return false;
    }
  }

  /** The design at the cursor from the core worker (null, with a message, on a failure). */
  private async solveInput(what: string): Promise<SolveInput | null> {
    try {
      return await this.host.client.call('solveInput', {});
    } catch (error) {
      this.host.messages.error(`${what}: ${describeError(error)}. The design is unchanged.`);
      return null;
    }
  }

  private showProgress(p: Progress, what: string): void {
    this.ui.progress.value = p.evaluations / p.maxEvaluations;
    const best = Number.isFinite(p.best) ? `, best ${(100 * p.best).toFixed(1)} cm` : '';
    this.status(`${what}: ${p.evaluations} falls${best}`);
  }

  /** The camera frames the whole fall (the playback bar's "follow" box unticked with it). */
  private showWholeFall(): void {
    if (!this.host.preview.follow) return;
    const boxes = document.querySelectorAll<HTMLInputElement>('#playback label input');
    const follow = [...boxes].find((b) => b.parentElement?.textContent?.trim() === 'follow');
    if (follow) follow.click();
    else this.host.preview.setFollow(false);
  }

  private status(text: string): void {
    this.ui.status.textContent = text;
  }

  /** A pointer's position in the preview's CSS px. */
  private viewPoint(e: PointerEvent): { x: number; y: number } {
    const r = this.host.preview.view.container.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  private installPointer(): void {
    const view = this.host.preview.view;
    const surface = view.surface;
    let down: { x: number; y: number } | null = null;
    surface.addEventListener('pointerdown', (e) => {
      if (e.button === 0 && !this.drawArmed) down = this.viewPoint(e);
    });
    // "Draw path": the press is taken before the orbit controls see it (capture, on the
    // container), so they are off for the whole stroke.
    view.container.addEventListener(
      'pointerdown',
      (e) => {
        if (this.drawArmed && e.button === 0 && !this.stroke && e.target === surface) {
          this.beginStroke(e);
        }
      },
      { capture: true },
    );
    surface.addEventListener('pointermove', (e) => {
      if (this.stroke?.pointerId === e.pointerId) this.extendStroke(e);
    });
    const strokeEnds = (follow: boolean) => (e: PointerEvent) => {
      if (this.stroke?.pointerId === e.pointerId) this.endStroke(follow);
    };
    surface.addEventListener('pointerup', strokeEnds(true));
    surface.addEventListener('pointercancel', strokeEnds(false));
    surface.addEventListener('pointermove', (e) => {
      if (!this.overlay.visible || e.buttons !== 0) return;
      const p = this.viewPoint(e);
      const i = this.overlay.pick(p.x, p.y);
      if (i !== this.overlay.highlighted) this.overlay.highlight(i);
      surface.style.cursor = i >= 0 || this.landArmed ? 'pointer' : '';
    });
    surface.addEventListener('pointerup', (e) => {
      const p = this.viewPoint(e);
      const start = down;
      down = null;
      if (!start || Math.hypot(p.x - start.x, p.y - start.y) > CLICK_SLOP) return;
      if (this.landArmed) {
        void this.clickGround(p.x, p.y);
        return;
      }
      if (this.overlay.visible) {
        const i = this.overlay.pick(p.x, p.y);
        if (i >= 0) void this.adopt(i);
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
    await this.landAt(hit.x, hit.z, time);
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
      void this.followFile(file);
    });
  }
}

/** The tests' window on these views (test build only). */
export interface ExploreHook {
  setVariations(on: boolean): void;
  ensemble(): {
    count: number;
    landings: ({ x: number; z: number; t: number } | null)[];
    radius_50: number | null;
    radius_90: number | null;
    ms: number;
    starts: unknown[];
  } | null;
  busy(): number;
  landingOnScreen(i: number): { x: number; y: number } | null;
  highlighted(): number;
  plotPixels(quantity: string): { width: number; height: number; current: number; band: number };
  lastLand(): Explore['lastLand'];
  /** CSS px of the page of a world point in the preview. */
  screenOf(x: number, y: number, z: number): { x: number; y: number };
  lastFollow(): Omit<FollowAnswer, 't' | 'position'> | null;
  /** Whether "Draw path" is on, and the points of the target path drawn in the preview. */
  drawArmed(): boolean;
  pathPoints(): number;
  /** The rows of the last drawn path handed to the follow solve. */
  lastSketch(): PathRow[] | null;
  /** The preview camera's position (an orbit moves it). */
  cameraPosition(): [number, number, number];
}

declare global {
  interface Window {
    __hedgehogExplore?: ExploreHook;
  }
}

export function installExploreHook(explore: Explore): void {
  window.__hedgehogExplore = {
    setVariations: (on) => explore.setVariations(on),
    ensemble: () => {
      const a = explore.ensemble?.answer;
      return a
        ? {
            count: a.count,
            landings: a.landings,
            radius_50: a.spread.radius_50,
            radius_90: a.spread.radius_90,
            ms: a.ms,
            starts: a.starts,
          }
        : null;
    },
    busy: () => explore.solver.busy,
    landingOnScreen: (i) => explore.overlay.landingOnScreen(i),
    highlighted: () => explore.overlay.highlighted,
    plotPixels: (quantity) => {
      const canvas = explore.plots.canvasOf(quantity as never);
      if (!canvas) return { width: 0, height: 0, current: 0, band: 0 };
      const ctx = canvas.getContext('2d') as CanvasRenderingContext2D;
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      let current = 0;
      let band = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b, a] = [data[i], data[i + 1], data[i + 2], data[i + 3]];
        if (a > 0 && r > 150 && g < 110 && b < 90) current++;
        else if (a > 0 && b > r + 25 && b > 60) band++;
      }
      return { width: canvas.width, height: canvas.height, current, band };
    },
    lastLand: () => explore.lastLand,
    screenOf: (x, y, z) => {
      const view = explore.overlay.viewOf();
      const r = view.container.getBoundingClientRect();
      const s = view.toScreen(new Vector3(x, y, z));
      return { x: r.left + s.x, y: r.top + s.y };
    },
    lastFollow: () => {
      const f = explore.lastFollow;
      if (!f) return null;
      return {
        rmsBefore: f.rmsBefore,
        rmsAfter: f.rmsAfter,
        evaluations: f.evaluations,
        entries: f.entries,
        ms: f.ms,
      };
    },
    drawArmed: () => explore.isDrawArmed,
    pathPoints: () => explore.marks.pathPoints,
    lastSketch: () => explore.lastSketch,
    cameraPosition: () => {
      const p = explore.overlay.viewOf().camera.position;
      return [p.x, p.y, p.z];
    },
  };
}

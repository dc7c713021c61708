// The Variations view's work: the worlds (ENSEMBLE_COUNT falls from perturbed starts) worked
// out on the solve worker for the design at the cursor, one round at a time (the latest
// wins, changes debounced), drawn over the preview and in the plots; adopting one world's
// start is one params entry.
import { describeError } from '../design/errors.js';
import type { Snapshot } from '../design/view-model.js';
import type { EditorHost } from '../host/editor-host.js';
import { commitSolve, solveInputOf } from './design-solves.js';
import { adoptionSet } from './ensemble-worlds.js';
import { ENSEMBLE_COUNT } from './explore-toolbar.js';
import type { ExploreUi, Spread } from './explore-toolbar.js';
import type { PlotsPanel } from './plots-panel.js';
import { SolveCancelledError } from './solve-client.js';
import type { SolveClient, SolveJob } from './solve-client.js';
import type { EnsembleAnswer, EnsembleArgs, SolveInput } from './solve-protocol.js';
import type { VariationsOverlay } from './variations-overlay.js';

/** ms after the last change before the worlds are worked out again. */
const ENSEMBLE_DEBOUNCE_MS = 250;

export class Variations {
  /** The worlds drawn, and the design they were made of. */
  ensemble: { answer: EnsembleAnswer; basis: SolveInput['basis'] } | null = null;
  /** Worlds being worked out, and whether another round is wanted after them. */
  private job: SolveJob<EnsembleAnswer> | null = null;
  private again = false;
  private debounce: ReturnType<typeof setTimeout> | undefined;

  constructor(
    private readonly host: EditorHost,
    private readonly solver: SolveClient,
    readonly overlay: VariationsOverlay,
    private readonly plots: PlotsPanel,
    private readonly ui: Pick<ExploreUi, 'variations' | 'controls' | 'readout'>,
    private readonly spread: Spread,
  ) {}

  get visible(): boolean {
    return this.overlay.visible;
  }

  /** Whether a round is being worked out. */
  get working(): boolean {
    return this.job !== null;
  }

  setVisible(on: boolean): void {
    this.overlay.setVisible(on);
    this.ui.variations.setAttribute('aria-pressed', String(on));
    this.ui.controls.hidden = !on;
    if (on) {
      this.schedule(0);
    } else {
      // A round under way is left to finish (ending the worker would end a land or follow
      // solve queued with it); its answer is not drawn while the view is off.
      this.plots.setEnsemble(null);
    }
  }

  /** A snapshot shown: a finished state's worlds are worked out again (when shown). */
  snapshotShown(snapshot: Snapshot): void {
    if (!snapshot.preview && this.overlay.visible) this.schedule();
  }

  schedule(delay = ENSEMBLE_DEBOUNCE_MS): void {
    clearTimeout(this.debounce);
    this.debounce = setTimeout(() => void this.run(), delay);
  }

  cancel(): void {
    this.job?.cancel();
  }

  /** Works the worlds out for the design at the cursor: one round at a time, the latest wins. */
  private async run(): Promise<void> {
    if (!this.overlay.visible) return;
    if (this.job) {
      this.again = true;
      return;
    }
    this.again = false;
    const input = await solveInputOf(this.host, 'Variations');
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
    this.job = job;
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
      this.job = null;
    }
    if (this.again) void this.run();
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
    const committed = await commitSolve(
      this.host,
      entries,
      ensemble.basis,
      'Could not adopt the variation: ',
    );
    if (committed) {
      this.host.messages.info(`Adopted variation ${i}'s start (undo gives the previous one back).`);
    }
    return committed;
  }
}

// "Land here" and "follow a path" as solves: one at a time on the solve worker, with progress
// and Cancel in the explore bar, their target and answer marked in the preview, and the
// answer committed as one undo step (design-solves.ts) with a message saying what changed.
import { describeError } from '../design/errors.js';
import type { Progress } from '../steer/budget.js';
import type { EditorHost } from '../host/editor-host.js';
import { commitSolve, solveInputOf } from './design-solves.js';
import type { ExploreUi } from './explore-toolbar.js';
import { SolveCancelledError } from './solve-client.js';
import type { SolveClient, SolveJob } from './solve-client.js';
import type { FollowAnswer, LandAnswer } from './solve-protocol.js';
import type { SteerMarks } from './steer-marks.js';

export const MAX_PATH_BYTES = 20 * 1024 * 1024;

export type LastLand = LandAnswer & { target: { x: number; z: number; time?: number } };

export class Steering {
  lastLand: LastLand | null = null;
  lastFollow: FollowAnswer | null = null;
  /** The one land or follow solve under way. */
  private job: SolveJob<unknown> | null = null;

  constructor(
    private readonly host: EditorHost,
    private readonly solver: SolveClient,
    private readonly marks: SteerMarks,
    private readonly ui: Pick<ExploreUi, 'cancel' | 'progress' | 'status'>,
    /** Called when a solve has ended (answered, failed or cancelled). */
    private readonly ended: () => void,
  ) {}

  cancel(): void {
    this.job?.cancel();
  }

  status(text: string): void {
    this.ui.status.textContent = text;
  }

  /** Solves for a start that lands at (x, z) (and at `time`, s, where given). */
  async landAt(x: number, z: number, time?: number): Promise<LandAnswer | null> {
    if (this.job) {
      this.host.messages.error('A solve is under way: wait for it or cancel it first.');
      return null;
    }
    const input = await solveInputOf(this.host, 'Land here');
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
    const committed = await commitSolve(
      this.host,
      [{ op: 'params', set: answer.set }],
      input.basis,
    );
    if (committed) {
      this.host.messages.info(
        `Lands at ${at}, ${(100 * answer.miss).toFixed(1)} cm off, in ${answer.evaluations} falls (one undoable step).${notes}`,
      );
    }
    return answer;
  }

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
    if (this.job) {
      this.host.messages.error('A solve is under way: wait for it or cancel it first.');
      return null;
    }
    const input = await solveInputOf(this.host, `Follow ${name}`);
    if (!input) return null;
    const job = this.solver.run('follow', input, { csv, name }, (p) =>
      this.showProgress(p, 'following'),
    );
    const answer = await this.steer(job, `Follow ${name}`);
    if (!answer) return null;
    this.lastFollow = answer;
    this.marks.setPath(answer.position);
    const cm = (m: number) => `${(100 * m).toFixed(1)} cm`;
    const committed = await commitSolve(this.host, answer.entries, input.basis);
    if (committed) {
      this.host.messages.info(
        `Following ${name}: RMS ${cm(answer.rmsBefore)} → ${cm(answer.rmsAfter)}, ` +
          `${answer.entries.length} history entries (one undo step), ${answer.evaluations} falls.`,
      );
      this.status(`path RMS ${cm(answer.rmsBefore)} → ${cm(answer.rmsAfter)}`);
    }
    return answer;
  }

  private async steer<T>(job: SolveJob<T>, what: string): Promise<T | null> {
    this.job = job as SolveJob<unknown>;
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
      this.job = null;
      this.ui.cancel.hidden = true;
      this.ui.progress.hidden = true;
      this.status('');
      this.ended();
    }
  }

  private showProgress(p: Progress, what: string): void {
    this.ui.progress.value = p.evaluations / p.maxEvaluations;
    const best = Number.isFinite(p.best) ? `, best ${(100 * p.best).toFixed(1)} cm` : '';
    this.status(`${what}: ${p.evaluations} falls${best}`);
  }
}

// What a steering solve may spend and how it is stopped: a cap on simulated falls, a
// cancellation checked before every fall, and progress reported after each (for the
// editor's progress bar). A cancelled solve throws SolveCancelled and leaves the design as
// it was (the solvers only read it).

/** Thrown by a solve cancelled through its AbortSignal (nothing was changed). */
export class SolveCancelled extends Error {
  override name = 'SolveCancelled';
  constructor(readonly evaluations: number) {
    super(`cancelled after ${evaluations} evaluations; nothing changed`);
  }
}

export interface Progress {
  /** Falls simulated so far. */
  evaluations: number;
  /** The solve's cap on falls. */
  maxEvaluations: number;
  /** The best objective so far (the solver's own units: m for land, m RMS for follow). */
  best: number;
  /** What the solver is doing: 'sample', 'refine', … */
  phase: string;
}

export interface SolveControl {
  /** Cancels the solve between two falls. */
  signal?: AbortSignal;
  /** Called after every fall. */
  onProgress?: (progress: Progress) => void;
}

/** Counts falls against a cap; the cancellation point of a solve. */
export class EvaluationBudget {
  used = 0;
  best = Infinity;
  phase = 'sample';

  constructor(
    readonly max: number,
    private readonly control: SolveControl = {},
  ) {}

  get exhausted(): boolean {
    return this.used >= this.max;
  }

  /** Before a fall: throws SolveCancelled where the solve was cancelled. */
  check(): void {
    if (this.control.signal?.aborted) throw new SolveCancelled(this.used);
  }

  /** After a fall with objective `value`. */
  spent(value: number): void {
    this.used += 1;
    if (value < this.best) this.best = value;
    this.control.onProgress?.({
      evaluations: this.used,
      maxEvaluations: this.max,
      best: this.best,
      phase: this.phase,
    });
  }
}

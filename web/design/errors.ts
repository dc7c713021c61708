// The error every refused input raises (design files, edits, links): its message names the
// key path of the bad value, e.g. `body.inertia: not positive definite`.

export class InputError extends Error {
  /** Key path of the bad value (`force.coefficients[12][1]`), '' for the input as a whole. */
  readonly path: string;

  /** `message` is the whole text, path included (`body.mass: must be positive`). */
  constructor(message: string, path = '') {
    super(message);
    this.name = 'InputError';
    this.path = path;
  }

  /** The error for the value at `path`: message `path: detail` (`detail` alone for ''). */
  static at(path: string, detail: string): InputError {
    return new InputError(path === '' ? detail : `${path}: ${detail}`, path);
  }
}

/** The text of an error for a person: its message without a stack. */
export function describeError(error: unknown): string {
  if (error instanceof Error) return error.message;
  return String(error);
}

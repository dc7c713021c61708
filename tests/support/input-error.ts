// The InputError a piece of work throws (a design validator's refusal), for the tests.
import { expect } from 'vitest';

import { InputError } from '../../web/design/errors.js';

/** The InputError `run` throws; fails the test where it throws another error or none. */
export function refusal(run: () => unknown): InputError {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(InputError);
    return error as InputError;
  }
  throw new Error('expected an InputError, but the input was accepted');
}

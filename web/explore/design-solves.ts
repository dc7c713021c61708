// The two ends of every explore solve on the core worker's design document: the design at the
// cursor it starts from (`solveInput`) and its answer committed as one undo step, refused if
// the design moved off the state it was solved for (`commitEntries`). A failure is a message;
// the design is unchanged.
import { describeError } from '../design/errors.js';
import type { EditorHost } from '../host/editor-host.js';
import type { SolveInput } from './solve-protocol.js';

/** The design at the cursor from the core worker (null, with a message, on a failure). */
export async function solveInputOf(host: EditorHost, what: string): Promise<SolveInput | null> {
  try {
    return await host.client.call('solveInput', {});
  } catch (error) {
    host.messages.error(`${what}: ${describeError(error)}. The design is unchanged.`);
    return null;
  }
}

/** Commits a solve's entries (one undo step) unless the design moved off `basis`. */
export async function commitSolve(
  host: EditorHost,
  entries: SolveInput['design']['history'],
  basis: SolveInput['basis'],
  failed = '',
): Promise<boolean> {
  try {
    const snapshot = await host.client.call('commitEntries', { entries, basis });
    host.applyAnswer(Promise.resolve(snapshot));
    return true;
  } catch (error) {
    host.messages.error(`${failed}${describeError(error)}`);
    return false;
  }
}

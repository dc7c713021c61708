// Parsing of untrusted JSON text (a design file, an edit file, a decoded link): a size and a
// nesting check before JSON.parse, and syntax errors turned into InputError with a position.
import { InputError } from './errors.js';
import { MAX_NESTING, MAX_TEXT_LENGTH } from './limits.js';

/**
 * The deepest nesting of arrays and objects in a JSON text, counted without parsing
 * (brackets inside strings are skipped); stops counting once `limit` is passed.
 */
export function jsonNesting(text: string, limit = MAX_NESTING): number {
  let depth = 0;
  let deepest = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c)
        i++; // backslash: skip the escaped character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) {
      inString = true;
    } else if (c === 0x5b || c === 0x7b) {
      depth++;
      if (depth > deepest) {
        deepest = depth;
        if (deepest > limit) return deepest;
      }
    } else if (c === 0x5d || c === 0x7d) {
      depth--;
    }
  }
  return deepest;
}

/** Line and column (from 1) of a character offset. */
function lineAndColumn(text: string, offset: number): { line: number; column: number } {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < offset && i < text.length; i++) {
    if (text.charCodeAt(i) === 0x0a) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: offset - lineStart + 1 };
}

/**
 * JSON.parse of untrusted text, refusing (InputError, path '') text longer than
 * MAX_TEXT_LENGTH, nested deeper than MAX_NESTING, empty, or not valid JSON. `what` names
 * the document in messages ("design", "edit").
 */
export function parseJsonText(text: string, what: string): unknown {
  if (typeof text !== 'string') throw new InputError(`${what}: expected JSON text`);
  if (text.length > MAX_TEXT_LENGTH) {
    throw new InputError(
      `${what} too large: ${text.length} characters (at most ${MAX_TEXT_LENGTH})`,
    );
  }
  if (text.trim() === '') throw new InputError(`${what} is empty: expected JSON text`);
  if (jsonNesting(text) > MAX_NESTING) {
    throw new InputError(`${what} nested more than ${MAX_NESTING} levels deep`);
  }
  try {
    return JSON.parse(text) as unknown;
  } catch (error) {
    const reason = error instanceof Error ? error.message : String(error);
    const position = /position (\d+)/.exec(reason);
    let where = '';
    if (position) {
      const { line, column } = lineAndColumn(text, Number(position[1]));
      where = ` at line ${line}, column ${column}`;
    }
    throw new InputError(`${what} is not valid JSON${where}: ${reason}`);
  }
}

// A JSON writer for files people read: numbers in their shortest round-trip form (−0 kept),
// arrays of numbers on one line, small flat objects on one line, everything else indented.

export interface JsonWriterOptions {
  /** Spaces per level (2). */
  indent?: number;
  /** Longest line, indentation included, that a flat object is put on (120; Infinity: always). */
  width?: number;
}

/** The JSON text of a number: shortest round-trip digits, `-0` for −0, `null` if not finite. */
export function jsonNumber(n: number): string {
  if (Object.is(n, -0)) return '-0';
  return Number.isFinite(n) ? String(n) : 'null';
}

/**
 * JSON text equal in value to JSON.stringify(value), laid out for reading; −0 is written
 * as `-0` so that a value reads back identical. Ends without a newline.
 */
export function writeJson(value: unknown, options: JsonWriterOptions = {}): string {
  const step = ' '.repeat(options.indent ?? 2);
  const width = options.width ?? 120;
  const out: string[] = [];
  write(value, '', out, step, width);
  return out.join('');
}

/** Whether a value is written as in JSON.stringify's objects (undefined, functions: skipped). */
function isWritten(value: unknown): boolean {
  return value !== undefined && typeof value !== 'function' && typeof value !== 'symbol';
}

function scalar(value: unknown): string | null {
  if (value === null) return 'null';
  switch (typeof value) {
    case 'number':
      return jsonNumber(value);
    case 'string':
    case 'boolean':
      return JSON.stringify(value);
    default:
      return null;
  }
}

/** One-line text of a scalar or an array of scalars, or null for anything else. */
function flat(value: unknown): string | null {
  if (!Array.isArray(value)) return scalar(value);
  const items: string[] = [];
  for (const item of value) {
    const text = isWritten(item) ? scalar(item) : 'null';
    if (text === null) return null;
    items.push(text);
  }
  return `[${items.join(', ')}]`;
}

function write(value: unknown, indent: string, out: string[], step: string, width: number): void {
  const oneLine = flat(value);
  if (oneLine !== null) {
    out.push(oneLine);
    return;
  }
  const inner = indent + step;
  if (Array.isArray(value)) {
    out.push('[');
    value.forEach((item, i) => {
      out.push(i === 0 ? '\n' : ',\n', inner);
      write(isWritten(item) ? item : null, inner, out, step, width);
    });
    out.push('\n', indent, ']');
    return;
  }
  if (typeof value !== 'object' || value === null) {
    out.push('null');
    return;
  }
  const entries = Object.entries(value).filter(([, v]) => isWritten(v));
  if (entries.length === 0) {
    out.push('{}');
    return;
  }
  const flatEntries = entries.map(([k, v]) => {
    const text = flat(v);
    return text === null ? null : `${JSON.stringify(k)}: ${text}`;
  });
  if (flatEntries.every((e) => e !== null)) {
    const line = `{ ${flatEntries.join(', ')} }`;
    if (indent.length + line.length <= width) {
      out.push(line);
      return;
    }
  }
  out.push('{');
  entries.forEach(([k, v], i) => {
    out.push(i === 0 ? '\n' : ',\n', inner, JSON.stringify(k), ': ');
    write(v, inner, out, step, width);
  });
  out.push('\n', indent, '}');
}

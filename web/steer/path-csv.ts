// A target motion for `follow` (issue 10 "Follow a path"): CSV with a header naming the
// columns `t,px,py,pz` and optionally `qx,qy,qz,qw` (a tracker's export, a sketch, or
// `hedgehog simulate -o fall.csv`: other columns are ignored), one row per sample. Every
// problem is refused with the row and column it is in; nothing is guessed.
import { InputError } from '../design/errors.js';

/** Most rows a path may have. */
export const MAX_PATH_ROWS = 100_000;

const POSITION_COLUMNS = ['t', 'px', 'py', 'pz'] as const;
const QUATERNION_COLUMNS = ['qx', 'qy', 'qz', 'qw'] as const;

export interface TargetPath {
  /** s, increasing. */
  t: Float64Array;
  /** World positions, m, 3 per row. */
  position: Float64Array;
  /** Unit quaternions [x, y, z, w], 4 per row, where the file has them. */
  orientation: Float64Array | null;
  rows: number;
}

/** `what: row N, column c: detail` (rows counted from 1 after the header, as a spreadsheet does). */
function rowError(what: string, row: number, detail: string): InputError {
  return new InputError(`${what}: row ${row}: ${detail}`, `${what}[${row}]`);
}

/** The path in `text` (`what` names the file in messages). */
export function parseTargetPath(text: string, what = 'path'): TargetPath {
  const lines = text.split(/\r?\n/);
  while (lines.length > 0 && lines[lines.length - 1].trim() === '') lines.pop();
  if (lines.length === 0 || lines[0].trim() === '') {
    throw new InputError(`${what}: empty (expected a header row naming t,px,py,pz)`, what);
  }
  const header = lines[0].split(',').map((s) =>
    s
      .trim()
      .replace(/^"(.*)"$/, '$1')
      .toLowerCase(),
  );
  const column = (name: string) => header.indexOf(name);
  const missing = POSITION_COLUMNS.filter((c) => column(c) < 0);
  if (missing.length > 0) {
    throw new InputError(
      `${what}: missing column${missing.length > 1 ? 's' : ''} ${missing.join(', ')} ` +
        `(the header must name t, px, py, pz; found: ${header.join(', ')})`,
      what,
    );
  }
  for (const c of [...POSITION_COLUMNS, ...QUATERNION_COLUMNS]) {
    if (header.indexOf(c) !== header.lastIndexOf(c)) {
      throw new InputError(`${what}: column ${c} appears twice in the header`, what);
    }
  }
  const quaternionGiven = QUATERNION_COLUMNS.filter((c) => column(c) >= 0);
  if (quaternionGiven.length > 0 && quaternionGiven.length < 4) {
    const absent = QUATERNION_COLUMNS.filter((c) => column(c) < 0);
    throw new InputError(
      `${what}: orientation columns ${quaternionGiven.join(', ')} without ${absent.join(', ')} ` +
        '(give all of qx, qy, qz, qw or none)',
      what,
    );
  }
  const rows = lines.length - 1;
  if (rows > MAX_PATH_ROWS) {
    throw new InputError(`${what}: ${rows} rows, at most ${MAX_PATH_ROWS} are read`, what);
  }
  if (rows < 2) throw new InputError(`${what}: ${rows} rows, a path needs at least 2`, what);

  const t = new Float64Array(rows);
  const position = new Float64Array(3 * rows);
  const orientation = quaternionGiven.length === 4 ? new Float64Array(4 * rows) : null;
  const at = {
    t: column('t'),
    p: ['px', 'py', 'pz'].map(column),
    q: QUATERNION_COLUMNS.map(column),
  };
  for (let i = 0; i < rows; i++) {
    const row = i + 1;
    const cells = lines[i + 1].split(',');
    if (cells.length !== header.length) {
      throw rowError(what, row, `${cells.length} values, the header has ${header.length}`);
    }
    const value = (index: number, name: string): number => {
      const text = cells[index].trim();
      const x = text === '' ? NaN : Number(text);
      if (!Number.isFinite(x)) {
        throw rowError(what, row, `column ${name}: "${text}" is not a finite number`);
      }
      return x;
    };
    t[i] = value(at.t, 't');
    if (i > 0 && t[i] === t[i - 1]) {
      throw rowError(what, row, `t = ${t[i]} repeats the time of row ${row - 1}`);
    }
    if (i > 0 && t[i] < t[i - 1]) {
      throw rowError(
        what,
        row,
        `t = ${t[i]} comes before row ${row - 1}'s t = ${t[i - 1]} (times must increase)`,
      );
    }
    at.p.forEach((c, k) => (position[3 * i + k] = value(c, ['px', 'py', 'pz'][k])));
    if (orientation) {
      const q = at.q.map((c, k) => value(c, QUATERNION_COLUMNS[k]));
      const length = Math.hypot(...q);
      if (length < 1e-9) throw rowError(what, row, 'the quaternion qx,qy,qz,qw is zero');
      q.forEach((x, k) => (orientation[4 * i + k] = x / length));
    }
  }
  return { t, position, orientation, rows };
}

/** Refuses a path whose first point is under the ground plane y = ground. */
export function checkPathStart(path: TargetPath, ground: number, what = 'path'): void {
  const y = path.position[1];
  if (y < ground) {
    throw rowError(
      what,
      1,
      `the path starts at y = ${y}, under the ground (sim.ground = ${ground}): ` +
        'a fall cannot start there',
    );
  }
}
